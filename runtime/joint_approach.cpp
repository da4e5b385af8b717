#include "runtime/joint_approach.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace needlesteer::runtime {

JointApproach::JointApproach(const robot::JointLimits& limits, double period_s, double fraction)
    : speed_max_rad_s_(fraction * limits.speed_max_rad_s),
      acceleration_max_rad_s2_(fraction * limits.acceleration_max_rad_s2),
      period_s_(period_s) {}

robot::JointVector JointApproach::next(const robot::JointVector& q_rad,
                                       const robot::JointVector& target_rad) {
  const robot::JointVector remaining = target_rad - q_rad;
  const double distance = remaining.norm();
  if (!(distance > 0.0)) {
    speed_ = 0.0;
    return target_rad;
  }
  const robot::JointVector direction = remaining / distance;
  // The line's speed and acceleration: those at which the first joint reaches its bound.
  double speed_max = std::numeric_limits<double>::infinity();
  double acceleration_max = std::numeric_limits<double>::infinity();
  for (int i = 0; i < robot::kJointCount; ++i) {
    if (direction[i] != 0.0) {
      speed_max = std::min(speed_max, speed_max_rad_s_[i] / std::abs(direction[i]));
      acceleration_max =
          std::min(acceleration_max, acceleration_max_rad_s2_[i] / std::abs(direction[i]));
    }
  }
  // Faster by one period's acceleration, no faster than the line allows, and slow enough to brake
  // before the target.
  speed_ = std::min({speed_ + acceleration_max * period_s_, speed_max,
                     std::sqrt(2.0 * acceleration_max * distance)});
  if (speed_ * period_s_ >= distance) {
    speed_ = 0.0;
    return target_rad;
  }
  return q_rad + direction * (speed_ * period_s_);
}

}  // namespace needlesteer::runtime
