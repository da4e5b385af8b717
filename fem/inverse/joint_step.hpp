#pragma once
// The joint step of the inverse controller (paper section IV): dq solving J dq = -T in the damped
// least-squares sense (a damped pseudo-inverse: the minimum-norm solution when J has full row
// rank, bounded near singularities), then limited: the whole step is scaled down so that no joint
// moves more than max_step_rad (and its speed limit over one period) and none leaves its
// position limits.
#include <Eigen/Core>

#include "robot/joint_limits.hpp"
#include "robot/joint_vector.hpp"

namespace needlesteer::fem {

using ObjectiveJacobian = Eigen::Matrix<double, 4, 6>;

struct JointStepLimits {
  double damping = 0.0;       ///< lambda^2 added to J J^T
  double max_step_rad = 0.0;  ///< per joint and step
  double period_s = 0.0;      ///< control period, for the speed limits
};

/// Real-time safe.
robot::JointVector joint_step(const ObjectiveJacobian& J, const Eigen::Vector4d& T,
                              const robot::JointVector& q, const robot::JointLimits& limits,
                              const JointStepLimits& step);

}  // namespace needlesteer::fem
