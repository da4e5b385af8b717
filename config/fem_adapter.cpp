#include "config/fem_adapter.hpp"

#include <cmath>
#include <sstream>
#include <string>

#include "config/config_error.hpp"
#include "config/layers.hpp"
#include "config/path_report.hpp"
#include "fem/mesh/box_mesh.hpp"
#include "fem/mesh/gmsh_reader.hpp"

namespace needlesteer::config {

fem::TetMesh make_gel_mesh(const GelConfig& gel, std::string_view mesh_file_text) {
  if (gel.is_box()) {
    return fem::make_box_mesh(gel.size_m, fem::choose_box_resolution(gel.size_m, gel.target_nodes));
  }
  return fem::parse_gmsh(mesh_file_text, gel.mesh_file.string());
}

fem::TetMesh read_gel_mesh(const GelConfig& gel) {
  return make_gel_mesh(
      gel, gel.is_box() ? std::string() : read_text_file(gel.mesh_file, "gel mesh file"));
}

fem::GelParameters gel_parameters(const GelConfig& gel) {
  fem::GelParameters parameters{gel.young_modulus_Pa, gel.poisson_ratio, {}, gel.X_WG};
  for (const FixedRegion& region : gel.fixed) {
    parameters.fixed.push_back({region.box_G_m, region.components});
  }
  return parameters;
}

namespace {

// The shaft holds an anchor every anchor spacing: as many as the constraint space has room for.
void require_anchor_room(const Scenario& scenario) {
  const double length_m = scenario.needle.length_m;
  const double spacing_m = scenario.interaction.anchor_spacing_m;
  if (fem::anchors_needed(length_m, spacing_m) > fem::kMaxAnchors) {
    std::ostringstream message;
    message << "interaction.anchor_spacing_m = " << spacing_m
            << ": the needle (needle.length_m = " << length_m << ") would hold "
            << std::floor(length_m / spacing_m) + 1.0 << " anchors; a step holds at most "
            << fem::kMaxAnchors << " (allowed: anchor_spacing_m >= needle.length_m / "
            << fem::kMaxAnchors - 1 << " = " << length_m / (fem::kMaxAnchors - 1) << ")";
    throw ConfigError(message.str());
  }
}

}  // namespace

fem::InsertionParameters insertion_parameters(const Scenario& scenario, const StartPose& start) {
  require_anchor_room(scenario);
  return {.gel = gel_parameters(scenario.gel),
          .needle = scenario.needle,
          .chain = scenario.robot.chain,
          .X_WR = scenario.robot.X_WR,
          .X_EB = scenario.robot.X_EB,
          .interaction = scenario.interaction,
          .q_start_rad = start.ik.q_rad,
          .p_WEntry = start.p_WEntry,
          .u_WPath = start.u_WPath};
}

fem::InsertionModel make_insertion_model(const Scenario& scenario, const StartPose& start,
                                         fem::TetMesh mesh) {
  return fem::make_insertion_model(insertion_parameters(scenario, start), std::move(mesh));
}

fem::InverseOptions inverse_options(const Scenario& scenario) {
  const ControllerConfig& controller = scenario.controller;
  fem::InverseOptions options;
  options.dq_rad = controller.dq_rad;
  options.differences = controller.differences == FiniteDifferences::forward
                            ? fem::FiniteDifferences::forward
                            : fem::FiniteDifferences::central;
  options.tolerance_m = controller.tolerance_m;
  options.weights.blend_depth_m = controller.blend_depth_m;
  options.weights.angle_weight_m = controller.angle_weight_m;
  options.weights.lookahead_m = controller.lookahead_m;
  options.weights.pursuit_m = controller.pursuit_m;
  options.limits.damping = controller.damping;
  options.limits.smoothing = controller.step_smoothing;
  options.limits.max_step_rad = controller.max_joint_step_rad;
  options.limits.period_s = 1.0 / scenario.run.rate_Hz;
  options.max_needle_stress_Pa =
      controller.max_needle_stress_ratio * scenario.needle.yield_stress_Pa;
  options.needle_yield_curvature_per_m = needle_yield_curvature_per_m(scenario.needle);
  return options;
}

std::vector<Eigen::Vector3d> scenario_path_W(const Scenario& scenario) {
  std::vector<Eigen::Vector3d> points_W;
  points_W.reserve(scenario.trajectory.path_G_m.size());
  for (const Eigen::Vector3d& p_G : scenario.trajectory.path_G_m) {
    points_W.push_back(scenario.gel.X_WG * p_G);
  }
  return points_W;
}

fem::EmbeddedPath scenario_path(const Scenario& scenario, const fem::InsertionModel& model) {
  return {model.gel.mesh, model.gel_rest_W, scenario_path_W(scenario)};
}

namespace {

std::string load_name(std::size_t i) { return "load.points[" + std::to_string(i) + "]"; }

// Resolves a possibly negative node index (-1 = last) or throws.
int node_index(int node, int count, std::size_t load) {
  const int index = node < 0 ? count + node : node;
  if (index < 0 || index >= count) {
    throw ConfigError(load_name(load) + ".node = " + std::to_string(node) +
                      ": out of range: allowed -" + std::to_string(count) + " .. " +
                      std::to_string(count - 1));
  }
  return index;
}

Eigen::VectorXd needle_loads(const Scenario& scenario, const fem::NeedleModel& model,
                             double& tip_load_N) {
  Eigen::VectorXd f = Eigen::VectorXd::Zero(6 * model.node_count());
  tip_load_N = scenario.load.alpha * model.section.bending_stiffness_Nm2() /
               (model.length_m * model.length_m);
  // Along x of the needle base frame: perpendicular to the needle.
  f.segment<3>(6 * (model.node_count() - 1)) += tip_load_N * model.X_WB_rest.linear().col(0);
  for (std::size_t i = 0; i < scenario.load.points.size(); ++i) {
    const PointLoad& load = scenario.load.points[i];
    if (load.target == LoadTarget::needle_node) {
      f.segment<3>(6 * node_index(load.node, model.node_count(), i)) += load.force_W_N;
    }
  }
  return f;
}

Eigen::VectorXd gel_loads(const Scenario& scenario, const fem::GelModel& model) {
  Eigen::VectorXd f = Eigen::VectorXd::Zero(model.dof_count());
  const Eigen::Matrix3d R_GW = scenario.gel.X_WG.linear().transpose();
  for (std::size_t i = 0; i < scenario.load.points.size(); ++i) {
    const PointLoad& load = scenario.load.points[i];
    const Eigen::Vector3d force_G = R_GW * load.force_W_N;
    if (load.target == LoadTarget::gel_node) {
      f.segment<3>(3 * node_index(load.node, model.mesh.node_count(), i)) += force_G;
    } else if (load.target == LoadTarget::gel_region) {
      std::vector<fem::NodeIndex> nodes;
      for (fem::NodeIndex n = 0; n < model.mesh.node_count(); ++n) {
        if (load.region_G_m.contains(model.mesh.node(n))) {
          nodes.push_back(n);
        }
      }
      if (nodes.empty()) {
        throw ConfigError(load_name(i) + ": no gel node lies in the box min_m .. max_m");
      }
      for (const fem::NodeIndex n : nodes) {
        f.segment<3>(3 * n) += force_G / static_cast<double>(nodes.size());
      }
    }
  }
  return f;
}

}  // namespace

fem::EquilibriumProblem equilibrium_problem(const Scenario& scenario, const Eigen::Isometry3d& X_WB,
                                            std::optional<fem::TetMesh> gel_mesh) {
  const EquilibriumConfig& options = scenario.equilibrium;
  fem::EquilibriumProblem problem;
  problem.load_steps = options.load_steps;
  problem.max_iterations = options.max_iterations;
  problem.residual_tolerance_N = options.residual_tolerance_N;
  if (options.bodies != Bodies::gel) {
    problem.needle = fem::make_needle_model(scenario.needle, X_WB);
    problem.needle_loads = needle_loads(scenario, *problem.needle, problem.tip_load_N);
  }
  if (options.bodies != Bodies::needle && gel_mesh) {
    problem.gel = fem::make_gel_model(gel_parameters(scenario.gel), std::move(*gel_mesh));
    problem.gel_loads = gel_loads(scenario, *problem.gel);
  }
  return problem;
}

}  // namespace needlesteer::config
