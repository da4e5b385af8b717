#pragma once
// Preconditioned conjugate gradient for symmetric positive definite systems, with a pluggable
// preconditioner: for example the Cholesky factorisation of an older matrix, so that a slowly
// changing stiffness is solved without refactorising (the compliance worker,
// fem/sim/gel_linearization.hpp). Many right-hand sides are solved together, each column its own
// iteration, so that each iteration is one multi-column preconditioner solve and one sparse
// product of the whole block (CHOLMOD's solve of 40 columns costs about 15 of one column).
#include <Eigen/Core>

#include "fem/solve/sparse_cholesky.hpp"

namespace needlesteer::fem {

/// Z = M^-1 R, column by column, for a symmetric positive definite approximation M of A.
class Preconditioner {
 public:
  virtual ~Preconditioner() = default;
  virtual void apply(const Eigen::MatrixXd& R, Eigen::MatrixXd& Z) = 0;
};

/// M = diag(A).
class JacobiPreconditioner final : public Preconditioner {
 public:
  explicit JacobiPreconditioner(const SymmetricLower& A);
  void apply(const Eigen::MatrixXd& R, Eigen::MatrixXd& Z) override;

 private:
  Eigen::VectorXd inverse_diagonal_;
};

/// M = the matrix that `factor` factorised (kept by reference).
class CholeskyPreconditioner final : public Preconditioner {
 public:
  explicit CholeskyPreconditioner(SparseCholesky& factor) : factor_(&factor) {}
  void apply(const Eigen::MatrixXd& R, Eigen::MatrixXd& Z) override { factor_->solve(R, Z); }

 private:
  SparseCholesky* factor_;
};

struct CgResult {
  int iterations = 0;              ///< of the slowest column
  double relative_residual = 0.0;  ///< the largest |b - A x| / |b| over the columns
  bool converged = false;          ///< every column within the tolerance
  /// A direction of non-positive curvature p^T A p <= 0 was met: A is not positive definite (the
  /// iteration stopped there).
  bool indefinite = false;
};

/// The iteration's vectors, kept between calls (their sizes are reused).
struct CgWorkspace {
  Eigen::MatrixXd R, Z, P, AP;
  Eigen::VectorXd b_norm, rz;
  Eigen::Array<bool, Eigen::Dynamic, 1> done;
};

/// Solves A X = B (A given by its lower triangle) column by column from the initial X, until
/// |b - A x| <= relative_tolerance |b| in every column, or max_iterations.
CgResult conjugate_gradient(const SymmetricLower& A, const Eigen::MatrixXd& B, Eigen::MatrixXd& X,
                            Preconditioner& preconditioner, double relative_tolerance,
                            int max_iterations, CgWorkspace& workspace);

/// One right-hand side.
CgResult conjugate_gradient(const SymmetricLower& A, const Eigen::VectorXd& b, Eigen::VectorXd& x,
                            Preconditioner& preconditioner, double relative_tolerance,
                            int max_iterations);

}  // namespace needlesteer::fem
