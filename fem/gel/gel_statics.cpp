#include "fem/gel/gel_statics.hpp"

#include <cstdio>

namespace needlesteer::fem {

namespace {

std::string newtons(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g N", value);
  return text;
}

// Residual f_ext - f_int restricted to the free dofs.
void free_residual(const GelModel& model, const Eigen::VectorXd& f_ext,
                   const Eigen::VectorXd& f_int, Eigen::VectorXd& r) {
  r.resize(model.free_count);
  for (std::size_t dof = 0; dof < model.free_index.size(); ++dof) {
    const int i = model.free_index[dof];
    if (i >= 0) {
      r[i] = f_ext[static_cast<Eigen::Index>(dof)] - f_int[static_cast<Eigen::Index>(dof)];
    }
  }
}

void add_free(const GelModel& model, const Eigen::VectorXd& dx_free, Eigen::Matrix3Xd& x) {
  double* positions = x.data();
  for (std::size_t dof = 0; dof < model.free_index.size(); ++dof) {
    const int i = model.free_index[dof];
    if (i >= 0) {
      positions[dof] += dx_free[i];
    }
  }
}

}  // namespace

StaticResult solve_gel_static(const GelModel& model, const Eigen::Matrix3Xd& x_start,
                              const Eigen::VectorXd& f_ext, const StaticOptions& options) {
  StaticResult result;
  result.x = x_start;
  const GelAssembly assembly(model);
  SymmetricLower K = assembly.pattern();
  SparseCholesky cholesky;
  cholesky.analyze(K);
  Eigen::VectorXd f_int;
  Eigen::VectorXd r;
  Eigen::VectorXd dx;
  for (int step = 1; step <= options.load_steps; ++step) {
    const Eigen::VectorXd f_step = f_ext * (static_cast<double>(step) / options.load_steps);
    for (int it = 0;; ++it) {
      assembly.assemble(model, result.x, options.tangent, K, f_int);
      free_residual(model, f_step, f_int, r);
      result.residual_norms.push_back(r.norm());
      if (r.norm() <= options.residual_tolerance_N) {
        break;
      }
      if (it == options.max_iterations) {
        result.failure = "load step " + std::to_string(step) + ": no convergence in " +
                         std::to_string(options.max_iterations) + " Newton iterations (residual " +
                         newtons(r.norm()) + ")";
        return result;
      }
      FactorStatus status = cholesky.factorize(K);
      if (!status.ok && options.tangent == Tangent::consistent) {
        // Far from equilibrium (distorted elements) the consistent tangent can be indefinite:
        // take this step with the always positive definite eq. (1) stiffness instead.
        assembly.assemble(model, result.x, Tangent::corotated, K, f_int);
        status = cholesky.factorize(K);
      }
      if (!status.ok) {
        result.failure = "load step " + std::to_string(step) + ": " + status.message;
        return result;
      }
      cholesky.solve(r, dx);
      add_free(model, dx, result.x);
      ++result.iterations;
    }
  }
  result.converged = true;
  return result;
}

}  // namespace needlesteer::fem
