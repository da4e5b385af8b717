#include "robot/dh_link.hpp"

#include <cmath>

namespace needlesteer::robot {

Eigen::Isometry3d dh_transform(const DhLink& link, double q_rad) {
  const double theta = q_rad + link.theta_offset_rad;
  const double ct = std::cos(theta);
  const double st = std::sin(theta);
  const double ca = std::cos(link.alpha_rad);
  const double sa = std::sin(link.alpha_rad);
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  // Closed form of Rot_z(theta) Trans_z(d) Trans_x(a) Rot_x(alpha).
  X.linear() << ct, -st * ca, st * sa,  //
      st, ct * ca, -ct * sa,            //
      0.0, sa, ca;
  X.translation() << link.a_m * ct, link.a_m * st, link.d_m;
  return X;
}

}  // namespace needlesteer::robot
