#include "robot/rotation.hpp"

#include <cmath>

namespace needlesteer::robot {

Eigen::Matrix3d rotation_from_rpy(const Eigen::Vector3d& rpy_rad) {
  return (Eigen::AngleAxisd(rpy_rad.z(), Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(rpy_rad.y(), Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(rpy_rad.x(), Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

Eigen::Vector3d rotation_vector(const Eigen::Matrix3d& R) {
  // Eigen's AngleAxis goes through a quaternion, which stays accurate near 0 and near pi.
  const Eigen::AngleAxisd angle_axis(R);
  return angle_axis.angle() * angle_axis.axis();
}

Eigen::Vector3d rotation_vector_between(const Eigen::Vector3d& from, const Eigen::Vector3d& to) {
  const Eigen::Vector3d cross = from.cross(to);
  const double sin_angle = cross.norm();
  const double angle = std::atan2(sin_angle, from.dot(to));
  if (sin_angle > 1e-12) {
    return angle * cross / sin_angle;
  }
  if (angle < 1.0) {
    return Eigen::Vector3d::Zero();  // parallel
  }
  // Opposite: any axis perpendicular to from.
  Eigen::Vector3d axis = from.unitOrthogonal();
  return angle * axis;
}

}  // namespace needlesteer::robot
