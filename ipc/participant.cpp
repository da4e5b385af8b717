#include "ipc/participant.hpp"

#include <filesystem>
#include <memory>

#include "config/ros_name.hpp"
#include "ipc/dds_error.hpp"
#include "ipc/interface_filter.hpp"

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

namespace {

Entity create_participant(const DdsSettings& settings) {
  if (const std::string error = config::ros_namespace_error(settings.robot_namespace);
      !error.empty()) {
    throw DdsError("DDS robot namespace \"" + settings.robot_namespace + "\": " + error);
  }
  const std::unique_ptr<dds_qos_t, decltype(&dds_delete_qos)> qos(dds_create_qos(),
                                                                  &dds_delete_qos);
  if (!settings.identity.empty()) {
    dds_qset_userdata(qos.get(), settings.identity.data(), settings.identity.size());
  }
  return Entity(checked(dds_create_participant(settings.domain_id, qos.get(), nullptr),
                        "DDS participant in domain " + std::to_string(settings.domain_id)));
}

}  // namespace

Participant::Participant(const DdsSettings& settings)
    : Participant(settings, settings.interfaces.empty() ? std::vector<int>{} : udp_sockets()) {}

Participant::Participant(const DdsSettings& settings, const std::vector<int>& udp_sockets_before)
    : domain_(create_domain(settings)),
      participant_(create_participant(settings)),
      prefix_(settings.robot_namespace.empty() ? "rt/" : "rt/" + settings.robot_namespace + "/"),
      identity_(settings.identity) {
  if (!settings.interfaces.empty()) {
    accept_only_from(settings.interfaces, udp_sockets_before);
  }
}

std::string Participant::topic_name(const char* topic) const { return prefix_ + topic; }

}  // namespace needlesteer::ipc
