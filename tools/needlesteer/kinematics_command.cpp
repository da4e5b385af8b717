// `needlesteer kinematics`: forward kinematics of the scenario's robot at given joint positions,
// for users checking the model against their own robot.
#include <iostream>
#include <memory>
#include <numbers>

#include <spdlog/spdlog.h>

#include "app/scenario_options.hpp"
#include "config/config_error.hpp"
#include "config/start_pose.hpp"
#include "offline/json_pose.hpp"
#include "tools/needlesteer/commands.hpp"

namespace needlesteer::tools {

namespace {

struct KinematicsOptions {
  app::ScenarioOptions scenario;
  std::vector<double> q_deg;
  std::vector<double> q_rad;
};

robot::JointVector joints(const KinematicsOptions& options) {
  if (options.q_deg.empty() && options.q_rad.empty()) {
    throw config::ConfigError(
        "kinematics: give the joint positions with --q-deg a,b,c,d,e,f or --q-rad a,b,c,d,e,f");
  }
  const bool degrees = !options.q_deg.empty();
  const std::vector<double>& values = degrees ? options.q_deg : options.q_rad;
  robot::JointVector q = Eigen::Map<const robot::JointVector>(values.data());
  return degrees ? robot::JointVector(q * std::numbers::pi / 180.0) : q;
}

void run(const KinematicsOptions& options) {
  const config::Scenario scenario = options.scenario.load();
  const robot::JointVector q_rad = joints(options);
  const robot::SerialChain& chain = scenario.robot.chain;
  const bool within_limits = chain.limits().contains(q_rad);
  if (!within_limits) {
    spdlog::warn("joint {} is outside its limits", *chain.limits().first_violation(q_rad) + 1);
  }
  const Eigen::Isometry3d X_RE = chain.flange_pose(q_rad);
  const nlohmann::json out{
      {"frame", "robot base"},
      {"q_rad", offline::joints_to_json(q_rad)},
      {"within_limits", within_limits},
      {"flange", offline::pose_to_json(X_RE)},
      {"needle_base", offline::pose_to_json(X_RE * scenario.robot.X_EB)},
      {"needle_tip",
       offline::pose_to_json(X_RE * config::tip_in_flange(scenario.robot, scenario.needle))},
  };
  std::cout << out.dump(2) << '\n';
}

}  // namespace

app::Command add_kinematics_command(CLI::App& app) {
  auto options = std::make_shared<KinematicsOptions>();
  CLI::App* command = app::add_scenario_command(
      app, "kinematics",
      "Print the flange, needle base and needle tip poses (JSON, robot base frame) "
      "for given joint positions",
      options->scenario);
  auto* deg = command->add_option("--q-deg", options->q_deg, "Joint positions J1..J6 in degrees")
                  ->delimiter(',')
                  ->expected(6);
  auto* rad = command->add_option("--q-rad", options->q_rad, "Joint positions J1..J6 in radians")
                  ->delimiter(',')
                  ->expected(6);
  deg->excludes(rad);
  return {command, [options] { run(*options); }};
}

}  // namespace needlesteer::tools
