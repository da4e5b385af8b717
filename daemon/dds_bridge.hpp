#pragma once
// The daemon's two DDS threads (ARCHITECTURE.md section 3), so that the control thread makes no
// DDS call: the input thread waits for setpoints and commands and hands them over through the
// lock-free mailboxes (trajectories go to the session loader); the publisher thread drains the
// control thread's queue into the writers and publishes the status at its own rate.
#include <atomic>

#include "daemon/control_loop.hpp"
#include "daemon/session_loader.hpp"
#include "ipc/endpoint.hpp"

namespace needlesteer::daemon {

class DdsInputs {
 public:
  DdsInputs(const ipc::Participant& participant, ControlInputs& inputs, SessionLoader& loader);
  /// The thread's body: until `stop` (wakes at least every 100 ms to look).
  void run(const std::atomic<bool>& stop);

 private:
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
  DdsPublisher(const ipc::Participant& participant, ControlOutputs& outputs, double status_rate_Hz);
  /// Whether the per-cycle samples go out through shared memory (iceoryx).
  [[nodiscard]] bool shared_memory() const;
  /// The thread's body: until `stop`, then drains what is left.
  void run(const std::atomic<bool>& stop);

 private:
  void drain();

  ControlOutputs& outputs_;
  double status_period_s_;
  ipc::Writer<ipc::JointCommand> command_;
  ipc::Writer<ipc::TipError> tip_;
  ipc::Writer<ipc::Status> status_;
};

}  // namespace needlesteer::daemon
