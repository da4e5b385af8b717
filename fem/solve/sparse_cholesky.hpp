#pragma once
// Sparse Cholesky factorisation A = L L^T of a symmetric positive definite matrix through CHOLMOD
// (supernodal). The symbolic analysis (ordering, elimination tree, supernodes) is done once per
// sparsity pattern and reused by every numeric refactorisation; solves take many right-hand sides
// in one blocked call and reuse their workspace (cholmod_solve2), so repeated solves of the same
// width allocate nothing.
#include <memory>
#include <string>

#include <Eigen/Core>
#include <Eigen/SparseCore>

namespace needlesteer::fem {

/// Lower triangle (with diagonal) of a symmetric matrix, compressed column storage.
using SymmetricLower = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;

struct FactorStatus {
  bool ok = false;
  int failed_column = -1;  ///< where positive definiteness failed, when !ok
  std::string message;
};

class SparseCholesky {
 public:
  SparseCholesky();
  ~SparseCholesky();
  SparseCholesky(const SparseCholesky&) = delete;
  SparseCholesky& operator=(const SparseCholesky&) = delete;
  SparseCholesky(SparseCholesky&&) noexcept;
  SparseCholesky& operator=(SparseCholesky&&) noexcept;

  /// Symbolic analysis of A's pattern (lower triangle). Call again only when the pattern changes.
  /// One analysis runs at a time in the process (METIS's signal handling: metis_signals.hpp), so
  /// it may wait for another thread's: not for the control loop.
  void analyze(const SymmetricLower& A);
  /// Numeric factorisation of A (same pattern as analysed).
  FactorStatus factorize(const SymmetricLower& A);
  /// X = A^-1 B for all columns of B at once. X is resized when needed.
  void solve(const Eigen::MatrixXd& B, Eigen::MatrixXd& X);
  /// The first `cols` columns of X = A^-1 B (X has A's size in rows, at least cols columns: the
  /// rest are left alone, nothing is resized).
  void solve_columns(const Eigen::MatrixXd& B, Eigen::Index cols, Eigen::MatrixXd& X);
  /// x = A^-1 b.
  void solve(const Eigen::VectorXd& b, Eigen::VectorXd& x);

  [[nodiscard]] bool factorized() const;
  [[nodiscard]] Eigen::Index size() const;
  /// Nonzeros of L (after factorize).
  [[nodiscard]] double factor_nonzeros() const;

 private:
  void solve_block(const double* B, Eigen::Index cols, double* X);

  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace needlesteer::fem
