#pragma once
// The DDS domain participant of a needlesteer program (ARCHITECTURE.md section 4). Created by the
// main thread before any real-time thread starts, so that Cyclone's own threads are ordinary ones.
#include <cstdint>
#include <string>
#include <vector>

#include "ipc/entity.hpp"

namespace needlesteer::ipc {

struct DdsSettings {
  std::uint32_t domain_id = 0;
  /// Cyclone DDS configuration: XML text, or a file URI ("file:///etc/needlesteer/loopback.xml";
  /// a comma-separated list, as in CYCLONEDDS_URI). Empty: Cyclone's own default, which reads
  /// CYCLONEDDS_URI.
  std::string config;
  /// The robot's namespace, in every topic's name ("arm_1": rt/arm_1/needlesteer/...; empty:
  /// rt/needlesteer/...): ROS 2 names, segments of [A-Za-z][A-Za-z0-9_]* separated by '/'.
  std::string robot_namespace;
  /// Who this participant is, for the others on the domain (its user data: "needlesteerd pid
  /// 1234 on host ..."); empty: none.
  std::string identity;
  /// The network interfaces whose datagrams the participant's sockets take, the others' dropped
  /// (ipc/interface_filter.hpp; "lo" for same-machine peers); empty: every interface's.
  std::vector<std::string> interfaces;
};

/// The built-in configuration: config/dds/loopback.xml, compiled in (the programs' default).
const char* loopback_config();

/// The configuration in a file, as a URI for DdsSettings::config ("file://" and the absolute path).
std::string config_file_uri(const std::string& path);

class Participant {
 public:
  /// Throws DdsError when the domain or the participant cannot be created (a bad configuration).
  explicit Participant(const DdsSettings& settings);
  [[nodiscard]] dds_entity_t get() const { return participant_.get(); }
  /// The DDS name of a topic of ipc/topics.hpp: "rt/", the robot namespace, the topic.
  [[nodiscard]] std::string topic_name(const char* topic) const;
  [[nodiscard]] const std::string& identity() const { return identity_; }

 private:
  // `udp_sockets_before`: this process's UDP sockets before Cyclone made the participant's.
  Participant(const DdsSettings& settings, const std::vector<int>& udp_sockets_before);

  Entity domain_;  ///< the domain created with the configuration (none: Cyclone's default)
  Entity participant_;
  std::string prefix_;  ///< "rt/" and the namespace
  std::string identity_;
};

}  // namespace needlesteer::ipc
