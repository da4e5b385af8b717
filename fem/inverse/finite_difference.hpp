#pragma once
// The numerical Jacobian of the objective (paper eq. 14): for each joint i, the objective with
// the robot moved by dq along joint i, minus the objective at q, over dq (forward differences,
// as the paper: 6 extra evaluations, each one constraint solve that reuses H and W).
#include "fem/inverse/joint_step.hpp"

namespace needlesteer::fem {

/// T_of(q) evaluates the objective's 4 rows at joints q. Real-time safe when T_of is.
template <class ObjectiveOf>
ObjectiveJacobian finite_difference_jacobian(const ObjectiveOf& T_of, const robot::JointVector& q,
                                             const Eigen::Vector4d& T_at_q, double dq_rad) {
  ObjectiveJacobian J;
  for (int i = 0; i < 6; ++i) {
    robot::JointVector q_i = q;
    q_i[i] += dq_rad;
    J.col(i) = (T_of(q_i) - T_at_q) / dq_rad;
  }
  return J;
}

}  // namespace needlesteer::fem
