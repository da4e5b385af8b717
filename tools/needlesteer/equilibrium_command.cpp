// `needlesteer equilibrium`: static equilibrium of the needle (clamped at the robot's start pose)
// and of the gel under the scenario's dead loads; writes DIR/summary.json and optional VTK files.
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>

#include <spdlog/fmt/fmt.h>
#include <spdlog/spdlog.h>

#include "config/config_error.hpp"
#include "config/start_pose.hpp"

#include "app/scenario_options.hpp"
#include "config/fem_adapter.hpp"
#include "config/layers.hpp"
#include "offline/json_pose.hpp"
#include "offline/vtk_writer.hpp"
#include "tools/needlesteer/commands.hpp"

namespace needlesteer::tools {

namespace {

struct EquilibriumOptions {
  app::ScenarioOptions scenario;
  std::string out_dir;
  bool vtk = false;
};

nlohmann::json needle_summary(const fem::NeedleEquilibrium& needle) {
  const fem::NeedleState& state = needle.result.state;
  const Eigen::Isometry3d& X_WB = needle.model.X_WB_rest;
  const double L = needle.model.length_m;
  const Eigen::Vector3d tip_B = X_WB.inverse() * state.tip();
  const Eigen::Vector3d axis_B =
      X_WB.linear().transpose() * fem::tip_direction(needle.model, state);
  double max_displacement = 0.0;
  for (std::size_t i = 0; i < state.nodes.size(); ++i) {
    max_displacement =
        std::max(max_displacement, (state.nodes[i].x - needle.rest.nodes[i].x).norm());
  }
  Eigen::Isometry3d X_WTip = Eigen::Isometry3d::Identity();
  X_WTip.translation() = state.tip();
  X_WTip.linear() = state.nodes.back().R * X_WB.linear();
  return {{"converged", needle.result.converged},
          {"failure", needle.result.failure},
          {"nodes", needle.model.node_count()},
          {"iterations", needle.result.iterations},
          {"residual_norms", needle.result.residual_norms},
          {"tip", offline::pose_to_json(X_WTip)},
          {"tip_direction", offline::to_json(fem::tip_direction(needle.model, state))},
          {"tip_load_N", needle.tip_load_N},
          {"tip_deflection_over_L", tip_B.x() / L},
          {"tip_shortening_over_L", (L - tip_B.z()) / L},
          {"tip_rotation_rad", std::atan2(axis_B.x(), axis_B.z())},
          {"max_displacement_m", max_displacement}};
}

nlohmann::json gel_summary(const config::Scenario& scenario, const fem::GelEquilibrium& gel) {
  const Eigen::Matrix3Xd u = gel.result.x - gel.model.mesh.rest_positions_G_m;
  Eigen::Index node = 0;
  const double max_u = u.colwise().norm().maxCoeff(&node);
  return {{"converged", gel.result.converged},
          {"failure", gel.result.failure},
          {"nodes", gel.model.mesh.node_count()},
          {"tets", gel.model.mesh.tet_count()},
          {"free_dofs", gel.model.free_count},
          {"iterations", gel.result.iterations},
          {"residual_norms", gel.result.residual_norms},
          {"max_displacement_m", max_u},
          {"max_displacement_node", node},
          {"max_displacement_node_W_m",
           offline::to_json(scenario.gel.X_WG * Eigen::Vector3d(gel.result.x.col(node)))}};
}

void write_vtk(const std::filesystem::path& dir, const config::Scenario& scenario,
               const fem::Equilibrium& result) {
  if (result.needle) {
    offline::write_needle_vtu(dir / "needle.vtu", result.needle->result.state, result.needle->rest);
  }
  if (result.gel) {
    const Eigen::Matrix3Xd x_W = scenario.gel.X_WG * result.gel->result.x;
    const Eigen::Matrix3Xd u_W = scenario.gel.X_WG.linear() *
                                 (result.gel->result.x - result.gel->model.mesh.rest_positions_G_m);
    offline::write_gel_vtu(dir / "gel.vtu", result.gel->model.mesh, x_W, u_W);
  }
}

void print_text(const nlohmann::json& summary) {
  if (summary.contains("needle")) {
    const auto& n = summary["needle"];
    std::cout << fmt::format(
        "needle: {} in {} Newton iterations; tip deflection w/L {:.5f}, shortening u/L {:.5f}, "
        "tip rotation {:.5f} rad (tip load {:.4g} N)\n",
        n["converged"].get<bool>() ? "converged" : "FAILED", n["iterations"].get<int>(),
        n["tip_deflection_over_L"].get<double>(), n["tip_shortening_over_L"].get<double>(),
        n["tip_rotation_rad"].get<double>(), n["tip_load_N"].get<double>());
  }
  if (summary.contains("gel")) {
    const auto& g = summary["gel"];
    std::cout << fmt::format(
        "gel: {} in {} Newton iterations; {} nodes, {} tets; max "
        "displacement {:.4g} mm\n",
        g["converged"].get<bool>() ? "converged" : "FAILED", g["iterations"].get<int>(),
        g["nodes"].get<int>(), g["tets"].get<std::size_t>(),
        g["max_displacement_m"].get<double>() * 1e3);
  }
}

void run(const EquilibriumOptions& options) {
  const config::Scenario scenario = options.scenario.load();
  const Eigen::Isometry3d X_WB =
      scenario.robot.X_WR * config::require_reachable_start(scenario).X_RB;
  std::optional<fem::TetMesh> mesh;
  if (scenario.equilibrium.bodies != config::Bodies::needle) {
    mesh = config::read_gel_mesh(scenario.gel);
  }
  const fem::Equilibrium result =
      fem::solve_equilibrium(config::equilibrium_problem(scenario, X_WB, std::move(mesh)));
  nlohmann::json summary{{"scenario", scenario.source},
                         {"needle_base", offline::pose_to_json(X_WB)},
                         {"frame", "world"}};
  bool ok = true;
  if (result.needle) {
    summary["needle"] = needle_summary(*result.needle);
    ok = ok && result.needle->result.converged;
  }
  if (result.gel) {
    summary["gel"] = gel_summary(scenario, *result.gel);
    ok = ok && result.gel->result.converged;
  }
  const std::filesystem::path dir =
      options.out_dir.empty() ? scenario.run.output_dir : std::filesystem::path(options.out_dir);
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "summary.json") << summary.dump(2) << '\n';
  if (options.vtk || scenario.run.write_vtk) {
    write_vtk(dir, scenario, result);
  }
  print_text(summary);
  spdlog::info("wrote {}", (dir / "summary.json").string());
  if (!ok) {
    throw std::runtime_error("equilibrium not reached (see summary.json)");
  }
}

}  // namespace

app::Command add_equilibrium_command(CLI::App& app) {
  auto options = std::make_shared<EquilibriumOptions>();
  CLI::App* command = app::add_scenario_command(
      app, "equilibrium",
      "Static equilibrium of the needle (clamped at the start pose) and the gel under the "
      "scenario's [load]; writes DIR/summary.json",
      options->scenario);
  command->add_option("--out", options->out_dir, "Output folder (default: run.output_dir)");
  command->add_flag("--vtk", options->vtk, "Also write needle.vtu and gel.vtu (ParaView)");
  return {command, [options] { run(*options); }};
}

}  // namespace needlesteer::tools
