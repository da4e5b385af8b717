#pragma once
// Static equilibrium of the needle with its base node clamped at a prescribed pose, under dead
// nodal loads (forces and moments), by load stepping and Newton iterations on the spin-consistent
// tangent with the block-tridiagonal solver.
#include <string>
#include <vector>

#include "fem/needle/block_tridiagonal.hpp"
#include "fem/needle/needle_model.hpp"

namespace needlesteer::fem {

struct NeedleStaticOptions {
  int load_steps = 10;
  int max_iterations = 30;           ///< Newton iterations per load step
  double residual_tolerance = 1e-9;  ///< on the free nodes' residual norm (N and N m)
  /// A Newton step no larger than this (m and rad, max norm) also ends the load step: the axial
  /// stiffness EA/L (~1e7 N/m) puts the residual's rounding floor near 1e-9 N.
  double increment_tolerance = 1e-13;
};

struct NeedleStaticResult {
  NeedleState state;
  bool converged = false;
  int iterations = 0;
  std::vector<double> residual_norms;
  std::string failure;
};

/// From start (its node 0 is the clamped base, kept as it is) under f_ext (6 per node).
NeedleStaticResult solve_needle_static(const NeedleModel& model, const NeedleState& start,
                                       const Eigen::VectorXd& f_ext,
                                       const NeedleStaticOptions& options);

/// Assembles the tangent K and the full internal force g. K has one block per node it solves
/// for: node_count() - 1 blocks for nodes 1..n-1 with the base clamped, or node_count() blocks
/// with the base free (held by a constraint instead).
void assemble_needle_tangent(const NeedleModel& model, const NeedleState& state,
                             BlockTridiagonal& K, Eigen::VectorXd& g);

}  // namespace needlesteer::fem
