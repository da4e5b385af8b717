#include "fem/constraint/compliance.hpp"

namespace needlesteer::fem {

void ComplianceWorkspace::reserve(Eigen::Index dofs) { solution.setZero(dofs, kMaxConstraintRows); }

void ComplianceWorkspace::use(Eigen::Index dofs, Eigen::Index m, Eigen::MatrixXd& buffer) {
  if (buffer.rows() != dofs || buffer.cols() < m) {
    buffer.resize(dofs, std::max<Eigen::Index>(m, kMaxConstraintRows));
  }
  rows = m;
}

namespace {

// Where dof `column` of H sits among the solved dofs (-1: not solved, it does not move).
int solved_dof(const std::vector<int>* solved_index, Eigen::Index column) {
  return solved_index != nullptr ? (*solved_index)[static_cast<std::size_t>(column)]
                                 : static_cast<int>(column);
}

// W(i, j) = sum over the nonzeros (i, k) of H of H(i, k) X(k, j), with X given over solved dofs
// through solved_index (identity when null).
void form_W(const ConstraintJacobianView& H, const ComplianceWorkspace& workspace,
            const std::vector<int>* solved_index, ConstraintMatrix& W) {
  const Eigen::Index m = H.rows();
  W.setZero(m, m);
  for (Eigen::Index i = 0; i < m; ++i) {
    for (ConstraintJacobianView::InnerIterator it(H, i); it; ++it) {
      const int k = solved_dof(solved_index, it.col());
      if (k >= 0) {
        W.row(i) += it.value() * workspace.X().row(k);
      }
    }
  }
  // Exact symmetry (rounding differs by ordering), in place.
  for (Eigen::Index j = 0; j < m; ++j) {
    for (Eigen::Index i = j + 1; i < m; ++i) {
      W(i, j) = W(j, i) = 0.5 * (W(i, j) + W(j, i));
    }
  }
}

// H^T scattered into dense columns over the solved dofs.
void scatter_rhs(const ConstraintJacobianView& H, const std::vector<int>* solved_index,
                 Eigen::Index solved_dofs, ComplianceWorkspace& workspace) {
  workspace.use(solved_dofs, H.rows(), workspace.rhs);
  workspace.rhs.leftCols(H.rows()).setZero();
  for (Eigen::Index i = 0; i < H.rows(); ++i) {
    for (ConstraintJacobianView::InnerIterator it(H, i); it; ++it) {
      const int k = solved_dof(solved_index, it.col());
      if (k >= 0) {
        workspace.rhs(k, i) += it.value();
      }
    }
  }
}

}  // namespace

void gel_compliance(const ConstraintJacobianView& H, const std::vector<int>& free_index,
                    SparseCholesky& K, ComplianceWorkspace& workspace, ConstraintMatrix& W) {
  scatter_rhs(H, &free_index, K.size(), workspace);
  workspace.use(K.size(), H.rows(), workspace.solution);
  K.solve_columns(workspace.rhs, H.rows(), workspace.solution);  // one blocked CHOLMOD solve
  form_W(H, workspace, &free_index, W);
}

void needle_compliance(const ConstraintJacobianView& H, const BlockTridiagonal& K,
                       ComplianceWorkspace& workspace, ConstraintMatrix& W) {
  const Eigen::Index dofs = 6 * K.block_count();
  scatter_rhs(H, nullptr, dofs, workspace);
  workspace.use(dofs, H.rows(), workspace.solution);
  for (Eigen::Index j = 0; j < H.rows(); ++j) {
    workspace.solution.col(j) = workspace.rhs.col(j);
    K.solve(workspace.solution.col(j));
  }
  form_W(H, workspace, nullptr, W);
}

}  // namespace needlesteer::fem
