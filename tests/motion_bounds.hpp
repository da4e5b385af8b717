#pragma once
// A stream of joint commands, one a period (the daemon's, received or recorded, or a motion's of
// the test's own), judged by the command guard's own rule and limits (runtime/command_guard.hpp):
// how many commands the guard would have refused and why the first was, and the largest speed
// and acceleration asked for, as fractions of the joint limits. Each command is judged from the
// one before it in the stream, whether that one was refused or not: the stream is what was sent.
#include <algorithm>
#include <optional>
#include <string>
#include <utility>

#include "ipc/topics.hpp"
#include "robot/joint_limits.hpp"
#include "runtime/command_guard.hpp"

namespace needlesteer::testing {

class MotionBounds {
 public:
  /// start_rad: where the robot stands before the first command (none: the first command is
  /// where it stands, only judged finite and inside the limits).
  MotionBounds(robot::JointLimits limits, double period_s,
               std::optional<robot::JointVector> start_rad)
      : limits_(std::move(limits)), period_s_(period_s) {
    if (start_rad) {
      last_ = runtime::AdmittedCommand{.q_rad = *start_rad};
    }
  }

  /// The next command: positions, and the velocity it carries.
  void add(const robot::JointVector& q_rad,
           const robot::JointVector& qdot_rad_s = robot::JointVector::Zero()) {
    ++received_;
    const runtime::AdmittedCommand last = last_.value_or(runtime::AdmittedCommand{.q_rad = q_rad});
    fem::FaultText reason;
    if (!runtime::admissible(limits_, period_s_, last, q_rad, qdot_rad_s, reason)) {
      if (refused_++ == 0) {
        first_refusal_ = reason.c_str();
      }
    }
    const runtime::CommandMotion motion = runtime::command_motion(last, q_rad, period_s_);
    speed_ratio_ =
        std::max(speed_ratio_,
                 (motion.qdot_rad_s.array().abs() / limits_.speed_max_rad_s.array()).maxCoeff());
    acceleration_ratio_ = std::max(acceleration_ratio_, (motion.acceleration_rad_s2.array().abs() /
                                                         limits_.acceleration_max_rad_s2.array())
                                                            .maxCoeff());
    last_ = runtime::AdmittedCommand{q_rad, motion.qdot_rad_s};
  }

  void add(const ipc::JointCommand& command) {
    add(Eigen::Map<const robot::JointVector>(command.position_rad),
        Eigen::Map<const robot::JointVector>(command.velocity_rad_s));
  }

  [[nodiscard]] int received() const { return received_; }
  /// The commands the guard would not have sent.
  [[nodiscard]] int refused() const { return refused_; }
  /// Why the first of them would not have been ("" when none was refused).
  [[nodiscard]] const std::string& first_refusal() const { return first_refusal_; }
  /// The largest |qdot_i| / speed limit_i of the motions (qdot: the step over the period).
  [[nodiscard]] double speed_ratio() const { return speed_ratio_; }
  /// The largest |qddot_i| / acceleration limit_i of the motions (a stop is at rest at once).
  [[nodiscard]] double acceleration_ratio() const { return acceleration_ratio_; }

 private:
  robot::JointLimits limits_;
  double period_s_;
  std::optional<runtime::AdmittedCommand> last_;
  int received_ = 0;
  int refused_ = 0;
  std::string first_refusal_;
  double speed_ratio_ = 0.0;
  double acceleration_ratio_ = 0.0;
};

}  // namespace needlesteer::testing
