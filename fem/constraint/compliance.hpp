#pragma once
// Compliance of the constraint rows (paper eq. 10): W = H K^-1 H^T for one body, from one blocked
// multi-right-hand-side solve. H is sparse (a gel row touches the 3 dofs of each of the 4 nodes of
// a tetrahedron, a needle row a node or two), so the right-hand sides are scattered from H's
// nonzeros and W = H X is formed over those nonzeros only, never as dense rows of length n.
#include <Eigen/SparseCore>

#include "fem/constraint/constraint_space.hpp"
#include "fem/needle/block_tridiagonal.hpp"
#include "fem/solve/sparse_cholesky.hpp"

namespace needlesteer::fem {

/// Constraint rows over a body's dofs (row-major: one row per constraint row).
using ConstraintJacobian = Eigen::SparseMatrix<double, Eigen::RowMajor, int>;
/// The same over storage owned elsewhere (ConstraintRows builds its rows without allocating).
using ConstraintJacobianView = Eigen::Map<const ConstraintJacobian>;

/// A view of a compressed ConstraintJacobian.
inline ConstraintJacobianView view_of(const ConstraintJacobian& H) {
  return {H.rows(), H.cols(), H.nonZeros(), H.outerIndexPtr(), H.innerIndexPtr(), H.valuePtr()};
}

/// Reusable buffers of a compliance computation. Their first m columns (m = the step's rows) are
/// in use; once reserved for kMaxConstraintRows columns no step resizes them.
struct ComplianceWorkspace {
  Eigen::MatrixXd rhs;       ///< H^T, dense columns over the solved dofs
  Eigen::MatrixXd solution;  ///< K^-1 H^T
  Eigen::Index rows = 0;     ///< m: the columns in use

  /// solution sized for `dofs` and every row count (rhs is sized on first use: sync only).
  void reserve(Eigen::Index dofs);
  /// Makes room for m columns over `dofs` (allocates only beyond the reserve) and sets rows.
  void use(Eigen::Index dofs, Eigen::Index m, Eigen::MatrixXd& buffer);
  /// K^-1 H^T of this step (dofs x m).
  [[nodiscard]] auto X() const { return solution.leftCols(rows); }
};

/// W = H K^-1 H^T for the gel: H over all gel dofs (3 per node), K factorised over the free dofs
/// (free_index maps a dof to its free index, -1 for fixed dofs, which do not move).
void gel_compliance(const ConstraintJacobianView& H, const std::vector<int>& free_index,
                    SparseCholesky& K, ComplianceWorkspace& workspace, ConstraintMatrix& W);

/// W = H K^-1 H^T for the needle: H over the free nodes' dofs (6 per node), K factorised.
void needle_compliance(const ConstraintJacobianView& H, const BlockTridiagonal& K,
                       ComplianceWorkspace& workspace, ConstraintMatrix& W);

}  // namespace needlesteer::fem
