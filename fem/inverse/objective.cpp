#include "fem/inverse/objective.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

namespace needlesteer::fem {

double angle_between(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b));
}

double pursuit_weight(double path_curvature_per_m, double needle_yield_curvature_per_m) {
  return std::clamp(path_curvature_per_m / needle_yield_curvature_per_m - 1.0, 0.0, 1.0);
}

Objective evaluate_objective(const ObjectiveInputs& in, const ObjectiveWeights& weights) {
  Objective out;
  out.e = in.p_target - in.p_tip;
  out.theta1_rad = angle_between(in.u_tip, in.u_path);
  out.theta2_rad = angle_between(in.u_base, in.p_entry - in.p_base);
  out.w2 = std::clamp(in.inserted_depth_m / weights.blend_depth_m, 0.0, 1.0);
  // The pursuit comes in over the blend depth, as theta2 does: just after the puncture the short
  // shaft in the gel holds the tip's direction, and turning the base towards the pursuit point
  // bent the needle at its holder (to the stress bound within 7 mm of depth) more than it turned
  // the tip.
  out.wp = in.pursuit_weight * out.w2;
  const Eigen::Vector3d tangent_rows = out.e + weights.lookahead_m * (in.u_path - in.u_tip);
  // The pursuit steers: across the needle it aims the tip's line at p_pursuit; along the needle
  // it reads e, as the tangent rows do to second order in theta1 (theirs: u.e - L (1 - cos
  // theta1)); ObjectiveWeights::pursuit_m.
  const Eigen::Vector3d ahead = in.p_pursuit - (in.p_tip + weights.pursuit_m * in.u_tip);
  const Eigen::Vector3d pursuit_rows = ahead + in.u_tip * in.u_tip.dot(out.e - ahead);
  out.T.head<3>() = (1.0 - out.wp) * tangent_rows + out.wp * pursuit_rows;
  out.T[3] = weights.angle_weight_m * ((1.0 - out.w2) * out.theta1_rad + out.w2 * out.theta2_rad);
  return out;
}

}  // namespace needlesteer::fem
