#pragma once
// The writers of one topic in other participants of the domain, from DDS discovery (the built-in
// DCPSPublication topic): how a daemon sees a second controller of its robot (one controller per
// robot, docs/SAFETY.md). Not for the control thread (it allocates).
#include <map>
#include <string>

#include "ipc/entity.hpp"
#include "ipc/participant.hpp"

namespace needlesteer::ipc {

class PublicationMonitor {
 public:
  /// topic_name: the DDS name (Participant::topic_name).
  PublicationMonitor(const Participant& participant, std::string topic_name);

  /// Takes what discovery reported since the last call.
  void update();
  /// The writers of the topic in other participants, alive now.
  [[nodiscard]] int others() const { return static_cast<int>(others_.size()); }
  /// Who the first of them is: its user data (ipc::DdsSettings::identity) and its GUID.
  [[nodiscard]] std::string first_other() const;
  /// The discovery reader (to wait on).
  [[nodiscard]] dds_entity_t get() const { return reader_.get(); }

 private:
  Entity reader_;
  std::string topic_name_;
  dds_guid_t own_participant_{};
  std::map<dds_instance_handle_t, std::string> others_;
};

}  // namespace needlesteer::ipc
