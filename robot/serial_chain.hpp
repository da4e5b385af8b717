#pragma once
// Serial chain of revolute joints from a standard DH table (robot-rv1a.md): forward kinematics of
// all link frames and the geometric Jacobian of a point attached to the flange.
// All poses are in the robot base frame R; X_RE is the flange (end effector E) in R.
#include <array>

#include <Eigen/Geometry>

#include "robot/dh_link.hpp"
#include "robot/joint_limits.hpp"
#include "robot/joint_vector.hpp"

namespace needlesteer::robot {

using DhTable = std::array<DhLink, kJointCount>;

/// X_RL[i] is the pose of link frame i in the robot base frame R: X_RL[0] is the base (identity),
/// X_RL[6] the flange E.
using LinkFrames = std::array<Eigen::Isometry3d, kJointCount + 1>;

class SerialChain {
 public:
  SerialChain(const DhTable& links, const JointLimits& limits);

  /// The Mitsubishi RV-1A default of robot-rv1a.md (DH table, joint limits, approximate speeds).
  static SerialChain rv1a();

  [[nodiscard]] const DhTable& links() const { return links_; }
  [[nodiscard]] const JointLimits& limits() const { return limits_; }

  /// All link frames for joint positions q_rad. Real-time safe.
  [[nodiscard]] LinkFrames forward_kinematics(const JointVector& q_rad) const;
  /// X_RE: flange pose in the base frame. Real-time safe.
  [[nodiscard]] Eigen::Isometry3d flange_pose(const JointVector& q_rad) const;

  /// Geometric Jacobian of point P rigidly attached to the flange, P given in R (p_RP), for the
  /// frames of the same q. Rows 0-2: dp_RP/dq; rows 3-5: angular velocity of E in R. Real-time
  /// safe.
  [[nodiscard]] static Jacobian geometric_jacobian(const LinkFrames& X_RL,
                                                   const Eigen::Vector3d& p_RP);

 private:
  DhTable links_;
  JointLimits limits_;
};

}  // namespace needlesteer::robot
