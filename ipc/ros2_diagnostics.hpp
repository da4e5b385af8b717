#pragma once
// The daemon's status as ROS 2's /diagnostics has it (diagnostic_msgs/DiagnosticArray, docs/
// DAEMON.md "From ROS 2"): one DiagnosticStatus, "needlesteerd: controller", its level from the
// state (FAULT an error, HOLD a warning) and its values the status's figures (state, step
// timing, overruns, the linearisation's age, refusals, hold and fault reasons). Made by the
// publisher thread, not the control thread: it allocates.
#include <string>
#include <utility>
#include <vector>

#include "ipc/ros2_topics.hpp"
#include "ipc/topics.hpp"

namespace needlesteer::ipc::ros2 {

class DiagnosticsSample {
 public:
  /// hardware_id: what the status is of (the robot's namespace, or "needlesteer").
  explicit DiagnosticsSample(std::string hardware_id);
  DiagnosticsSample(const DiagnosticsSample&) = delete;  // the sample points into the object
  DiagnosticsSample& operator=(const DiagnosticsSample&) = delete;

  /// The sample for this status, stamped `stamp`: valid until the next call.
  const DiagnosticArray& of(const Status& status, const Time& stamp);

  /// DiagnosticStatus's level for a state: 0 OK, 1 WARN (HOLD), 2 ERROR (FAULT).
  static std::uint8_t level_of(std::uint8_t state);

 private:
  void add(const char* key, std::string value);

  std::string name_ = "needlesteerd: controller";
  std::string hardware_id_;
  std::string message_;
  std::string frame_;
  std::vector<std::pair<std::string, std::string>> texts_;
  std::vector<diagnostic_msgs_msg_dds__KeyValue_> values_;
  diagnostic_msgs_msg_dds__DiagnosticStatus_ status_{};
  DiagnosticArray array_{};
};

}  // namespace needlesteer::ipc::ros2
