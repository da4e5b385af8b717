#include "fem/inverse/joint_step.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Cholesky>

namespace needlesteer::fem {

robot::JointVector joint_step(const ObjectiveJacobian& J, const Eigen::Vector4d& T,
                              const robot::JointVector& q, const robot::JointLimits& limits,
                              const JointStepLimits& step) {
  Eigen::Matrix4d normal = J * J.transpose();
  normal.diagonal().array() += step.damping;
  robot::JointVector dq = -J.transpose() * normal.ldlt().solve(T);
  if (!dq.allFinite()) {
    return robot::JointVector::Zero();
  }
  // One scale for the whole step keeps its direction (the tip still moves towards the target).
  double scale = 1.0;
  for (int i = 0; i < dq.size(); ++i) {
    const double largest = std::min(step.max_step_rad, limits.speed_max_rad_s[i] * step.period_s);
    if (std::abs(dq[i]) > largest) {
      scale = std::min(scale, largest / std::abs(dq[i]));
    }
  }
  // Position limits: a joint at its limit stops there, the others keep their step.
  return limits.clamp(q + scale * dq) - q;
}

}  // namespace needlesteer::fem
