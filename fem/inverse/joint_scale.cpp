#include "fem/inverse/joint_scale.hpp"

#include <algorithm>
#include <cmath>

namespace needlesteer::fem {

JointMetric joint_metric(const robot::LinkFrames& X_RL, const Eigen::Isometry3d& X_RB,
                         double length_m) {
  const robot::Jacobian J = robot::SerialChain::geometric_jacobian(X_RL, X_RB.translation());
  const Eigen::Vector3d u = X_RB.linear().col(2);
  const Eigen::Matrix3d across = Eigen::Matrix3d::Identity() - u * u.transpose();
  JointMetric metric;
  for (int i = 0; i < robot::kJointCount; ++i) {
    const Eigen::Vector3d w = J.block<3, 1>(3, i);
    const double lever_m = length_m * (across * w).norm() + (across * J.block<3, 1>(0, i)).norm();
    metric.scale[i] = std::clamp(lever_m / length_m, kMinJointScale, 1.0);
    metric.roll_row_m[i] = length_m * u.dot(w);
  }
  return metric;
}

double wrist_singularity_angle(const robot::LinkFrames& X_RL) {
  const Eigen::Vector3d joint4 = X_RL[3].linear().col(2);
  const Eigen::Vector3d joint6 = X_RL[5].linear().col(2);
  return std::atan2(joint4.cross(joint6).norm(), joint4.dot(joint6));
}

}  // namespace needlesteer::fem
