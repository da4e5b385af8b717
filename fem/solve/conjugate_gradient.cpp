#include "fem/solve/conjugate_gradient.hpp"

#include <cmath>

namespace needlesteer::fem {

JacobiPreconditioner::JacobiPreconditioner(const SymmetricLower& A)
    : inverse_diagonal_(A.diagonal().cwiseInverse()) {}

void JacobiPreconditioner::apply(const Eigen::VectorXd& r, Eigen::VectorXd& z) {
  z = inverse_diagonal_.cwiseProduct(r);
}

CgResult conjugate_gradient(const SymmetricLower& A, const Eigen::VectorXd& b, Eigen::VectorXd& x,
                            Preconditioner& preconditioner, double relative_tolerance,
                            int max_iterations) {
  const auto product = [&A](const Eigen::VectorXd& v) -> Eigen::VectorXd {
    return A.selfadjointView<Eigen::Lower>() * v;
  };
  CgResult result;
  const double b_norm = b.norm();
  if (b_norm == 0.0) {
    x.setZero();
    result.converged = true;
    return result;
  }
  Eigen::VectorXd r = b - product(x);
  Eigen::VectorXd z(b.size());
  preconditioner.apply(r, z);
  Eigen::VectorXd p = z;
  double rz = r.dot(z);
  result.relative_residual = r.norm() / b_norm;
  while (result.relative_residual > relative_tolerance && result.iterations < max_iterations) {
    const Eigen::VectorXd Ap = product(p);
    const double alpha = rz / p.dot(Ap);
    x += alpha * p;
    r -= alpha * Ap;
    ++result.iterations;
    result.relative_residual = r.norm() / b_norm;
    preconditioner.apply(r, z);
    const double rz_next = r.dot(z);
    p = z + (rz_next / rz) * p;
    rz = rz_next;
  }
  result.converged = result.relative_residual <= relative_tolerance;
  return result;
}

}  // namespace needlesteer::fem
