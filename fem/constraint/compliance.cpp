#include "fem/constraint/compliance.hpp"

namespace needlesteer::fem {

namespace {

// Where dof `column` of H sits among the solved dofs (-1: not solved, it does not move).
int solved_dof(const std::vector<int>* solved_index, Eigen::Index column) {
  return solved_index != nullptr ? (*solved_index)[static_cast<std::size_t>(column)]
                                 : static_cast<int>(column);
}

// W(i, j) = sum over the nonzeros (i, k) of H of H(i, k) X(k, j), with X given over solved dofs
// through solved_index (identity when null).
void form_W(const ConstraintJacobian& H, const Eigen::MatrixXd& X,
            const std::vector<int>* solved_index, Eigen::MatrixXd& W) {
  const Eigen::Index m = H.rows();
  W.setZero(m, m);
  for (Eigen::Index i = 0; i < m; ++i) {
    for (ConstraintJacobian::InnerIterator it(H, i); it; ++it) {
      const int k = solved_dof(solved_index, it.col());
      if (k >= 0) {
        W.row(i) += it.value() * X.row(k);
      }
    }
  }
  W = 0.5 * (W + W.transpose()).eval();  // exact symmetry (rounding differs by ordering)
}

// H^T scattered into dense columns over the solved dofs.
void scatter_rhs(const ConstraintJacobian& H, const std::vector<int>* solved_index,
                 Eigen::Index solved_dofs, Eigen::MatrixXd& rhs) {
  rhs.setZero(solved_dofs, H.rows());
  for (Eigen::Index i = 0; i < H.rows(); ++i) {
    for (ConstraintJacobian::InnerIterator it(H, i); it; ++it) {
      const int k = solved_dof(solved_index, it.col());
      if (k >= 0) {
        rhs(k, i) += it.value();
      }
    }
  }
}

}  // namespace

void gel_compliance(const ConstraintJacobian& H, const std::vector<int>& free_index,
                    SparseCholesky& K, ComplianceWorkspace& workspace, Eigen::MatrixXd& W) {
  scatter_rhs(H, &free_index, K.size(), workspace.rhs);
  K.solve(workspace.rhs, workspace.solution);  // one blocked CHOLMOD solve for all rows
  form_W(H, workspace.solution, &free_index, W);
}

void gel_compliance_from_solution(const ConstraintJacobian& H, const std::vector<int>& free_index,
                                  const Eigen::MatrixXd& solution, Eigen::MatrixXd& W) {
  form_W(H, solution, &free_index, W);
}

void needle_compliance(const ConstraintJacobian& H, const BlockTridiagonal& K,
                       ComplianceWorkspace& workspace, Eigen::MatrixXd& W) {
  scatter_rhs(H, nullptr, 6 * K.block_count(), workspace.rhs);
  workspace.solution = workspace.rhs;
  for (Eigen::Index j = 0; j < workspace.solution.cols(); ++j) {
    K.solve(workspace.solution.col(j));
  }
  form_W(H, workspace.solution, nullptr, W);
}

}  // namespace needlesteer::fem
