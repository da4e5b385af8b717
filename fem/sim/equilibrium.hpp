#pragma once
// Static equilibrium of the scenario's bodies under its dead loads (`needlesteer equilibrium`):
// the needle clamped at its base pose, the gel held by its fixed regions. Without the coupling
// constraints of the insertion (a later step) the two are solved independently.
#include <optional>
#include <vector>

#include "config/scenario.hpp"
#include "fem/gel/gel_statics.hpp"
#include "fem/needle/needle_statics.hpp"

namespace needlesteer::fem {

struct NeedleEquilibrium {
  NeedleModel model;
  NeedleState rest;  ///< rigidly placed at the base pose, unloaded
  NeedleStaticResult result;
  double tip_load_N = 0.0;  ///< from load.alpha
};

struct GelEquilibrium {
  GelModel model;
  StaticResult result;
};

struct Equilibrium {
  std::optional<NeedleEquilibrium> needle;
  std::optional<GelEquilibrium> gel;
};

/// Nodal load vectors from the scenario's [load] section. Throws config::ConfigError for a
/// node index out of range or a region that holds no gel node.
Eigen::VectorXd needle_loads(const config::Scenario& scenario, const NeedleModel& model,
                             double& tip_load_N);
Eigen::VectorXd gel_loads(const config::Scenario& scenario, const GelModel& model);

/// Solves the bodies chosen by equilibrium.bodies; X_WB is the needle base pose.
Equilibrium solve_equilibrium(const config::Scenario& scenario, const Eigen::Isometry3d& X_WB,
                              std::optional<TetMesh> gel_mesh);

}  // namespace needlesteer::fem
