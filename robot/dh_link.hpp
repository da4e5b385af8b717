#pragma once
// One link of a serial chain in standard Denavit-Hartenberg form (robot-rv1a.md):
//   T_i = Rot_z(theta_i) Trans_z(d_i) Trans_x(a_i) Rot_x(alpha_i),  theta_i = q_i + theta_offset_i.
#include <Eigen/Geometry>

namespace needlesteer::robot {

struct DhLink {
  double d_m = 0.0;
  double a_m = 0.0;
  double alpha_rad = 0.0;
  double theta_offset_rad = 0.0;
};

/// X_{i-1,i}: pose of link frame i in link frame i-1 for joint position q_rad. Real-time safe.
Eigen::Isometry3d dh_transform(const DhLink& link, double q_rad);

}  // namespace needlesteer::robot
