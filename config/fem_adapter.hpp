#pragma once
// The one adapter from a scenario to fem's own parameters (fem/ knows nothing of scenarios): the
// gel mesh and models, the insertion model's parameters, the controller's options, the path, and
// the equilibrium problem of `needlesteer equilibrium`. What a scenario asks that fem cannot build
// is a ConfigError naming the key, the value and what is allowed.
#include <optional>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "config/scenario.hpp"
#include "fem/inverse/embedded_path.hpp"
#include "fem/inverse/inverse_step.hpp"
#include "fem/sim/equilibrium.hpp"
#include "fem/sim/insertion_model.hpp"

namespace needlesteer::config {

/// The gel mesh: the structured box of gel.size_m aiming at gel.target_nodes, or, when the
/// scenario names a mesh file, the parsed text of that file (the caller reads it).
fem::TetMesh make_gel_mesh(const GelConfig& gel, std::string_view mesh_file_text);
/// The same, the mesh file read here.
fem::TetMesh read_gel_mesh(const GelConfig& gel);

fem::GelParameters gel_parameters(const GelConfig& gel);

/// Everything the insertion model is built from, the needle at the start pose (require_reachable_
/// start). Throws ConfigError when the needle would hold more anchors than a step has room for.
fem::InsertionParameters insertion_parameters(const Scenario& scenario, const StartPose& start);

/// fem::make_insertion_model of insertion_parameters(scenario, start).
fem::InsertionModel make_insertion_model(const Scenario& scenario, const StartPose& start,
                                         fem::TetMesh mesh);

/// From the scenario's [controller], the needle's strength and run.rate_Hz.
fem::InverseOptions inverse_options(const Scenario& scenario);

/// The spline samples of trajectory.path_G_m, in W (through gel.X_WG).
std::vector<Eigen::Vector3d> scenario_path_W(const Scenario& scenario);
/// The same, embedded in the model's gel at rest.
fem::EmbeddedPath scenario_path(const Scenario& scenario, const fem::InsertionModel& model);

/// The bodies equilibrium.bodies chooses under the [load] section's dead loads, the needle's base
/// at X_WB (the gel only when a mesh is given). Throws ConfigError for a load's node index out of
/// range or a region that holds no gel node.
fem::EquilibriumProblem equilibrium_problem(const Scenario& scenario, const Eigen::Isometry3d& X_WB,
                                            std::optional<fem::TetMesh> gel_mesh);

}  // namespace needlesteer::config
