#include "robot/joint_limits.hpp"

namespace needlesteer::robot {

bool JointLimits::contains(const JointVector& q_rad, double tolerance_rad) const {
  return !first_violation(q_rad, tolerance_rad).has_value();
}

JointVector JointLimits::clamp(const JointVector& q_rad) const {
  return q_rad.cwiseMax(lower_rad).cwiseMin(upper_rad);
}

std::optional<int> JointLimits::first_violation(const JointVector& q_rad,
                                                double tolerance_rad) const {
  for (int i = 0; i < kJointCount; ++i) {
    if (q_rad[i] < lower_rad[i] - tolerance_rad || q_rad[i] > upper_rad[i] + tolerance_rad) {
      return i;
    }
  }
  return std::nullopt;
}

JointVector JointLimits::middle() const { return 0.5 * (lower_rad + upper_rad); }

}  // namespace needlesteer::robot
