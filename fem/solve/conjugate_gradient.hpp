#pragma once
// Preconditioned conjugate gradient for symmetric positive definite systems, with a pluggable
// preconditioner (for example the Cholesky factorisation of an older matrix, so that a slowly
// changing stiffness can be solved without refactorising every time).
#include <Eigen/Core>

#include "fem/solve/sparse_cholesky.hpp"

namespace needlesteer::fem {

/// z = M^-1 r for a symmetric positive definite approximation M of A.
class Preconditioner {
 public:
  virtual ~Preconditioner() = default;
  virtual void apply(const Eigen::VectorXd& r, Eigen::VectorXd& z) = 0;
};

/// M = diag(A).
class JacobiPreconditioner final : public Preconditioner {
 public:
  explicit JacobiPreconditioner(const SymmetricLower& A);
  void apply(const Eigen::VectorXd& r, Eigen::VectorXd& z) override;

 private:
  Eigen::VectorXd inverse_diagonal_;
};

/// M = the matrix that `factor` factorised (kept by reference).
class CholeskyPreconditioner final : public Preconditioner {
 public:
  explicit CholeskyPreconditioner(SparseCholesky& factor) : factor_(&factor) {}
  void apply(const Eigen::VectorXd& r, Eigen::VectorXd& z) override { factor_->solve(r, z); }

 private:
  SparseCholesky* factor_;
};

struct CgResult {
  int iterations = 0;
  double relative_residual = 0.0;  ///< |b - A x| / |b|
  bool converged = false;
};

/// Solves A x = b (A given by its lower triangle) from the initial x, until
/// |b - A x| <= relative_tolerance |b| or max_iterations.
CgResult conjugate_gradient(const SymmetricLower& A, const Eigen::VectorXd& b, Eigen::VectorXd& x,
                            Preconditioner& preconditioner, double relative_tolerance,
                            int max_iterations);

}  // namespace needlesteer::fem
