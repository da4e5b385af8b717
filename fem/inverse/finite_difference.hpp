#pragma once
// The numerical Jacobian of the objective (paper eq. 14): for each joint i, the objective with the
// robot moved by dq along joint i. Forward differences, as the paper: (T(q + dq e_i) - T(q)) / dq,
// 6 extra evaluations, each one constraint solve that reuses H and W. Central differences:
// (T(q + dq e_i) - T(q - dq e_i)) / 2 dq, 12 evaluations, exact to second order: the robot's
// kinematics and the objective's angles curve over a step of dq (0.1 rad moves the tip 30 mm),
// and forward differences made the tracking depend on dq (docs/controller.md).
#include "fem/inverse/joint_step.hpp"

namespace needlesteer::fem {

/// How the Jacobian of eq. (14) is differenced: forward (the paper: 6 constraint solves) or central
/// (12: second-order accurate, docs/controller.md).
enum class FiniteDifferences { forward, central };

/// T_of(q) evaluates the rows (a fixed-size vector) at joints q. Real-time safe when T_of is.
template <class ObjectiveOf, class Rows>
Eigen::Matrix<double, Rows::RowsAtCompileTime, 6> finite_difference_jacobian(
    const ObjectiveOf& T_of, const robot::JointVector& q, const Rows& T_at_q, double dq_rad,
    FiniteDifferences differences) {
  Eigen::Matrix<double, Rows::RowsAtCompileTime, 6> J;
  for (int i = 0; i < 6; ++i) {
    robot::JointVector q_plus = q;
    q_plus[i] += dq_rad;
    if (differences == FiniteDifferences::forward) {
      J.col(i) = (T_of(q_plus) - T_at_q) / dq_rad;
    } else {
      robot::JointVector q_minus = q;
      q_minus[i] -= dq_rad;
      J.col(i) = (T_of(q_plus) - T_of(q_minus)) / (2.0 * dq_rad);
    }
  }
  return J;
}

}  // namespace needlesteer::fem
