#include "fem/sim/equilibrium.hpp"

namespace needlesteer::fem {

Equilibrium solve_equilibrium(EquilibriumProblem problem) {
  Equilibrium out;
  if (problem.needle) {
    NeedleEquilibrium needle{std::move(*problem.needle), {}, {}, problem.tip_load_N};
    needle.rest = rest_state(needle.model);
    NeedleStaticOptions options;
    options.load_steps = problem.load_steps;
    options.max_iterations = problem.max_iterations;
    options.residual_tolerance = problem.residual_tolerance_N;
    needle.result = solve_needle_static(needle.model, needle.rest, problem.needle_loads, options);
    out.needle = std::move(needle);
  }
  if (problem.gel) {
    GelEquilibrium gel{std::move(*problem.gel), {}};
    StaticOptions options;
    options.load_steps = problem.load_steps;
    options.max_iterations = problem.max_iterations;
    options.residual_tolerance_N = problem.residual_tolerance_N;
    gel.result =
        solve_gel_static(gel.model, gel.model.mesh.rest_positions_G_m, problem.gel_loads, options);
    out.gel = std::move(gel);
  }
  return out;
}

}  // namespace needlesteer::fem
