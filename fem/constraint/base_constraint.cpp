#include "fem/constraint/base_constraint.hpp"

#include "robot/rotation.hpp"

namespace needlesteer::fem {

Eigen::Matrix<double, 6, 1> base_violation(const BeamNodeState& base, const Eigen::Isometry3d& X_WB,
                                           const Eigen::Matrix3d& R_WB_rest) {
  const Eigen::Matrix3d R_required = X_WB.linear() * R_WB_rest.transpose();
  Eigen::Matrix<double, 6, 1> delta;
  delta.head<3>() = base.x - X_WB.translation();
  // A spin w turns R_0 into exp([w]x) R_0; w = -log(R_0 R_required^T) reaches R_required.
  delta.tail<3>() = robot::rotation_vector(base.R * R_required.transpose());
  return delta;
}

void add_base_constraint(ConstraintRows& rows, int id, const Eigen::Matrix<double, 6, 1>& delta0) {
  rows.begin(id, ConstraintKind::base);
  ConstraintBlock law;
  law.kind = BlockKind::bilateral;
  rows.begin_block(law);
  for (int c = 0; c < 6; ++c) {
    rows.add_node_row(0, Eigen::Matrix<double, 6, 1>::Unit(c), delta0[c]);
  }
}

}  // namespace needlesteer::fem
