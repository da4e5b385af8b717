#include "fem/sim/equilibrium.hpp"

#include "config/config_error.hpp"
#include "fem/sim/scenario_models.hpp"

namespace needlesteer::fem {

namespace {

std::string load_name(std::size_t i) { return "load.points[" + std::to_string(i) + "]"; }

// Resolves a possibly negative node index (-1 = last) or throws.
int node_index(int node, int count, std::size_t load) {
  const int index = node < 0 ? count + node : node;
  if (index < 0 || index >= count) {
    throw config::ConfigError(load_name(load) + ".node = " + std::to_string(node) +
                              ": out of range: allowed -" + std::to_string(count) + " .. " +
                              std::to_string(count - 1));
  }
  return index;
}

}  // namespace

Eigen::VectorXd needle_loads(const config::Scenario& scenario, const NeedleModel& model,
                             double& tip_load_N) {
  Eigen::VectorXd f = Eigen::VectorXd::Zero(6 * model.node_count());
  tip_load_N = scenario.load.alpha * model.section.bending_stiffness_Nm2() /
               (model.length_m * model.length_m);
  // Along x of the needle base frame: perpendicular to the needle.
  f.segment<3>(6 * (model.node_count() - 1)) += tip_load_N * model.X_WB_rest.linear().col(0);
  for (std::size_t i = 0; i < scenario.load.points.size(); ++i) {
    const config::PointLoad& load = scenario.load.points[i];
    if (load.target == config::LoadTarget::needle_node) {
      f.segment<3>(6 * node_index(load.node, model.node_count(), i)) += load.force_W_N;
    }
  }
  return f;
}

Eigen::VectorXd gel_loads(const config::Scenario& scenario, const GelModel& model) {
  Eigen::VectorXd f = Eigen::VectorXd::Zero(model.dof_count());
  const Eigen::Matrix3d R_GW = scenario.gel.X_WG.linear().transpose();
  for (std::size_t i = 0; i < scenario.load.points.size(); ++i) {
    const config::PointLoad& load = scenario.load.points[i];
    const Eigen::Vector3d force_G = R_GW * load.force_W_N;
    if (load.target == config::LoadTarget::gel_node) {
      f.segment<3>(3 * node_index(load.node, model.mesh.node_count(), i)) += force_G;
    } else if (load.target == config::LoadTarget::gel_region) {
      std::vector<NodeIndex> nodes;
      for (NodeIndex n = 0; n < model.mesh.node_count(); ++n) {
        if (load.region_G_m.contains(model.mesh.node(n))) {
          nodes.push_back(n);
        }
      }
      if (nodes.empty()) {
        throw config::ConfigError(load_name(i) + ": no gel node lies in the box min_m .. max_m");
      }
      for (const NodeIndex n : nodes) {
        f.segment<3>(3 * n) += force_G / static_cast<double>(nodes.size());
      }
    }
  }
  return f;
}

Equilibrium solve_equilibrium(const config::Scenario& scenario, const Eigen::Isometry3d& X_WB,
                              std::optional<TetMesh> gel_mesh) {
  const config::EquilibriumConfig& options = scenario.equilibrium;
  Equilibrium out;
  if (options.bodies != config::Bodies::gel) {
    NeedleEquilibrium needle{make_needle_model(scenario.needle, X_WB), {}, {}, 0.0};
    needle.rest = rest_state(needle.model);
    const Eigen::VectorXd f = needle_loads(scenario, needle.model, needle.tip_load_N);
    NeedleStaticOptions needle_options;
    needle_options.load_steps = options.load_steps;
    needle_options.max_iterations = options.max_iterations;
    needle_options.residual_tolerance = options.residual_tolerance_N;
    needle.result = solve_needle_static(needle.model, needle.rest, f, needle_options);
    out.needle = std::move(needle);
  }
  if (options.bodies != config::Bodies::needle && gel_mesh) {
    GelEquilibrium gel{make_gel_model(scenario.gel, std::move(*gel_mesh)), {}};
    const Eigen::VectorXd f = gel_loads(scenario, gel.model);
    StaticOptions gel_options;
    gel_options.load_steps = options.load_steps;
    gel_options.max_iterations = options.max_iterations;
    gel_options.residual_tolerance_N = options.residual_tolerance_N;
    gel.result = solve_gel_static(gel.model, gel.model.mesh.rest_positions_G_m, f, gel_options);
    out.gel = std::move(gel);
  }
  return out;
}

}  // namespace needlesteer::fem
