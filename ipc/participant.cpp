#include "ipc/participant.hpp"

#include <filesystem>

#include "ipc/dds_error.hpp"

namespace needlesteer::ipc {

std::string config_file_uri(const std::string& path) {
  return "file://" + std::filesystem::absolute(path).string();
}

namespace {

// A domain with the configuration. A domain of that id that this process already created (another
// participant of it) is reused as it is: Cyclone allows one configuration per domain and process.
Entity create_domain(const DdsSettings& settings) {
  if (settings.config.empty()) {
    return {};
  }
  const dds_entity_t domain = dds_create_domain(settings.domain_id, settings.config.c_str());
  if (domain == DDS_RETCODE_PRECONDITION_NOT_MET) {
    return {};
  }
  return Entity(checked(domain, "DDS domain " + std::to_string(settings.domain_id) +
                                    " with configuration " + settings.config));
}

}  // namespace

Participant::Participant(const DdsSettings& settings)
    : domain_(create_domain(settings)),
      participant_(checked(dds_create_participant(settings.domain_id, nullptr, nullptr),
                           "DDS participant in domain " + std::to_string(settings.domain_id))) {}

}  // namespace needlesteer::ipc
