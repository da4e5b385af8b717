#pragma once
// The control thread (ARCHITECTURE.md section 3): one cycle per period on absolute deadlines of
// CLOCK_MONOTONIC. Each cycle reads the newest setpoint, the operator's actions, the measured
// joints and (closed loop) the tip and marker measurements from lock-free mailboxes, advances the
// state machine, runs the inverse step while inserting (or holds the last command), and hands the
// cycle's samples to the publisher thread through a lock-free queue. No DDS call, no lock, no
// logging and no allocation in the cycle (reset aside, docs/DAEMON.md).
#include <array>
#include <atomic>
#include <cstdint>

#include "daemon/daemon_state.hpp"
#include "daemon/recent_times.hpp"
#include "daemon/session_exchange.hpp"
#include "fem/inverse/registration.hpp"
#include "ipc/topics.hpp"
#include "runtime/command_guard.hpp"
#include "runtime/cycle_clock.hpp"
#include "runtime/insertion_session.hpp"
#include "runtime/joint_approach.hpp"
#include "runtime/latest_value.hpp"
#include "runtime/spsc_queue.hpp"

namespace needlesteer::daemon {

using runtime::CycleClock;
using runtime::CycleCounts;
using runtime::CycleResult;
using runtime::InsertionSession;
using runtime::monotonic_ns;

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
  std::atomic<std::int64_t> heartbeat_ns{0};  ///< end of the last cycle: the watchdog's evidence
  std::atomic<State> state{State::idle};      ///< after the last cycle
  std::atomic<std::uint64_t> dropped{0};      ///< cycles the publisher fell behind on
};

struct LoopSettings {
  double rate_Hz = 40.0;
  double setpoint_max_age_s = 1.0;
  double joint_state_max_age_s = 0.1;
  double max_joint_deviation_rad = 0.05;
  int max_consecutive_overruns = 0;       ///< FAULT after so many overruns in a row; 0: never
  double test_step_delay_s = 0.0;         ///< tests only: added to every step
  double approach_speed_fraction = 0.25;  ///< of the joint limits, to a new start pose
  double max_progress_rate_per_s = 0.1;   ///< the setpoint's changes, limited to this rate
  double done_tolerance_m = 0.005;        ///< DONE within this of the path's end, else FAULT
  /// The status (its percentiles sort 512 values each) is made every so many cycles, and at once
  /// when the state changes.
  int status_every_cycles = 1;
};

class ControlLoop {
 public:
  /// Runs `session`; with an exchange, swaps in the sessions of new trajectories it offers while
  /// not inserting (IDLE or READY), and the fresh session a reset asks for (without an exchange
  /// a reset is refused).
  ControlLoop(InsertionSession& session, const LoopSettings& settings, ControlInputs& inputs,
              ControlOutputs& outputs, SessionExchange* exchange = nullptr);

  /// The thread's body: cycles until `stop` is set.
  void run(const std::atomic<bool>& stop);

  /// One cycle at time now_ns (what run calls each period; public for tests).
  void cycle(std::int64_t now_ns);

  [[nodiscard]] const StateMachine& machine() const { return machine_; }
  [[nodiscard]] const CycleCounts& counts() const { return clock_.counts(); }

 private:
  void adopt_offered_session();
  void apply_actions();
  void start();
  void request_reset();
  void check_setpoint(std::int64_t now_ns);
  void check_overruns();
  void check_joint_state(std::int64_t now_ns);
  void check_measurements();
  void check_worker();
  [[nodiscard]] bool registering() const;
  void follow_measured_robot();
  void check_other_controllers();
  double limited_progress(std::int64_t now_ns);
  CycleResult guarded_advance(double c);
  CycleResult advance(double c);
  CycleResult approach_start(double c);
  void judge_end(const CycleResult& result);
  CycleResult held(double c);
  void check_thread_faults();
  void guard(CycleResult& result);
  /// FAULT with this reason, unless already in FAULT (the first reason stays).
  void fault(const fem::FaultText& reason);
  void publish(const CycleResult& result, double step_s);
  void update_status(const CycleResult& result);
  void describe_hold(ipc::Status& status) const;
  void describe_feedback(ipc::Status& status) const;

  // Ordered by alignment (the fixed-size Eigen vectors first), so the class is not padded.
  TimedJointState joint_state_;
  runtime::CommandGuard guard_;  ///< the last check of every command (ARCHITECTURE.md 5c)
  runtime::JointApproach approach_;
  /// The last commands by sequence number modulo the size: what a measured state answers.
  std::array<std::pair<std::uint32_t, robot::JointVector>, 64> recent_commands_{};
  fem::TipMeasurement tip_;         ///< the newest tip measurement taken from the mailbox
  fem::MarkerMeasurement markers_;  ///< the same for the markers
  InsertionSession* session_;
  SessionExchange* exchange_;
  /// Closed loop: why the last step held for its measurement (static text, the session's).
  const char* measurement_hold_reason_ = "";
  const char* worker_hold_reason_ = "";
  ControlInputs& inputs_;
  ControlOutputs& outputs_;
  fem::FaultText fault_;  ///< the published reason of the FAULT (or abort)
  std::uint64_t overruns_seen_ = 0;
  TimedSetpoint setpoint_;
  CycleClock clock_;
  LoopSettings settings_;
  RecentTimes<512> step_times_;      ///< the inverse steps' durations
  RecentTimes<512> wake_latencies_;  ///< how late the thread woke after each deadline
  TrajectoryRejection rejection_;
  fem::FaultText fault_text_;  ///< scratch: a fault's reason with numbers in it
  SampleRejections rejections_;
  OtherControllers others_;
  double progress_ = 0.0;         ///< the c the controller follows: the setpoint, rate-limited
  std::int64_t progress_ns_ = 0;  ///< when progress_ last advanced (0: not stepping then)
  std::uint32_t progress_limited_cycles_ = 0;
  std::int64_t now_ns_ = 0;  ///< the cycle's start
  StateMachine machine_;
  int consecutive_overruns_ = 0;
  int cycles_past_end_ = 0;           ///< settled at c = 1, off the end
  std::uint32_t sequence_ = 1;        ///< 0 is "not known" in JointState_
  State status_state_ = State::idle;  ///< the state of the last status made
  bool have_setpoint_ = false;
  bool have_joint_state_ = false;  ///< a robot driver publishes: its joints are the robot's
  bool reset_pending_ = false;     ///< a reset asked for the fresh session it waits for
  bool at_start_ = true;  ///< the command has reached the session's start pose (else: approach)
  bool anchor_pending_ = true;  ///< the hold may move to the first measured joints (start, reset)
};

}  // namespace needlesteer::daemon
