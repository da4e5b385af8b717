#pragma once
// Fixed-size types for the 6-axis arm: fixed sizes keep every kinematic call allocation-free, so
// the control thread may use them (ARCHITECTURE.md section 3).
#include <Eigen/Core>

namespace needlesteer::robot {

inline constexpr int kJointCount = 6;

/// Joint positions (rad), speeds (rad/s) or steps (rad), ordered J1..J6.
using JointVector = Eigen::Matrix<double, kJointCount, 1>;

/// Geometric Jacobian: rows 0-2 the translational velocity of a point (m/s per rad/s), rows 3-5 the
/// angular velocity (rad/s per rad/s), both expressed in the robot base frame R.
using Jacobian = Eigen::Matrix<double, 6, kJointCount>;

}  // namespace needlesteer::robot
