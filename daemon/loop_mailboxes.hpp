#pragma once
// What crosses between the control thread and the daemon's DDS threads (ARCHITECTURE.md section
// 3): the input thread fills ControlInputs' lock-free mailboxes, the control thread reads them at
// the start of a cycle and fills ControlOutputs, which the publisher thread drains. Every slot is
// of a fixed size, so neither side allocates.
#include <atomic>
#include <cstdint>

#include "daemon/controller_view.hpp"
#include "daemon/daemon_state.hpp"
#include "fem/inverse/registration.hpp"
#include "fem/sim/fault_text.hpp"
#include "ipc/topics.hpp"
#include "robot/joint_vector.hpp"
#include "runtime/latest_value.hpp"
#include "runtime/spsc_queue.hpp"

namespace needlesteer::daemon {

/// A setpoint as the control thread sees it: c and when it arrived (CLOCK_MONOTONIC).
struct TimedSetpoint {
  double progress = 0.0;
  std::uint32_t sequence_number = 0;  ///< the sample's, echoed in the joint commands it drives
  std::int64_t received_ns = 0;
};

/// Joint positions measured by a robot driver, and when they arrived (CLOCK_MONOTONIC).
struct TimedJointState {
  robot::JointVector position_rad = robot::JointVector::Zero();
  std::uint32_t command_sequence_number = 0;  ///< the command it answers (0: not known)
  std::int64_t received_ns = 0;
  /// The driver does not say which command it answers (a ROS 2 joint_state_broadcaster): the
  /// nearest point of the recent commands' path is taken (CommandHistory::on_path).
  bool answers_on_path = false;
};

/// The samples the DDS reader refused so far, and why the last was.
struct SampleRejections {
  std::uint32_t count = 0;
  fem::FaultText reason;
};

/// The other writers of this robot's joint commands on the domain (another controller).
struct OtherControllers {
  int count = 0;
  fem::FaultText first;  ///< who the first of them is
};

/// What the DDS input thread hands to the control thread.
struct ControlInputs {  // ordered by alignment (the cache-line aligned queue first)
  runtime::SpscQueue<ipc::Action, 16> actions;
  runtime::LatestValue<TimedJointState> joint_state;
  runtime::LatestValue<TimedSetpoint> setpoint;
  /// Closed loop: the newest tip tracker's and gel markers' readings the reader accepted (their
  /// times the wall-clock seconds they describe).
  runtime::LatestValue<fem::TipMeasurement> tip_measurement;
  runtime::LatestValue<fem::MarkerMeasurement> marker_measurement;
  /// What the DDS input and publisher threads caught in their bodies: a FAULT with that reason.
  runtime::LatestValue<fem::FaultText> input_thread_fault;
  runtime::LatestValue<fem::FaultText> publisher_thread_fault;
  runtime::LatestValue<SampleRejections> rejections;
  runtime::LatestValue<OtherControllers> other_controllers;
  /// Robot drivers matched on joint_state: with one, an insertion is measured (docs/SAFETY.md).
  std::atomic<int> joint_state_writers{0};
};

/// One cycle's samples for the publisher thread.
struct CycleSamples {
  ipc::JointCommand command{};
  ipc::TipError tip{};
  bool send_command = true;  ///< false while another controller commands the robot
};

struct ControlOutputs {
  runtime::SpscQueue<CycleSamples, 64> cycles;
  runtime::LatestValue<ipc::Status> status;   ///< the newest status, published at its own rate
  runtime::LatestValue<ControllerView> view;  ///< the newest view, drawn at its own rate
  std::atomic<std::int64_t> heartbeat_ns{0};  ///< end of the last cycle: the watchdog's evidence
  std::atomic<State> state{State::idle};      ///< after the last cycle
  /// The discovery wait is over: the operator's actions are taken (systemd's READY=1 waits for it).
  std::atomic<bool> taking_actions{false};
  std::atomic<std::uint64_t> dropped{0};  ///< cycles the publisher fell behind on
  /// The cycle clock's counts after the last cycle, for other threads (systemd's STATUS=).
  std::atomic<std::uint64_t> cycle_count{0};
  std::atomic<std::uint64_t> overrun_count{0};
};

}  // namespace needlesteer::daemon
