#include "fem/constraint/nlcp_solver.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include <Eigen/Cholesky>

namespace needlesteer::fem {

namespace {

using SmallMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 6, 6>;
using SmallVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 6, 1>;

// Applies a change of the block's multipliers and keeps delta = delta_free + W lambda current.
template <class Change>
void apply(const ConstraintMatrix& W, const ConstraintBlock& block, const Change& change,
           ConstraintVector& lambda, ConstraintVector& delta) {
  lambda.segment(block.first_row, block.rows) += change;
  delta.noalias() += W.middleCols(block.first_row, block.rows) * change;
}

}  // namespace

Eigen::Vector2d minimize_on_disc(const Eigen::Matrix2d& A, const Eigen::Vector2d& c,
                                 double radius) {
  Eigen::Vector2d free = -A.ldlt().solve(c);
  if (free.norm() <= radius) {
    return free;
  }
  if (radius <= 0.0) {
    return Eigen::Vector2d::Zero();
  }
  // |x(nu)| = radius with x(nu) = -(A + nu I)^-1 c, |x| decreasing in nu: Newton on the secular
  // equation 1/|x(nu)| - 1/radius = 0 (nearly linear in nu), from nu = 0, safeguarded.
  double nu = 0.0;
  for (int it = 0; it < 50; ++it) {
    const Eigen::Matrix2d shifted = A + nu * Eigen::Matrix2d::Identity();
    const Eigen::Vector2d x = -shifted.ldlt().solve(c);
    const double norm = x.norm();
    if (std::abs(norm - radius) <= 1e-14 * radius) {
      break;
    }
    const Eigen::Vector2d dx = -shifted.ldlt().solve(x);    // dx/dnu
    const double dphi = -x.dot(dx) / (norm * norm * norm);  // d(1/|x|)/dnu
    nu = std::max(0.0, nu - (1.0 / norm - 1.0 / radius) / dphi);
  }
  const Eigen::Vector2d x = -(A + nu * Eigen::Matrix2d::Identity()).ldlt().solve(c);
  return x * (radius / x.norm());  // exactly on the disc
}

namespace {

// What every Gauss-Seidel sweep needs of a block's diagonal part of W (which the solve does not
// change): a bilateral block's inverse (by LDLT, once per solve instead of once per sweep:
// the solve's cost halved), 1 / W_rr for a bounded row or a contact's normal.
struct BlockFactor {
  Eigen::Matrix<double, 6, 6> inverse;
  double inverse_diagonal = 0.0;
};

void factor_block(const ConstraintMatrix& W, const ConstraintBlock& block, double regularization,
                  BlockFactor& factor) {
  const int r = block.first_row;
  if (block.kind == BlockKind::bilateral) {
    SmallMatrix A = W.block(r, r, block.rows, block.rows);
    A.diagonal().array() += regularization;
    factor.inverse.topLeftCorner(block.rows, block.rows) =
        A.ldlt().solve(SmallMatrix::Identity(block.rows, block.rows));
  }
  factor.inverse_diagonal = 1.0 / (W(r, r) + regularization);
}

// One Gauss-Seidel step: the block's law solved exactly with all other multipliers fixed.
void solve_block(const ConstraintMatrix& W, const ConstraintBlock& block, double regularization,
                 const BlockFactor& factor, ConstraintVector& lambda, ConstraintVector& delta) {
  const int r = block.first_row;
  switch (block.kind) {
    case BlockKind::bilateral: {
      const SmallVector change =
          -factor.inverse.topLeftCorner(block.rows, block.rows) * delta.segment(r, block.rows);
      apply(W, block, change, lambda, delta);
      break;
    }
    case BlockKind::bounded: {
      const double target = lambda[r] - delta[r] * factor.inverse_diagonal;
      const double change = std::clamp(target, block.lower, block.upper) - lambda[r];
      apply(W, block, Eigen::Matrix<double, 1, 1>(change), lambda, delta);
      break;
    }
    case BlockKind::contact: {
      // Normal: Signorini with the tangential forces fixed.
      const double normal = std::max(0.0, lambda[r] - delta[r] * factor.inverse_diagonal);
      apply(W, block, Eigen::Vector3d(normal - lambda[r], 0.0, 0.0), lambda, delta);
      // Tangent: minimise the local energy over the Coulomb disc of radius mu lambda_n.
      Eigen::Matrix2d A = W.block<2, 2>(r + 1, r + 1);
      A.diagonal().array() += regularization;
      const Eigen::Vector2d lambda_t = lambda.segment<2>(r + 1);
      const Eigen::Vector2d c = delta.segment<2>(r + 1) - A * lambda_t;
      const Eigen::Vector2d next = minimize_on_disc(A, c, block.friction * lambda[r]);
      apply(W, block, Eigen::Vector3d(0.0, next.x() - lambda_t.x(), next.y() - lambda_t.y()),
            lambda, delta);
      break;
    }
  }
}

}  // namespace

NlcpResult solve_nlcp(const ConstraintMatrix& W, const ConstraintVector& delta_free,
                      std::span<const ConstraintBlock> blocks, const NlcpOptions& options,
                      ConstraintVector& lambda, ConstraintVector& delta) {
  delta = delta_free;
  delta.noalias() += W * lambda;
  const double scale = W.rows() > 0 ? W.diagonal().cwiseAbs().maxCoeff() : 1.0;
  const double regularization = options.relative_regularization * scale;
  NlcpResult result;
  const auto violation = [&] {
    double worst = 0.0;
    for (const ConstraintBlock& block : blocks) {
      worst = std::max(worst, block_violation(block, lambda, delta));
    }
    return worst;
  };
  result.violation_m = violation();
  if (result.violation_m <= options.tolerance_m) {
    result.converged = true;
    return result;
  }
  // At most one block per row (on the stack: the control thread calls this).
  std::array<BlockFactor, kMaxConstraintRows> factors;
  for (std::size_t b = 0; b < blocks.size(); ++b) {
    factor_block(W, blocks[b], regularization, factors[b]);
  }
  while (result.violation_m > options.tolerance_m && result.iterations < options.max_iterations) {
    for (std::size_t b = 0; b < blocks.size(); ++b) {
      solve_block(W, blocks[b], regularization, factors[b], lambda, delta);
    }
    ++result.iterations;
    result.violation_m = violation();
  }
  result.converged = result.violation_m <= options.tolerance_m;
  return result;
}

double block_violation(const ConstraintBlock& block, const ConstraintVector& lambda,
                       const ConstraintVector& delta) {
  const int r = block.first_row;
  switch (block.kind) {
    case BlockKind::bilateral:
      return delta.segment(r, block.rows).cwiseAbs().maxCoeff();
    case BlockKind::bounded: {
      const double l = lambda[r];
      const double d = delta[r];
      if (l <= block.lower) {
        return std::max(0.0, -d);
      }
      if (l >= block.upper) {
        return std::max(0.0, d);
      }
      return std::abs(d);
    }
    case BlockKind::contact: {
      const double ln = lambda[r];
      const double dn = delta[r];
      const double normal = ln > 0.0 ? std::abs(dn) : std::max(0.0, -dn);
      const Eigen::Vector2d lt = lambda.segment<2>(r + 1);
      const Eigen::Vector2d dt = delta.segment<2>(r + 1);
      const double radius = block.friction * std::max(ln, 0.0);
      double tangent = 0.0;
      if (lt.norm() < radius * (1.0 - 1e-9)) {
        tangent = dt.norm();  // sticking: no tangential motion
      } else if (lt.norm() > 0.0) {
        // Sliding: the motion must oppose the force, dt = -s lt / |lt| with s >= 0.
        const Eigen::Vector2d direction = lt / lt.norm();
        tangent = (dt - dt.dot(direction) * direction).norm() + std::max(0.0, dt.dot(direction));
      }
      return std::max(normal, tangent);
    }
  }
  return 0.0;
}

}  // namespace needlesteer::fem
