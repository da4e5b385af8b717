#pragma once
// The robot as its driver measures it (the joint_state topic), as the control cycle reads it.
// An insertion is measured when a driver is there at its start; then every step starts from the
// measured joints, and a measurement that is missing, stale or far from the command is a FAULT.
// Not stepping, the measurements after a start-up or a reset may move the held command to where
// the robot stands (the anchor), once they agree: kAgreeingSamples in a row within kAgreement_rad
// of each other on every joint (a robot standing still; one moved by hand, or a driver that
// publishes a default pose before its first reading, does not agree). Real-time safe.
#include <cstdint>

#include "daemon/input_checks.hpp"
#include "daemon/loop_mailboxes.hpp"
#include "runtime/latest_value.hpp"

namespace needlesteer::daemon {

class MeasuredRobot {
 public:
  /// Consecutive samples that must agree before the robot's pose is known (at a driver's 40 Hz
  /// or more, within an eighth of a second).
  static constexpr int kAgreeingSamples = 5;
  /// How far apart they may be on any joint: encoder noise, not motion (0.06 degrees).
  static constexpr double kAgreement_rad = 1e-3;

  explicit MeasuredRobot(const JointStateLimits& limits) : limits_(limits) {}

  /// At START: measured when a robot driver is matched on joint_state or a fresh measurement came;
  /// otherwise the robot is virtual (the command is where it is), however many insertions ago a
  /// driver last published.
  void start(std::int64_t now_ns, bool driver_matched);
  /// After a reset: the next agreeing measurements may move the hold again.
  void expect_anchor() {
    anchor_pending_ = true;
    agreeing_ = 0;
  }

  enum class Reading {
    none,       ///< nothing for the cycle to do
    anchor,     ///< not stepping: move the hold to position_rad() (once)
    following,  ///< stepping from the measured joints: the last command plus error_rad
    fault,      ///< stepping on a measurement that cannot be used (the reason)
  };
  /// The cycle's reading of the mailbox. commands: what the measurement may answer; last_rad: the
  /// last command (what it is compared with when the answered one is not known).
  Reading read(runtime::LatestValue<TimedJointState>& mailbox, bool stepping, std::int64_t now_ns,
               const CommandHistory& commands, const robot::JointVector& last_rad,
               robot::JointVector& error_rad, fem::FaultText& reason);

  [[nodiscard]] const robot::JointVector& position_rad() const { return newest_.position_rad; }
  /// The measurements agreed on a pose at least once since start-up (an anchor was read).
  [[nodiscard]] bool pose_known() const { return pose_known_; }

 private:
  /// Counts the newest sample into the run of agreeing ones; true once the run is long enough.
  bool agreed();

  TimedJointState newest_;
  robot::JointVector run_first_rad_ = robot::JointVector::Zero();  ///< the run's first sample
  JointStateLimits limits_;
  int agreeing_ = 0;            ///< samples in the run agreeing with run_first_rad_
  bool measured_ = false;       ///< this insertion has a driver: its joints are the robot's
  bool anchor_pending_ = true;  ///< the hold may move to the measured joints
  bool pose_known_ = false;
};

}  // namespace needlesteer::daemon
