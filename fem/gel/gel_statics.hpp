#pragma once
// Static equilibrium of the gel alone, f_int(x) = f_ext on the free dofs, by load stepping and
// Newton iterations (CHOLMOD solve of the tangent; the symbolic analysis is done once).
#include <vector>

#include "fem/gel/gel_model.hpp"

namespace needlesteer::fem {

struct StaticOptions {
  int load_steps = 1;
  int max_iterations = 30;             ///< Newton iterations per load step
  double residual_tolerance_N = 1e-9;  ///< on the free dofs' residual norm (N)
  /// consistent falls back to corotated for a step where it is not positive definite.
  Tangent tangent = Tangent::consistent;
};

struct StaticResult {
  Eigen::Matrix3Xd x;  ///< final positions (m)
  bool converged = false;
  int iterations = 0;                  ///< summed over load steps
  std::vector<double> residual_norms;  ///< at every Newton check, first one before any step (N)
  std::string failure;                 ///< why, when not converged
};

/// Solves from x_start (its fixed dofs hold the prescribed positions, kept as they are) under the
/// external nodal forces f_ext (all dofs, N), applied in equal load increments.
StaticResult solve_gel_static(const GelModel& model, const Eigen::Matrix3Xd& x_start,
                              const Eigen::VectorXd& f_ext, const StaticOptions& options);

}  // namespace needlesteer::fem
