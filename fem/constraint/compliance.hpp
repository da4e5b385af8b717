#pragma once
// Compliance of the constraint rows (paper eq. 10): W = H K^-1 H^T for one body, from one blocked
// multi-right-hand-side solve. H is sparse (a gel row touches the 3 dofs of each of the 4 nodes of
// a tetrahedron, a needle row a node or two), so the right-hand sides are scattered from H's
// nonzeros and W = H X is formed over those nonzeros only, never as dense rows of length n.
#include <Eigen/SparseCore>

#include "fem/needle/block_tridiagonal.hpp"
#include "fem/solve/sparse_cholesky.hpp"

namespace needlesteer::fem {

/// Constraint rows over a body's dofs (row-major: one row per constraint row).
using ConstraintJacobian = Eigen::SparseMatrix<double, Eigen::RowMajor, int>;

/// Reusable buffers of a compliance computation (sized on first use, then reused).
struct ComplianceWorkspace {
  Eigen::MatrixXd rhs;       ///< H^T, dense columns over the solved dofs
  Eigen::MatrixXd solution;  ///< K^-1 H^T
};

/// W = H K^-1 H^T for the gel: H over all gel dofs (3 per node), K factorised over the free dofs
/// (free_index maps a dof to its free index, -1 for fixed dofs, which do not move).
void gel_compliance(const ConstraintJacobian& H, const std::vector<int>& free_index,
                    SparseCholesky& K, ComplianceWorkspace& workspace, Eigen::MatrixXd& W);

/// W = H X for the gel from X = K^-1 H^T given over the free dofs (the async mode composes X from
/// a linearisation's point columns instead of solving).
void gel_compliance_from_solution(const ConstraintJacobian& H, const std::vector<int>& free_index,
                                  const Eigen::MatrixXd& solution, Eigen::MatrixXd& W);

/// W = H K^-1 H^T for the needle: H over the free nodes' dofs (6 per node), K factorised.
void needle_compliance(const ConstraintJacobian& H, const BlockTridiagonal& K,
                       ComplianceWorkspace& workspace, Eigen::MatrixXd& W);

}  // namespace needlesteer::fem
