// `needlesteer start-pose`: loads and validates the scenario, places the robot by inverse
// kinematics with the needle tip a standoff in front of the gel entry point, aligned with the
// path's first tangent, and prints joints and poses.
#include <cmath>
#include <iostream>
#include <memory>
#include <numbers>

#include <spdlog/fmt/fmt.h>

#include "app/scenario_options.hpp"
#include "config/path_report.hpp"
#include "config/scenario.hpp"
#include "config/start_pose.hpp"
#include "fem/inverse/joint_scale.hpp"
#include "offline/json_pose.hpp"
#include "tools/needlesteer/commands.hpp"

namespace needlesteer::tools {

namespace {

struct StartPoseOptions {
  app::ScenarioOptions scenario;
  bool json = false;
};

// The start pose's wrist: the angle between the axes of joints 4 and 6 (fem/inverse/joint_scale).
double wrist_singularity_deg(const config::Scenario& scenario, const config::StartPose& start) {
  return fem::wrist_singularity_angle(scenario.robot.chain.forward_kinematics(start.ik.q_rad)) *
         180.0 / std::numbers::pi;
}

nlohmann::json path_json(const config::PathReport& path) {
  nlohmann::json obstacles = nlohmann::json::array();
  for (const config::ObstacleReport& o : path.obstacles) {
    obstacles.push_back({{"path_clearance_mm", o.path_clearance_m * 1e3},
                         {"straight_clearance_mm", o.straight_clearance_m * 1e3}});
  }
  return {{"max_curvature_per_m", path.shape.max_curvature_per_m},
          {"turning_deg", path.shape.turning_rad * 180.0 / std::numbers::pi},
          {"needle_yield_curvature_per_m", path.needle_yield_curvature_per_m},
          {"obstacles", obstacles}};
}

nlohmann::json start_pose_json(const config::Scenario& scenario, const config::StartPose& start) {
  return {
      {"scenario", scenario.source},
      {"frame", "robot base (entry point and path tangent: world)"},
      {"q_rad", offline::joints_to_json(start.ik.q_rad)},
      {"q_deg", offline::joints_to_json(start.ik.q_rad * 180.0 / std::numbers::pi)},
      {"entry_point_W_m", offline::to_json(start.p_WEntry)},
      {"path_tangent_W", offline::to_json(start.u_WPath)},
      {"standoff_m", scenario.run.start_standoff_m},
      {"flange", offline::pose_to_json(start.X_RE)},
      {"needle_base", offline::pose_to_json(start.X_RB)},
      {"needle_tip", offline::pose_to_json(start.X_RTip)},
      {"ik",
       {{"position_error_m", start.ik.position_error_m},
        {"axis_error_rad", start.ik.rotation_error_rad},
        {"iterations", start.ik.iterations}}},
      {"wrist_singularity_deg", wrist_singularity_deg(scenario, start)},
      {"path", path_json(config::path_report(scenario))},
  };
}

// Rounding noise (1e-17) would print as "-0.000".
double tidy(double x) { return std::abs(x) < 1e-9 ? 0.0 : x; }

std::string vec(const Eigen::Vector3d& v, double scale) {
  return fmt::format("[{:9.3f} {:9.3f} {:9.3f}]", tidy(v.x() * scale), tidy(v.y() * scale),
                     tidy(v.z() * scale));
}

// How hard the path is: its shape and the obstacles' clearances (config/path_report.hpp).
void print_path(const config::PathReport& path) {
  const double curvature = path.shape.max_curvature_per_m;
  std::cout << fmt::format(
      "path          largest rest curvature {:.2f} /m ({:.2f} times the needle's yield curvature "
      "{:.2f} /m), turning {:.1f} deg\n",
      curvature, curvature / path.needle_yield_curvature_per_m, path.needle_yield_curvature_per_m,
      path.shape.turning_rad * 180.0 / std::numbers::pi);
  for (std::size_t i = 0; i < path.obstacles.size(); ++i) {
    const config::ObstacleReport& o = path.obstacles[i];
    std::cout << fmt::format(
        "obstacle {}    clearance from the needle's surface {:.2f} mm on the path at rest, {:.2f} "
        "mm straight from the entry to the end{}\n",
        i, o.path_clearance_m * 1e3, o.straight_clearance_m * 1e3,
        o.straight_clearance_m < 0.0 ? " (a straight needle hits it)" : "");
  }
}

void print_text(const config::Scenario& scenario, const config::StartPose& start) {
  const robot::JointVector q_deg = start.ik.q_rad * 180.0 / std::numbers::pi;
  std::cout << fmt::format("scenario      {}\n", scenario.source)
            << fmt::format("entry point   {} mm (world)\n", vec(start.p_WEntry, 1e3))
            << fmt::format("path tangent  {} (world)\n", vec(start.u_WPath, 1.0))
            << fmt::format("start         needle tip {:.1f} mm in front of the entry point\n",
                           scenario.run.start_standoff_m * 1e3)
            << fmt::format("joints (deg)  {:8.3f} {:8.3f} {:8.3f} {:8.3f} {:8.3f} {:8.3f}\n",
                           tidy(q_deg[0]), tidy(q_deg[1]), tidy(q_deg[2]), tidy(q_deg[3]),
                           tidy(q_deg[4]), tidy(q_deg[5]))
            << "poses in the robot base frame   position (mm)                      z axis\n";
  const auto pose_line = [](const char* name, const Eigen::Isometry3d& X) {
    return fmt::format("  {:<12}  {}   {}\n", name, vec(X.translation(), 1e3),
                       vec(X.linear().col(2), 1.0));
  };
  std::cout << pose_line("flange", start.X_RE) << pose_line("needle base", start.X_RB)
            << pose_line("needle tip", start.X_RTip)
            << fmt::format(
                   "inverse kinematics: tip error {:.2e} m, axis error {:.2e} rad, {} "
                   "iterations\n",
                   start.ik.position_error_m, start.ik.rotation_error_rad, start.ik.iterations)
            << fmt::format(
                   "wrist         {:.1f} deg from its singularity (joints 4 and 6 aligned)\n",
                   wrist_singularity_deg(scenario, start));
  print_path(config::path_report(scenario));
}

void run(const StartPoseOptions& options) {
  const config::Scenario scenario = options.scenario.load();
  const config::StartPose start = config::require_reachable_start(scenario);
  if (options.json) {
    std::cout << start_pose_json(scenario, start).dump(2) << '\n';
  } else {
    print_text(scenario, start);
  }
}

}  // namespace

app::Command add_start_pose_command(CLI::App& app) {
  auto options = std::make_shared<StartPoseOptions>();
  CLI::App* command = app::add_scenario_command(
      app, "start-pose",
      "Validate the scenario and place the robot at its start pose: needle tip in "
      "front of the gel entry point, along the path",
      options->scenario);
  command->add_flag("--json", options->json, "Print JSON instead of text");
  return {command, [options] { run(*options); }};
}

}  // namespace needlesteer::tools
