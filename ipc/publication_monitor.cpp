#include "ipc/publication_monitor.hpp"

#include <array>
#include <cstdio>
#include <cstring>

#include "ipc/dds_error.hpp"

namespace needlesteer::ipc {

namespace {

std::string guid_text(const dds_guid_t& guid) {
  std::string text;
  for (const std::uint8_t value : guid.v) {
    std::array<char, 4> byte{};
    std::snprintf(byte.data(), byte.size(), "%02x", value);
    text += byte.data();
  }
  return text;
}

// The writer's user data (every needlesteer writer carries its participant's identity) and GUID.
std::string describe(const dds_builtintopic_endpoint_t& writer) {
  std::string text;
  void* data = nullptr;
  std::size_t size = 0;
  if (dds_qget_userdata(writer.qos, &data, &size) && data != nullptr) {
    text.assign(static_cast<const char*>(data), size);
    dds_free(data);
  }
  if (text.empty()) {
    text = "a writer without identity";
  }
  return text + " (writer " + guid_text(writer.key) + ")";
}

}  // namespace

PublicationMonitor::PublicationMonitor(const Participant& participant, std::string topic_name)
    : reader_(checked(
          dds_create_reader(participant.get(), DDS_BUILTIN_TOPIC_DCPSPUBLICATION, nullptr, nullptr),
          "DDS reader of the discovered publications")),
      topic_name_(std::move(topic_name)) {
  checked(dds_get_guid(participant.get(), &own_participant_), "DDS participant GUID");
  checked(dds_set_status_mask(reader_.get(), DDS_DATA_AVAILABLE_STATUS), "DDS status mask");
}

void PublicationMonitor::update() {
  constexpr int kBatch = 16;
  std::array<void*, kBatch> samples{};
  std::array<dds_sample_info_t, kBatch> infos{};
  for (;;) {
    samples.fill(nullptr);  // loaned by Cyclone
    const int n = dds_take(reader_.get(), samples.data(), infos.data(), kBatch, kBatch);
    for (int i = 0; i < n; ++i) {
      const dds_sample_info_t& info = infos[static_cast<std::size_t>(i)];
      const auto* writer =
          static_cast<const dds_builtintopic_endpoint_t*>(samples[static_cast<std::size_t>(i)]);
      if (info.instance_state != DDS_IST_ALIVE) {
        others_.erase(info.instance_handle);
      } else if (info.valid_data && topic_name_ == writer->topic_name &&
                 std::memcmp(&writer->participant_key, &own_participant_,
                             sizeof own_participant_) != 0) {
        others_[info.instance_handle] = describe(*writer);
      }
    }
    if (n > 0) {
      dds_return_loan(reader_.get(), samples.data(), n);
    }
    if (n < kBatch) {
      return;
    }
  }
}

std::string PublicationMonitor::first_other() const {
  return others_.empty() ? std::string() : others_.begin()->second;
}

}  // namespace needlesteer::ipc
