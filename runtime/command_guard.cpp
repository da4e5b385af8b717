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

bool finite_and_inside(const robot::JointLimits& limits, const robot::JointVector& q_rad,
                       const robot::JointVector& qdot_rad_s, fem::FaultText& reason) {
  for (int i = 0; i < robot::kJointCount; ++i) {
    if (!std::isfinite(q_rad[i]) || !std::isfinite(qdot_rad_s[i])) {
      reason.format("the joint command is not finite (joint %d: %g rad, %g rad/s): not sent", i + 1,
                    q_rad[i], qdot_rad_s[i]);
      return false;
    }
  }
  if (const auto joint = limits.first_violation(q_rad, kAbsoluteSlack_rad)) {
    const int i = *joint;
    reason.format("joint %d's command %.6f rad is outside its limits [%.6f, %.6f] rad: not sent",
                  i + 1, q_rad[i], limits.lower_rad[i], limits.upper_rad[i]);
    return false;
  }
  return true;
}

bool within_speed(const robot::JointLimits& limits, const robot::JointVector& qdot_rad_s,
                  const char* what, fem::FaultText& reason) {
  for (int i = 0; i < robot::kJointCount; ++i) {
    if (over(qdot_rad_s[i], limits.speed_max_rad_s[i])) {
      reason.format("joint %d's command %s %.4f rad/s, over its speed limit %.4f rad/s: not sent",
                    i + 1, what, qdot_rad_s[i], limits.speed_max_rad_s[i]);
      return false;
    }
  }
  return true;
}

bool within_acceleration(const robot::JointLimits& limits, const AdmittedCommand& last,
                         const CommandMotion& motion, fem::FaultText& reason) {
  for (int i = 0; i < robot::kJointCount; ++i) {
    if (over(motion.acceleration_rad_s2[i], limits.acceleration_max_rad_s2[i])) {
      reason.format(
          "joint %d's command would accelerate at %.3f rad/s^2 (from %.4f to %.4f rad/s), over "
          "its acceleration limit %.3f rad/s^2: not sent",
          i + 1, motion.acceleration_rad_s2[i], last.qdot_rad_s[i], motion.qdot_rad_s[i],
          limits.acceleration_max_rad_s2[i]);
      return false;
    }
  }
  return true;
}

}  // namespace

CommandMotion command_motion(const AdmittedCommand& last, const robot::JointVector& q_rad,
                             double period_s) {
  if (q_rad == last.q_rad) {
    return {robot::JointVector::Zero(), robot::JointVector::Zero(), true};
  }
  const robot::JointVector qdot_rad_s = (q_rad - last.q_rad) / period_s;
  return {qdot_rad_s, (qdot_rad_s - last.qdot_rad_s) / period_s, false};
}

bool admissible(const robot::JointLimits& limits, double period_s, const AdmittedCommand& last,
                const robot::JointVector& q_rad, const robot::JointVector& qdot_rad_s,
                fem::FaultText& reason) {
  if (!finite_and_inside(limits, q_rad, qdot_rad_s, reason)) {
    return false;
  }
  const CommandMotion motion = command_motion(last, q_rad, period_s);
  return motion.stop || (within_speed(limits, motion.qdot_rad_s, "would move at", reason) &&
                         within_speed(limits, qdot_rad_s, "has the velocity", reason) &&
                         within_acceleration(limits, last, motion, reason));
}

CommandGuard::CommandGuard(robot::JointLimits limits, double period_s, robot::JointVector q_rad)
    : limits_(std::move(limits)), last_{.q_rad = std::move(q_rad)}, period_s_(period_s) {}

void CommandGuard::stand_at(const robot::JointVector& q_rad) { last_ = {.q_rad = q_rad}; }

bool CommandGuard::admit(const robot::JointVector& q_rad, const robot::JointVector& qdot_rad_s,
                         fem::FaultText& reason) {
  if (!admissible(limits_, period_s_, last_, q_rad, qdot_rad_s, reason)) {
    return false;
  }
  last_ = {q_rad, command_motion(last_, q_rad, period_s_).qdot_rad_s};
  return true;
}

}  // namespace needlesteer::runtime
