#pragma once
// The control cycle's checks of what it read (the "read" of read, decide, write): pure functions
// and small counters of their own, so that each rule is tested without a loop. Every function is
// real-time safe: no allocation, no lock, no I/O; a reason is formatted into fixed-size text.
#include <array>
#include <cstdint>
#include <utility>

#include "daemon/loop_mailboxes.hpp"
#include "fem/sim/fault_text.hpp"
#include "robot/joint_vector.hpp"

namespace needlesteer::daemon {

/// How far a robot driver's measurement may be from what the loop expects.
struct JointStateLimits {
  double max_age_s = 0.0;          ///< daemon.joint_state_max_age_s
  double max_deviation_rad = 0.0;  ///< daemon.max_joint_deviation_rad
};

/// Seconds from then_ns to now_ns (CLOCK_MONOTONIC).
[[nodiscard]] inline double seconds_since(std::int64_t then_ns, std::int64_t now_ns) {
  return static_cast<double>(now_ns - then_ns) * 1e-9;
}

/// HOLD while there is no setpoint or the newest is older than max_age_s.
[[nodiscard]] bool setpoint_stale(bool have_setpoint, const TimedSetpoint& setpoint,
                                  std::int64_t now_ns, double max_age_s);

/// One controller per robot: true, with the reason, while another writes this robot's joint
/// commands (then no command is sent).
[[nodiscard]] bool another_controller(const OtherControllers& others, fem::FaultText& reason);

/// The robot's following error, measured - answered (the command the measurement answers), when
/// the measurement may drive the step; otherwise false with the reason (no measurement yet, too
/// old: the driver stopped, a joint too far off: the robot does not follow; a NaN is too far).
[[nodiscard]] bool following_error(const TimedJointState& measured,
                                   const robot::JointVector& answered_rad, std::int64_t now_ns,
                                   const JointStateLimits& limits, robot::JointVector& error_rad,
                                   fem::FaultText& reason);

/// The last commands by sequence number, so that a measured joint state is compared with the
/// command it answers (its latency then does not turn into a delay in the loop).
class CommandHistory {
 public:
  void record(std::uint32_t sequence_number, const robot::JointVector& q_rad);
  /// The command of that number while it is remembered (0 is "not known"); otherwise fallback.
  [[nodiscard]] const robot::JointVector& answered(std::uint32_t sequence_number,
                                                   const robot::JointVector& fallback) const;
  /// Where on the path of the remembered commands (straight between consecutive ones) a robot
  /// that lags behind them stands, for a measurement that does not say which command it answers:
  /// the point of that path nearest to measured_rad (the newest of equals). A position
  /// controller's robot is on it, at a command (a forward_position_controller's) or between two
  /// (a joint_trajectory_controller's, which interpolates); fallback while none is remembered.
  [[nodiscard]] robot::JointVector on_path(const robot::JointVector& measured_rad,
                                           const robot::JointVector& fallback) const;

 private:
  /// The command of that number, or null when it is not remembered.
  [[nodiscard]] const robot::JointVector* remembered(std::uint32_t sequence_number) const;

  std::array<std::pair<std::uint32_t, robot::JointVector>, 64> recent_{};
  std::uint32_t newest_ = 0;
};

/// Overruns in a row: the control step that overruns its period so many times is a FAULT.
class OverrunWatch {
 public:
  /// limit: daemon.max_consecutive_overruns (0: never).
  explicit OverrunWatch(int limit) : limit_(limit) {}
  /// After a cycle, with the clock's overrun count so far: true once the limit is reached.
  bool exceeded(std::uint64_t overruns);

 private:
  std::uint64_t seen_ = 0;
  int limit_;
  int in_a_row_ = 0;
};

}  // namespace needlesteer::daemon
