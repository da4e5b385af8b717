#include "robot/serial_chain.hpp"

#include <numbers>

namespace needlesteer::robot {

namespace {
constexpr double kDeg = std::numbers::pi / 180.0;
}

// Both arguments are small fixed-size values: copying them is the right thing.
// NOLINTNEXTLINE(modernize-pass-by-value)
SerialChain::SerialChain(const DhTable& links, const JointLimits& limits)
    : links_(links), limits_(limits) {}

SerialChain SerialChain::rv1a() {
  // Standard DH table fitted to the public RV-1A model (robot-rv1a.md), SI units.
  const DhTable links{{
      {0.300, 0.000, -90.0 * kDeg, 0.0},
      {0.000, 0.250, 0.0, -90.0 * kDeg},
      {0.000, 0.090, -90.0 * kDeg, -90.0 * kDeg},
      {0.160, 0.000, 90.0 * kDeg, 0.0},
      {0.000, 0.000, -90.0 * kDeg, 0.0},
      {0.072, 0.000, 0.0, 180.0 * kDeg},
  }};
  JointLimits limits;
  limits.lower_rad << -150, -60, 60, -160, -90, -200;
  limits.upper_rad << 150, 120, 155, 160, 90, 200;
  // RV-2AJ sibling's published maxima; J4 is not listed there, 180 deg/s is an assumption.
  limits.speed_max_rad_s << 180, 90, 135, 180, 180, 210;
  // No acceleration is published: an assumption, each joint at full speed in 0.2 s.
  limits.acceleration_max_rad_s2 = 5.0 * limits.speed_max_rad_s;
  limits.lower_rad *= kDeg;
  limits.upper_rad *= kDeg;
  limits.speed_max_rad_s *= kDeg;
  limits.acceleration_max_rad_s2 *= kDeg;
  return {links, limits};
}

LinkFrames SerialChain::forward_kinematics(const JointVector& q_rad) const {
  LinkFrames X_RL;
  X_RL[0] = Eigen::Isometry3d::Identity();
  for (int i = 0; i < kJointCount; ++i) {
    const auto link = static_cast<std::size_t>(i);
    X_RL[link + 1] = X_RL[link] * dh_transform(links_[link], q_rad[i]);
  }
  return X_RL;
}

Eigen::Isometry3d SerialChain::flange_pose(const JointVector& q_rad) const {
  return forward_kinematics(q_rad)[kJointCount];
}

Jacobian SerialChain::geometric_jacobian(const LinkFrames& X_RL, const Eigen::Vector3d& p_RP) {
  Jacobian J;
  for (int i = 0; i < kJointCount; ++i) {
    // Joint i+1 (1-based) turns about the z axis of link frame i (standard DH).
    const Eigen::Isometry3d& X_RJ = X_RL[static_cast<std::size_t>(i)];
    const Eigen::Vector3d z_R = X_RJ.linear().col(2);
    J.block<3, 1>(0, i) = z_R.cross(p_RP - X_RJ.translation());
    J.block<3, 1>(3, i) = z_R;
  }
  return J;
}

}  // namespace needlesteer::robot
