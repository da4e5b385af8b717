#pragma once
// A block-tridiagonal matrix of 6x6 blocks (the needle's stiffness: each beam couples two
// neighbouring nodes) and its block LU factorisation, O(n) in the number of nodes. Non-symmetric
// blocks are allowed (the spin-consistent beam tangent); each Schur complement is factorised with
// partial pivoting. Fixed-size blocks: factorise and solve allocate nothing.
#include <vector>

#include <Eigen/Core>
#include <Eigen/LU>

namespace needlesteer::fem {

class BlockTridiagonal {
 public:
  using Block = Eigen::Matrix<double, 6, 6>;

  explicit BlockTridiagonal(int block_count = 0);

  [[nodiscard]] int block_count() const { return static_cast<int>(diagonal_.size()); }
  void set_zero();
  Block& diagonal(int i) { return diagonal_[static_cast<std::size_t>(i)]; }
  Block& lower(int i) { return lower_[static_cast<std::size_t>(i)]; }  ///< block (i+1, i)
  Block& upper(int i) { return upper_[static_cast<std::size_t>(i)]; }  ///< block (i, i+1)

  /// Replaces the matrix by its symmetric part (A + A^T) / 2 (before factorize()).
  void symmetrize();
  /// Factorises in place; false when a Schur complement is singular (the structure is unstable).
  bool factorize();
  /// After factorize() of a symmetric matrix: whether it is positive definite (every Schur
  /// complement has a Cholesky factorisation). For the needle's tangent, false means buckling.
  [[nodiscard]] bool positive_definite() const { return positive_definite_; }
  /// b <- A^-1 b, after factorize().
  void solve(Eigen::Ref<Eigen::VectorXd> b) const;
  /// y = A x (before factorize()).
  [[nodiscard]] Eigen::VectorXd multiply(const Eigen::VectorXd& x) const;

 private:
  std::vector<Block> diagonal_;
  std::vector<Block> lower_;
  std::vector<Block> upper_;
  std::vector<Eigen::PartialPivLU<Block>> schur_;
  bool positive_definite_ = false;  // LU of S_i = D_i - L_{i-1} S_{i-1}^-1 U_{i-1}
};

}  // namespace needlesteer::fem
