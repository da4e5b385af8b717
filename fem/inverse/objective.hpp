#pragma once
// The objective T of the inverse step (paper eq. 13), in R^4: the tip error e = t - n (m; t the
// desired point, n the tip) and one angle row w1 theta1 + w2 theta2 (rad):
//   theta1, the angle between the tip's direction and the path's tangent at t;
//   theta2, the angle between the needle base's direction and the direction from the base to the
//           entry point (the needle pivots about its entry hole instead of tearing it).
// The blend follows the paper's prose (ARCHITECTURE.md section 1), not its formula for k, which
// contradicts it: outside the gel only theta1 counts (w1 = 1, w2 = 0); deeper than d (the blend
// depth) only theta2 (w1 = 0, w2 = 1); linearly in between, by the inserted depth.
// The tip rows are e read a look-ahead L ahead of the tip; where the path bends more sharply than
// the needle can, they aim at the path's point L_p ahead instead (pure pursuit), see
// ObjectiveWeights and docs/controller.md.
#include <Eigen/Core>

namespace needlesteer::fem {

/// What the objective is evaluated from (all in W).
struct ObjectiveInputs {
  Eigen::Vector3d p_tip = Eigen::Vector3d::Zero();
  Eigen::Vector3d u_tip = Eigen::Vector3d::UnitZ();  ///< unit tip direction
  Eigen::Vector3d p_base = Eigen::Vector3d::Zero();
  Eigen::Vector3d u_base = Eigen::Vector3d::UnitZ();   ///< unit needle direction at its base
  Eigen::Vector3d p_target = Eigen::Vector3d::Zero();  ///< t(c)
  Eigen::Vector3d u_path = Eigen::Vector3d::UnitZ();   ///< path tangent at t(c)
  Eigen::Vector3d p_entry = Eigen::Vector3d::Zero();
  double inserted_depth_m = 0.0;                        ///< 0 before puncture
  Eigen::Vector3d p_pursuit = Eigen::Vector3d::Zero();  ///< the path's point L_p ahead of t
  /// The path's weight of the pursuit rows, pursuit_weight() of its curvature ahead, in [0, 1]
  /// (0 ignores p_pursuit); the objective's w_p is this times w2.
  double pursuit_weight = 0.0;
};

struct Objective {
  Eigen::Vector4d T = Eigen::Vector4d::Zero();  ///< (e, angle_weight (w1 theta1 + w2 theta2))
  Eigen::Vector3d e = Eigen::Vector3d::Zero();
  double theta1_rad = 0.0;
  double theta2_rad = 0.0;
  double w2 = 0.0;  ///< blend weight of theta2 (w1 = 1 - w2)
  double wp = 0.0;  ///< weight of the pursuit rows in the tip rows: pursuit_weight times w2
};

/// Angle between two vectors, [0, pi], accurate near 0 (atan2 of |a x b| and a . b).
double angle_between(const Eigen::Vector3d& a, const Eigen::Vector3d& b);

struct ObjectiveWeights {
  double blend_depth_m = 0.02;  ///< d
  /// The angle row is T[3] = angle_weight_m (w1 theta1 + w2 theta2): a weight (m/rad) that puts
  /// the angles in the same unit as e, so that the damped and limited steps, which do not solve
  /// T = 0 exactly, trade a millimetre of tip error against angle_weight_m^-1 mm of angle, not
  /// against a radian. It does not move the zero of T.
  double angle_weight_m = 0.005;
  /// L: the tip rows are T[0..2] = e + L (u_path - u_tip), the error of the point L ahead of the
  /// tip along its direction against the point L ahead of t along the path's tangent. |u_path -
  /// u_tip| is theta1 as a vector, so L = 0 is the paper's objective; L > 0 gives the step the
  /// tip's heading to correct a lateral error with, which the tip's position alone barely has once
  /// the shaft is held by the gel (docs/controller.md). Zero at the same state as e = 0 on a path
  /// followed with its tangent.
  double lookahead_m = 0.0;
  /// L_p: the pursuit rows compare the point L_p ahead of the tip along its direction with the
  /// path's point L_p ahead of t along the path (not its tangent), p_pursuit - (n + L_p u_tip),
  /// across the needle: they turn the tip towards where the path goes, at the price of cutting its
  /// bends. Along the needle (u_tip) they are e's component, as in the tangent rows: p_pursuit
  /// lies less than L_p ahead along the chord of a bend, and the tip lagged t by up to 2 mm when
  /// the pursuit set the depth as well. The tip rows are (1 - w_p) (tangent rows) + w_p (pursuit
  /// rows), w_p = ObjectiveInputs::pursuit_weight times w2: the pursuit comes in over the blend
  /// depth d.
  double pursuit_m = 0.0;
};

/// The path's weight of the pursuit rows (w_p is it times w2): 0 while the path's curvature within
/// L_p ahead stays within the needle's elastic curvature (sigma_y / (E r): the needle bends along
/// the path without yielding, and the tangent rows track it exactly), rising linearly to 1 at
/// twice it (the needle cannot follow the bend, so it is better anticipated than chased).
double pursuit_weight(double path_curvature_per_m, double needle_yield_curvature_per_m);

/// Real-time safe.
Objective evaluate_objective(const ObjectiveInputs& in, const ObjectiveWeights& weights);

}  // namespace needlesteer::fem
