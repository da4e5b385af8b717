#pragma once
// The daemon's DDS publisher thread (ARCHITECTURE.md section 3): it drains the control thread's
// queue into the writers (the joint command to a ROS 2 controller too, docs/DAEMON.md "From ROS
// 2") and publishes the status at its own rate, so that the control thread makes no DDS call.
#include <chrono>
#include <cstdint>
#include <optional>

#include "config/scenario.hpp"
#include "daemon/loop_mailboxes.hpp"
#include "daemon/ros2_outputs.hpp"
#include "ipc/endpoint.hpp"

namespace needlesteer::daemon {

class DdsPublisher {
 public:
  /// Faults it catches go to `faults` (the control loop's FAULT). The status at
  /// daemon.status_rate_Hz; the standard ROS 2 outputs too when ros2.enabled (Ros2Outputs).
  /// gel_mesh: the gel at rest (the ROS 2 view draws its outline).
  DdsPublisher(const ipc::Participant& participant, ControlOutputs& outputs,
               const config::Scenario& scenario, const fem::TetMesh& gel_mesh,
               runtime::LatestValue<fem::FaultText>& faults);
  /// Whether the per-cycle samples go out through shared memory (iceoryx).
  [[nodiscard]] bool shared_memory() const;
  /// The thread's body: until `stop`, then drains what is left. A fault boundary, as DdsInputs's.
  void run(const std::atomic<bool>& stop);

 private:
  void drain();
  /// Publishes the status on schedule, and logs a FAULT's reason once (off the control thread).
  void publish_status(const ipc::Status& status);

  ControlOutputs& outputs_;
  runtime::LatestValue<fem::FaultText>& faults_;
  std::chrono::steady_clock::time_point next_status_;
  std::uint8_t logged_state_ = 0;
  double status_period_s_;
  ipc::Writer<ipc::JointCommand> command_;
  ipc::Writer<ipc::TipError> tip_;
  ipc::Writer<ipc::Status> status_;
  std::optional<Ros2Outputs> ros2_;
};

}  // namespace needlesteer::daemon
