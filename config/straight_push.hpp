#pragma once
// The joint motion `needlesteer run --controller replay` follows when no joints file is given:
// the scenario's straight push ([replay] push), the needle base moved along the needle's own axis
// from the start pose, turned into joints by inverse kinematics at every control step.
#include "config/scenario.hpp"
#include "robot/joint_trajectory.hpp"

namespace needlesteer::config {

/// Samples the push at run.rate_Hz from t = 0 to its last knot, each IK seeded with the previous
/// joints. Throws ConfigError when the push leaves the robot's reach or joint limits.
robot::JointTrajectory straight_push(const Scenario& scenario, const StartPose& start);

}  // namespace needlesteer::config
