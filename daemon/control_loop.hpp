#pragma once
// The control thread (ARCHITECTURE.md section 3): one cycle per period on absolute deadlines of
// CLOCK_MONOTONIC, in three parts:
//   read    the newest setpoint, the operator's actions, the measured joints and (closed loop) the
//           tip and marker measurements from the lock-free mailboxes (loop_mailboxes.hpp), each
//           checked (input_checks.hpp) and turned into the state machine's events; whether the
//           robot may be commanded yet (startup_gate.hpp) (control_loop.cpp);
//   decide  the inverse step while inserting, the approach to a new start pose before, or the
//           last command held; the end judged (end_check.hpp); the command's last check
//           (runtime/command_guard.hpp);
//   write   the cycle's samples and the status (status_encoding.hpp) handed to the publisher
//           thread through a lock-free queue (decide and write: control_decide.cpp).
// No DDS call, no lock, no logging and no allocation in a cycle (docs/DAEMON.md).
#include <atomic>
#include <cstdint>

#include "daemon/daemon_state.hpp"
#include "daemon/end_check.hpp"
#include "daemon/input_checks.hpp"
#include "daemon/loop_mailboxes.hpp"
#include "daemon/measured_robot.hpp"
#include "daemon/session_exchange.hpp"
#include "daemon/startup_gate.hpp"
#include "daemon/status_encoding.hpp"
#include "runtime/command_guard.hpp"
#include "runtime/cycle_clock.hpp"
#include "runtime/insertion_session.hpp"
#include "runtime/joint_approach.hpp"
#include "runtime/progress_limiter.hpp"

namespace needlesteer::daemon {

using runtime::CycleClock;
using runtime::CycleCounts;
using runtime::CycleResult;
using runtime::InsertionSession;
using runtime::monotonic_ns;

/// The loop's settings, from the scenario (loop_settings): its [daemon] keys, whose meaning and
/// defaults are the scenario's (docs/configuration.md).
struct LoopSettings {
  double rate_Hz = 0.0;
  double setpoint_max_age_s = 0.0;
  double joint_state_max_age_s = 0.0;
  double max_joint_deviation_rad = 0.0;
  int max_consecutive_overruns = 0;      ///< FAULT after so many overruns in a row; 0: never
  double approach_speed_fraction = 0.0;  ///< of the joint limits, to a new start pose
  double done_tolerance_m = 0.0;         ///< DONE within this of the path's end, else FAULT
  bool expect_robot_driver = false;      ///< no command before the driver's pose (SAFETY.md 9)
  double discovery_wait_s = 0.0;         ///< no command, no action taken before (SAFETY.md 6)
  /// The status (its percentiles take 512 values each) is made every so many cycles, and at once
  /// when the state changes.
  int status_every_cycles = 1;
  /// The controller's view (controller_view.hpp) is taken every so many cycles; 0: never (no
  /// ROS 2 markers, path or /tf_static).
  int view_every_cycles = 0;
};

/// needlesteerd's loop settings: run.rate_Hz and [daemon]'s; the status made at twice
/// daemon.status_rate_Hz, so that the one published is at most half its period old; the view at
/// ControllerView::kRate_Hz when [ros2] draws it.
[[nodiscard]] LoopSettings loop_settings(const config::Scenario& scenario);

class ControlLoop {
 public:
  /// Runs `session`; with an exchange, swaps in the sessions of new trajectories it offers while
  /// not inserting (IDLE or READY), and the fresh session a reset asks for (without an exchange
  /// a reset is refused). Not real-time safe (allocates nothing itself, but runs once, before).
  ControlLoop(InsertionSession& session, const LoopSettings& settings, ControlInputs& inputs,
              ControlOutputs& outputs, SessionExchange* exchange = nullptr);

  /// The thread's body: cycles until `stop` is set. Real-time safe once started.
  void run(const std::atomic<bool>& stop);

  /// One cycle at time now_ns (what run calls each period; public for tests). Real-time safe.
  void cycle(std::int64_t now_ns);

  /// Real-time safe.
  [[nodiscard]] const StateMachine& machine() const { return machine_; }
  /// The control thread's own counts: for it, and for others once it has stopped (others while
  /// it runs: ControlOutputs::cycle_count and overrun_count). Real-time safe.
  [[nodiscard]] const CycleCounts& counts() const { return clock_.counts(); }

 private:
  // read
  void adopt_offered_session();
  void apply_actions();
  void start();
  void request_reset();
  void check_setpoint(std::int64_t now_ns);
  void check_joint_state(std::int64_t now_ns);
  void check_measurements();
  void check_worker();
  void check_other_controllers();
  void check_thread_faults();
  [[nodiscard]] bool registering() const;
  void follow_measured_robot();
  // decide
  double next_progress(std::int64_t now_ns);
  CycleResult guarded_advance(double c);
  CycleResult advance(double c);
  CycleResult approach_start(double c);
  CycleResult held(double c);
  CycleResult held_by_session(CycleResult result);
  void judge_end(const CycleResult& result);
  void guard(CycleResult& result);
  void stand(CycleResult& result);
  /// FAULT with this reason, unless already in FAULT (the first reason stays).
  void fault(const fem::FaultText& reason);
  // write
  void write(const CycleResult& result, double step_s);

  // Ordered by alignment (the fixed-size Eigen vectors first), so the class is not padded.
  runtime::CommandGuard guard_;  ///< the last check of every command (ARCHITECTURE.md 5c)
  runtime::JointApproach approach_;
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
  TimedSetpoint setpoint_;
  CycleClock clock_;
  LoopSettings settings_;
  CycleWriter writer_;
  TrajectoryRejection rejection_;
  fem::FaultText fault_text_;  ///< scratch: a fault's reason with numbers in it
  SampleRejections rejections_;
  OtherControllers others_;
  runtime::ProgressLimiter progress_;  ///< the c the controller follows: the setpoint, limited
  OverrunWatch overruns_;
  EndCheck end_;
  MeasuredRobot robot_;
  std::int64_t now_ns_ = 0;  ///< the cycle's start
  StartupGate gate_;
  StateMachine machine_;
  bool have_setpoint_ = false;
  bool reset_pending_ = false;  ///< a reset asked for the fresh session it waits for
  bool at_start_ = true;  ///< the command has reached the session's start pose (else: approach)
};

}  // namespace needlesteer::daemon
