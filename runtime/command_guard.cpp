#include "runtime/command_guard.hpp"

#include <cmath>
#include <utility>

namespace needlesteer::runtime {

namespace {

// Rounding of the controller's own limiting (joint_step) is not a violation.
constexpr double kRelativeSlack = 1e-6;
constexpr double kAbsoluteSlack_rad = 1e-12;

bool over(double value, double limit) {
  return !(std::abs(value) <= limit * (1.0 + kRelativeSlack) + kAbsoluteSlack_rad);
}

}  // namespace

CommandGuard::CommandGuard(robot::JointLimits limits, double period_s, robot::JointVector q_rad)
    : limits_(std::move(limits)), last_q_rad_(std::move(q_rad)), period_s_(period_s) {}

void CommandGuard::stand_at(const robot::JointVector& q_rad) {
  last_q_rad_ = q_rad;
  last_qdot_rad_s_.setZero();
}

bool CommandGuard::admit(const robot::JointVector& q_rad, const robot::JointVector& qdot_rad_s,
                         fem::FaultText& reason) {
  if (!finite_and_inside(q_rad, qdot_rad_s, reason)) {
    return false;
  }
  if (q_rad == last_q_rad_) {  // a stop
    last_qdot_rad_s_.setZero();
    return true;
  }
  const robot::JointVector moved_rad_s = (q_rad - last_q_rad_) / period_s_;
  if (!within_speed(moved_rad_s, "would move at", reason) ||
      !within_speed(qdot_rad_s, "has the velocity", reason) ||
      !within_acceleration(moved_rad_s, reason)) {
    return false;
  }
  last_q_rad_ = q_rad;
  last_qdot_rad_s_ = moved_rad_s;
  return true;
}

bool CommandGuard::finite_and_inside(const robot::JointVector& q_rad,
                                     const robot::JointVector& qdot_rad_s,
                                     fem::FaultText& reason) const {
  for (int i = 0; i < robot::kJointCount; ++i) {
    if (!std::isfinite(q_rad[i]) || !std::isfinite(qdot_rad_s[i])) {
      reason.format("the joint command is not finite (joint %d: %g rad, %g rad/s): not sent", i + 1,
                    q_rad[i], qdot_rad_s[i]);
      return false;
    }
  }
  if (const auto joint = limits_.first_violation(q_rad, kAbsoluteSlack_rad)) {
    const int i = *joint;
    reason.format("joint %d's command %.6f rad is outside its limits [%.6f, %.6f] rad: not sent",
                  i + 1, q_rad[i], limits_.lower_rad[i], limits_.upper_rad[i]);
    return false;
  }
  return true;
}

bool CommandGuard::within_speed(const robot::JointVector& qdot_rad_s, const char* what,
                                fem::FaultText& reason) const {
  for (int i = 0; i < robot::kJointCount; ++i) {
    if (over(qdot_rad_s[i], limits_.speed_max_rad_s[i])) {
      reason.format("joint %d's command %s %.4f rad/s, over its speed limit %.4f rad/s: not sent",
                    i + 1, what, qdot_rad_s[i], limits_.speed_max_rad_s[i]);
      return false;
    }
  }
  return true;
}

// The change of speed from the last command's, over one period.
bool CommandGuard::within_acceleration(const robot::JointVector& qdot_rad_s,
                                       fem::FaultText& reason) const {
  for (int i = 0; i < robot::kJointCount; ++i) {
    const double acceleration_rad_s2 = (qdot_rad_s[i] - last_qdot_rad_s_[i]) / period_s_;
    if (over(acceleration_rad_s2, limits_.acceleration_max_rad_s2[i])) {
      reason.format(
          "joint %d's command would accelerate at %.3f rad/s^2 (from %.4f to %.4f rad/s), over "
          "its acceleration limit %.3f rad/s^2: not sent",
          i + 1, acceleration_rad_s2, last_qdot_rad_s_[i], qdot_rad_s[i],
          limits_.acceleration_max_rad_s2[i]);
      return false;
    }
  }
  return true;
}

}  // namespace needlesteer::runtime
