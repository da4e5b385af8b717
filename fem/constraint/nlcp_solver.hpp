#pragma once
// Constraint solve of the paper's step 4 (eq. 11): find the multipliers lambda (N) such that the
// violations after the corrective motion,
//     delta = delta_free + W lambda      (m; W = H K^-1 H^T, eq. 10),
// satisfy each constraint block's law:
//   bilateral  delta = 0, lambda free                         (chi, lateral rows of psi)
//   contact    rows (n, t1, t2): Signorini on n (delta_n >= 0, lambda_n >= 0,
//              delta_n lambda_n = 0) and Coulomb friction on t: |lambda_t| <= mu lambda_n,
//              delta_t = 0 when sticking, delta_t = -s lambda_t (s >= 0) when sliding   (phi)
//   bounded    one row, lower <= lambda <= upper, delta = 0 inside, delta >= 0 at lower,
//              delta <= 0 at upper                            (axial stick/slip row of psi)
// by projected block Gauss-Seidel: each block is solved exactly with the others fixed, the
// friction part with the full 2x2 tangential block of W on the true Coulomb disc.
#include <span>

#include <Eigen/Core>

#include "fem/constraint/constraint_space.hpp"

namespace needlesteer::fem {

enum class BlockKind { bilateral, contact, bounded };

struct ConstraintBlock {
  BlockKind kind = BlockKind::bilateral;
  int first_row = 0;
  int rows = 1;           ///< bilateral: 1..6; contact: 3; bounded: 1
  double friction = 0.0;  ///< contact: mu
  double lower = 0.0;     ///< bounded: lambda range (N)
  double upper = 0.0;
};

struct NlcpOptions {
  int max_iterations = 500;
  double tolerance_m = 1e-9;  ///< largest remaining violation of any block's law (m)
  /// Added to the diagonal of each block of W, relative to its largest diagonal entry: keeps
  /// redundant rows (a rank-deficient block) solvable.
  double relative_regularization = 1e-10;
};

struct NlcpResult {
  int iterations = 0;
  double violation_m = 0.0;  ///< the largest violation of any block's law at the end
  bool converged = false;
};

/// A solve that stops at its iteration cap this close to its laws is still used (and counted as
/// unconverged); further, it is refused (docs/SAFETY.md rule 10). Measured: the async daemon's
/// Jacobian solves that stop at their cap end at 1-2 nm, against the 1 nm tolerance; a
/// micrometre is about a hundredth of the controller's mean tip error.
inline constexpr double kUsableViolation_m = 1e-6;

/// Converged, or stopped within kUsableViolation_m of its laws (false for a NaN violation).
[[nodiscard]] inline bool usable(const NlcpResult& result) {
  return result.converged || result.violation_m <= kUsableViolation_m;
}

/// lambda holds the warm start on entry (zeros for a cold start) and the solution on exit (rows of
/// no block in `blocks` keep theirs: a force held fixed, as the inverse step holds registration's);
/// delta, on exit, holds delta_free + W lambda. Allocation-free when lambda and delta already have
/// the right size (blocks of at most 6 rows), so the control thread may call it.
NlcpResult solve_nlcp(const ConstraintMatrix& W, const ConstraintVector& delta_free,
                      std::span<const ConstraintBlock> blocks, const NlcpOptions& options,
                      ConstraintVector& lambda, ConstraintVector& delta);

/// The violation (m) of one block's law at (lambda, delta); 0 when the law holds exactly.
double block_violation(const ConstraintBlock& block, const ConstraintVector& lambda,
                       const ConstraintVector& delta);

/// Exact minimiser of 1/2 x^T A x + c^T x over the disc |x| <= radius (A symmetric positive
/// definite 2x2): the local friction problem. On the boundary, x = -(A + nu I)^-1 c with nu >= 0.
Eigen::Vector2d minimize_on_disc(const Eigen::Matrix2d& A, const Eigen::Vector2d& c, double radius);

}  // namespace needlesteer::fem
