#pragma once
// The daemon's two DDS threads (ARCHITECTURE.md section 3), so that the control thread makes no
// DDS call: the input thread waits for setpoints and commands and hands them over through the
// lock-free mailboxes (trajectories go to the session loader); the publisher thread drains the
// control thread's queue into the writers and publishes the status at its own rate.
#include <atomic>
#include <chrono>
#include <cstdint>

#include "daemon/control_loop.hpp"
#include "daemon/session_loader.hpp"
#include "ipc/endpoint.hpp"

namespace needlesteer::daemon {

class DdsInputs {
 public:
  DdsInputs(const ipc::Participant& participant, ControlInputs& inputs, SessionLoader& loader);
  /// The thread's body: until `stop` (wakes at least every 100 ms to look). A fault boundary:
  /// what a round throws is logged and handed to the control loop (FAULT), and the thread goes on.
  void run(const std::atomic<bool>& stop);

 private:
  void take_samples();

  ControlInputs& inputs_;
  SessionLoader& loader_;
  ipc::Reader<ipc::Trajectory> trajectory_;
  ipc::Reader<ipc::Setpoint> setpoint_;
  ipc::Reader<ipc::Command> command_;
  ipc::Reader<ipc::JointState> joint_state_;
  ipc::Entity waitset_;
};

class DdsPublisher {
 public:
  /// Faults it catches go to `faults` (the control loop's FAULT).
  DdsPublisher(const ipc::Participant& participant, ControlOutputs& outputs, double status_rate_Hz,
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
};

}  // namespace needlesteer::daemon
