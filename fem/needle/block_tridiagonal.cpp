#include "fem/needle/block_tridiagonal.hpp"

#include <cmath>

#include <Eigen/Cholesky>

namespace needlesteer::fem {

BlockTridiagonal::BlockTridiagonal(int block_count)
    : diagonal_(static_cast<std::size_t>(block_count)),
      lower_(static_cast<std::size_t>(std::max(block_count - 1, 0))),
      upper_(static_cast<std::size_t>(std::max(block_count - 1, 0))),
      schur_(static_cast<std::size_t>(block_count)) {
  set_zero();
}

void BlockTridiagonal::set_zero() {
  for (std::vector<Block>* blocks : {&diagonal_, &lower_, &upper_}) {
    for (Block& block : *blocks) {
      block.setZero();
    }
  }
}

void BlockTridiagonal::symmetrize() {
  for (Block& block : diagonal_) {
    block = (0.5 * (block + block.transpose())).eval();
  }
  for (std::size_t i = 0; i < upper_.size(); ++i) {
    upper_[i] = 0.5 * (upper_[i] + lower_[i].transpose());
    lower_[i] = upper_[i].transpose();
  }
}

bool BlockTridiagonal::factorize() {
  positive_definite_ = true;
  // Block LU (Thomas algorithm): S_0 = D_0, S_i = D_i - L_{i-1} S_{i-1}^-1 U_{i-1}. The lower
  // blocks are replaced by L_{i-1} S_{i-1}^-1, the multipliers of the forward sweep.
  for (int i = 0; i < block_count(); ++i) {
    const auto k = static_cast<std::size_t>(i);
    Block S = diagonal_[k];
    if (i > 0) {
      S -= lower_[k - 1] * upper_[k - 1];
    }
    schur_[k].compute(S);
    // A symmetric matrix is positive definite exactly when every Schur complement is.
    positive_definite_ = positive_definite_ && Eigen::LLT<Block>(S).info() == Eigen::Success;
    // rcond is relative (1 / condition number), so no scale enters the test.
    if (!std::isfinite(schur_[k].determinant()) || schur_[k].rcond() < 1e-14) {
      return false;
    }
    if (i + 1 < block_count()) {
      lower_[k] = lower_[k] * schur_[k].inverse();  // multiplier M_i = L_i S_i^-1 (6x6)
    }
  }
  return true;
}

void BlockTridiagonal::solve(Eigen::Ref<Eigen::VectorXd> b) const {
  const int n = block_count();
  for (int i = 1; i < n; ++i) {
    b.segment<6>(6 * i) -= lower_[static_cast<std::size_t>(i - 1)] * b.segment<6>(6 * (i - 1));
  }
  for (int i = n - 1; i >= 0; --i) {
    const auto k = static_cast<std::size_t>(i);
    Eigen::Matrix<double, 6, 1> rhs = b.segment<6>(6 * i);
    if (i + 1 < n) {
      rhs -= upper_[k] * b.segment<6>(6 * (i + 1));
    }
    b.segment<6>(6 * i) = schur_[k].solve(rhs);
  }
}

Eigen::VectorXd BlockTridiagonal::multiply(const Eigen::VectorXd& x) const {
  const int n = block_count();
  Eigen::VectorXd y = Eigen::VectorXd::Zero(6 * n);
  for (int i = 0; i < n; ++i) {
    const auto k = static_cast<std::size_t>(i);
    y.segment<6>(6 * i) += diagonal_[k] * x.segment<6>(6 * i);
    if (i + 1 < n) {
      y.segment<6>(6 * i) += upper_[k] * x.segment<6>(6 * (i + 1));
      y.segment<6>(6 * (i + 1)) += lower_[k] * x.segment<6>(6 * i);
    }
  }
  return y;
}

}  // namespace needlesteer::fem
