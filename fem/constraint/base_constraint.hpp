#pragma once
// chi (ARCHITECTURE.md section 1): the needle base node held by the robot. Six bilateral rows on
// node 0, violation
//     delta = (x_0 - p_WB, log(R_0 R_required^T)),   R_required = R_WB R_WB_rest^T
// (node rotations are relative to the needle's rest placement), H = identity on node 0's
// displacement and spin: after the corrective motion the base sits exactly on frame B.
// Moving the robot changes only delta, not H or W (the paper's eq. 14 relies on it).
#include <Eigen/Geometry>

#include "fem/constraint/constraint_rows.hpp"
#include "fem/needle/corotational_beam.hpp"

namespace needlesteer::fem {

/// The violation of chi: the base node's offset from frame B (m, rad).
Eigen::Matrix<double, 6, 1> base_violation(const BeamNodeState& base, const Eigen::Isometry3d& X_WB,
                                           const Eigen::Matrix3d& R_WB_rest);

/// Appends chi's block of 6 bilateral rows.
void add_base_constraint(ConstraintRows& rows, int id, const Eigen::Matrix<double, 6, 1>& delta0);

}  // namespace needlesteer::fem
