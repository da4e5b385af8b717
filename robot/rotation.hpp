#pragma once
// Small rotation helpers shared by kinematics and configuration.
#include <Eigen/Geometry>

namespace needlesteer::robot {

/// R = Rot_z(yaw) Rot_y(pitch) Rot_x(roll): roll, pitch, yaw about fixed x, y, z axes, in that
/// order. This is the convention of every *_rpy_deg configuration key.
Eigen::Matrix3d rotation_from_rpy(const Eigen::Vector3d& rpy_rad);

/// Rotation vector (axis * angle, angle in [0, pi]) of R: the logarithm map of SO(3).
/// Real-time safe.
Eigen::Vector3d rotation_vector(const Eigen::Matrix3d& R);

/// Rotation vector of the smallest rotation that turns unit vector from into unit vector to.
/// For opposite vectors an arbitrary axis perpendicular to from is used. Real-time safe.
Eigen::Vector3d rotation_vector_between(const Eigen::Vector3d& from, const Eigen::Vector3d& to);

}  // namespace needlesteer::robot
