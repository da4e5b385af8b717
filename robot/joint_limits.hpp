#pragma once
#include <optional>

#include "robot/joint_vector.hpp"

namespace needlesteer::robot {

/// Joint position, speed and acceleration limits of the arm.
struct JointLimits {
  JointVector lower_rad = JointVector::Constant(-3.14159);
  JointVector upper_rad = JointVector::Constant(3.14159);
  JointVector speed_max_rad_s = JointVector::Constant(1.0);
  JointVector acceleration_max_rad_s2 = JointVector::Constant(5.0);

  /// True when every joint lies within [lower, upper] (inclusive, with tolerance_rad). Real-time
  /// safe.
  [[nodiscard]] bool contains(const JointVector& q_rad, double tolerance_rad = 0.0) const;
  /// q_rad projected onto the box [lower, upper]. Real-time safe.
  [[nodiscard]] JointVector clamp(const JointVector& q_rad) const;
  /// Index of the first joint outside its range, if any. Real-time safe.
  [[nodiscard]] std::optional<int> first_violation(const JointVector& q_rad,
                                                   double tolerance_rad = 0.0) const;
  /// Middle of each joint's range.
  [[nodiscard]] JointVector middle() const;
};

}  // namespace needlesteer::robot
