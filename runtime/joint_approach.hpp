#pragma once
// A limited-speed move to a new start pose (ARCHITECTURE.md section 5c: a new pose is approached,
// never jumped to): a straight line in joint space from where the robot stands, with a trapezoidal
// speed along it (accelerate, cruise, brake) inside a fraction of every joint's speed and
// acceleration limits, so that the command guard, which checks the full limits, never refuses it.
// One call per period. Real-time safe.
#include "robot/joint_limits.hpp"

namespace needlesteer::runtime {

class JointApproach {
 public:
  /// fraction in (0, 1]: of the joint speed and acceleration limits.
  JointApproach(const robot::JointLimits& limits, double period_s, double fraction);

  /// The next command from q_rad towards target_rad (target_rad itself once it is reached).
  [[nodiscard]] robot::JointVector next(const robot::JointVector& q_rad,
                                        const robot::JointVector& target_rad);
  /// The robot was held: the next move starts from rest.
  void stop() { speed_ = 0.0; }

 private:
  robot::JointVector speed_max_rad_s_;
  robot::JointVector acceleration_max_rad_s2_;
  double period_s_;
  double speed_ = 0.0;  ///< along the line: rad/s of the unit direction in joint space
};

}  // namespace needlesteer::runtime
