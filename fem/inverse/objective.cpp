#include "fem/inverse/objective.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

namespace needlesteer::fem {

double angle_between(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b));
}

Objective evaluate_objective(const ObjectiveInputs& in, const ObjectiveWeights& weights) {
  Objective out;
  out.e = in.p_target - in.p_tip;
  out.theta1_rad = angle_between(in.u_tip, in.u_path);
  out.theta2_rad = angle_between(in.u_base, in.p_entry - in.p_base);
  out.w2 = std::clamp(in.inserted_depth_m / weights.blend_depth_m, 0.0, 1.0);
  out.T.head<3>() = out.e + weights.lookahead_m * (in.u_path - in.u_tip);
  out.T[3] = weights.angle_weight_m * ((1.0 - out.w2) * out.theta1_rad + out.w2 * out.theta2_rad);
  return out;
}

}  // namespace needlesteer::fem
