#pragma once
// Numerical inverse kinematics: damped least squares with error-dependent damping (Sugihara,
// "Solvability-unconcerned inverse kinematics by the Levenberg-Marquardt method", IEEE T-RO 2011),
// iterates projected onto the joint limits, and seeded random restarts when a start gets stuck.
// Used off the control path (placing the needle at its start pose), so it may allocate.
#include <cstdint>
#include <string>

#include <Eigen/Geometry>

#include "robot/serial_chain.hpp"

namespace needlesteer::robot {

/// What the tool frame T must reach, in the robot base frame R.
struct IkTarget {
  Eigen::Isometry3d X_RT = Eigen::Isometry3d::Identity();
  /// Full pose (false) or only the position and the direction of T's z axis (true): the roll
  /// about a needle's own axis does not matter for placing it.
  bool axis_only = false;
};

struct IkOptions {
  int max_iterations = 300;
  int restarts = 32;  ///< random restarts after the seed, inside the joint limits
  std::uint32_t random_seed = 20260101;
  double position_tolerance_m = 1e-9;
  double rotation_tolerance_rad = 1e-9;
  double damping_bias = 1e-6;  ///< Sugihara's w_bar: keeps the step finite at singularities
};

struct IkResult {
  JointVector q_rad = JointVector::Zero();
  bool converged = false;
  double position_error_m = 0.0;
  double rotation_error_rad = 0.0;
  int iterations = 0;  ///< summed over all attempts
  int attempts = 0;
};

/// Joints that bring the tool frame T (pose X_ET in the flange frame E) onto target, within the
/// chain's joint limits, starting from q_seed_rad (the result closest to the seed wins when the
/// seed converges). When no attempt converges, the best one is returned with converged = false.
IkResult solve_ik(const SerialChain& chain, const Eigen::Isometry3d& X_ET, const IkTarget& target,
                  const JointVector& q_seed_rad, const IkOptions& options = {});

/// One-line description of a result, for messages ("reached" or the remaining errors).
std::string describe(const IkResult& result);

}  // namespace needlesteer::robot
