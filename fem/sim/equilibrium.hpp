#pragma once
// Static equilibrium of the bodies under dead loads (`needlesteer equilibrium`): the needle
// clamped at its base pose, the gel held by its fixed regions. Without the coupling constraints of
// the insertion the two are solved independently. config::equilibrium_problem makes the problem
// from a scenario.
#include <optional>
#include <vector>

#include "fem/gel/gel_statics.hpp"
#include "fem/needle/needle_statics.hpp"

namespace needlesteer::fem {

struct EquilibriumProblem {
  std::optional<NeedleModel> needle;  ///< solved when given, with needle_loads (6 per node, W)
  Eigen::VectorXd needle_loads;
  double tip_load_N = 0.0;      ///< the share of needle_loads from the elastica's alpha
  std::optional<GelModel> gel;  ///< solved when given, with gel_loads (3 per node, G)
  Eigen::VectorXd gel_loads;
  int load_steps = 1;
  int max_iterations = 0;  ///< Newton iterations per load step
  double residual_tolerance_N = 0.0;
};

struct NeedleEquilibrium {
  NeedleModel model;
  NeedleState rest;  ///< rigidly placed at the base pose, unloaded
  NeedleStaticResult result;
  double tip_load_N = 0.0;
};

struct GelEquilibrium {
  GelModel model;
  StaticResult result;
};

struct Equilibrium {
  std::optional<NeedleEquilibrium> needle;
  std::optional<GelEquilibrium> gel;
};

Equilibrium solve_equilibrium(EquilibriumProblem problem);

}  // namespace needlesteer::fem
