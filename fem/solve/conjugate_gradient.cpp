#include "fem/solve/conjugate_gradient.hpp"

#include <algorithm>
#include <cmath>

namespace needlesteer::fem {

JacobiPreconditioner::JacobiPreconditioner(const SymmetricLower& A)
    : inverse_diagonal_(A.diagonal().cwiseInverse()) {}

void JacobiPreconditioner::apply(const Eigen::MatrixXd& R, Eigen::MatrixXd& Z) {
  Z = inverse_diagonal_.asDiagonal() * R;
}

namespace {

// The largest relative residual of the columns not done yet, marking those now within tolerance.
double update_done(CgWorkspace& w, double relative_tolerance) {
  double largest = 0.0;
  for (Eigen::Index j = 0; j < w.R.cols(); ++j) {
    if (!w.done[j]) {
      const double relative = w.R.col(j).norm() / w.b_norm[j];
      largest = std::max(largest, relative);
      w.done[j] = relative <= relative_tolerance;
    }
  }
  return largest;
}

// x += alpha p, r -= alpha A p in each column not done; false at non-positive curvature.
bool step_columns(CgWorkspace& w, Eigen::MatrixXd& X) {
  for (Eigen::Index j = 0; j < X.cols(); ++j) {
    if (w.done[j]) {
      continue;
    }
    const double curvature = w.P.col(j).dot(w.AP.col(j));
    if (!(curvature > 0.0)) {
      return false;
    }
    const double alpha = w.rz[j] / curvature;
    X.col(j) += alpha * w.P.col(j);
    w.R.col(j) -= alpha * w.AP.col(j);
  }
  return true;
}

// p = z + beta p with beta = (r.z)_new / (r.z)_old, in each column not done.
void next_directions(CgWorkspace& w) {
  for (Eigen::Index j = 0; j < w.R.cols(); ++j) {
    if (!w.done[j]) {
      const double rz_next = w.R.col(j).dot(w.Z.col(j));
      w.P.col(j) = w.Z.col(j) + (rz_next / w.rz[j]) * w.P.col(j);
      w.rz[j] = rz_next;
    }
  }
}

}  // namespace

CgResult conjugate_gradient(const SymmetricLower& A, const Eigen::MatrixXd& B, Eigen::MatrixXd& X,
                            Preconditioner& preconditioner, double relative_tolerance,
                            int max_iterations, CgWorkspace& w) {
  const auto product = [&A](const Eigen::MatrixXd& V, Eigen::MatrixXd& AV) {
    AV.noalias() = A.selfadjointView<Eigen::Lower>() * V;
  };
  CgResult result;
  w.b_norm = B.colwise().norm().transpose();
  w.done = w.b_norm.array() == 0.0;
  for (Eigen::Index j = 0; j < B.cols(); ++j) {
    if (w.done[j]) {
      X.col(j).setZero();  // b = 0: x = 0 exactly
    }
  }
  product(X, w.AP);
  w.R = B - w.AP;
  result.relative_residual = update_done(w, relative_tolerance);
  preconditioner.apply(w.R, w.Z);
  w.P = w.Z;
  w.rz = (w.R.array() * w.Z.array()).colwise().sum().transpose();
  while (!w.done.all() && result.iterations < max_iterations) {
    product(w.P, w.AP);
    if (!step_columns(w, X)) {
      result.indefinite = true;
      return result;
    }
    ++result.iterations;
    result.relative_residual = update_done(w, relative_tolerance);
    preconditioner.apply(w.R, w.Z);
    next_directions(w);
  }
  result.converged = w.done.all();
  return result;
}

CgResult conjugate_gradient(const SymmetricLower& A, const Eigen::VectorXd& b, Eigen::VectorXd& x,
                            Preconditioner& preconditioner, double relative_tolerance,
                            int max_iterations) {
  CgWorkspace workspace;
  Eigen::MatrixXd X = x;
  const CgResult result = conjugate_gradient(A, Eigen::MatrixXd(b), X, preconditioner,
                                             relative_tolerance, max_iterations, workspace);
  x = X.col(0);
  return result;
}

}  // namespace needlesteer::fem
