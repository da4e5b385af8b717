#pragma once
// The daemon's two DDS threads (ARCHITECTURE.md section 3), so that the control thread makes no
// DDS call: the input thread waits for setpoints, commands, measured joints and the tip and
// marker measurements and hands them over through the lock-free mailboxes (trajectories go to the
// session loader); the publisher thread drains the
// control thread's queue into the writers and publishes the status at its own rate.
#include <atomic>
#include <chrono>
#include <cstdint>
#include <optional>

#include "daemon/control_loop.hpp"
#include "daemon/session_loader.hpp"
#include "ipc/endpoint.hpp"
#include "ipc/publication_monitor.hpp"

namespace needlesteer::daemon {

/// What the input thread checks a measured joint state against (ipc/sample_checks.hpp).
struct JointStateRules {
  robot::JointLimits limits;
  double tolerance_rad = 0.0;
};

class DdsInputs {
 public:
  /// Every sample is checked before it is handed over (ipc/sample_checks.hpp); a refused one is
  /// counted, with its reason, for the status. Discovery tells of other joint-command writers.
  /// The measurements' topics are read only when the loop closes on them (feedback, the
  /// scenario's feedback.mode): an open-loop daemon needs no grant for them under DDS Security.
  DdsInputs(const ipc::Participant& participant, ControlInputs& inputs, SessionLoader& loader,
            JointStateRules joint_state_rules, config::FeedbackMode feedback);
  /// The thread's body: until `stop` (wakes at least every 100 ms to look). A fault boundary:
  /// what a round throws is logged and handed to the control loop (FAULT), and the thread goes on.
  void run(const std::atomic<bool>& stop);

 private:
  void take_samples();
  void take_inputs();
  void take_measurements();
  void watch_other_controllers();
  void refuse(const fem::FaultText& reason);
  /// Each sample in arrival order: delivered when accept(sample, reason) says so, else refused.
  template <class Sample, class Accept, class Deliver>
  void take_checked(ipc::Reader<Sample>& reader, const Accept& accept, const Deliver& deliver) {
    reader.take_each([&](const Sample& sample) {
      if (accept(sample, reason_)) {
        deliver(sample);
      } else {
        refuse(reason_);
      }
    });
  }

  ControlInputs& inputs_;
  SessionLoader& loader_;
  JointStateRules joint_state_rules_;
  ipc::Reader<ipc::Trajectory> trajectory_;
  ipc::Reader<ipc::Setpoint> setpoint_;
  ipc::Reader<ipc::Command> command_;
  ipc::Reader<ipc::JointState> joint_state_;
  std::optional<ipc::Reader<ipc::TipMeasurement>> tip_measurement_;
  std::optional<ipc::Reader<ipc::MarkerMeasurement>> marker_measurement_;
  ipc::PublicationMonitor joint_command_writers_;
  ipc::Entity waitset_;
  SampleRejections rejections_;
  fem::FaultText reason_;
  int others_seen_ = 0;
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
