#pragma once
// The scenario's path in the world and embedded in the gel: what every program that follows it
// starts from (needlesteer run, needlesteerd, the tests).
#include <vector>

#include <Eigen/Core>

#include "config/scenario.hpp"
#include "fem/inverse/embedded_path.hpp"
#include "fem/sim/insertion_model.hpp"

namespace needlesteer::fem {

/// The spline samples of trajectory.path_G_m, in W (through gel.X_WG).
std::vector<Eigen::Vector3d> scenario_path_W(const config::Scenario& scenario);

/// The same, embedded in the model's gel at rest.
EmbeddedPath scenario_path(const config::Scenario& scenario, const InsertionModel& model);

}  // namespace needlesteer::fem
