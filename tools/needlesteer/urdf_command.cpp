// `needlesteer urdf`: the scenario's robot as a URDF (the one needlesteerd publishes on
// /robot_description), for RViz, robot_state_publisher or check_urdf.
#include <iostream>
#include <memory>

#include "app/scenario_options.hpp"
#include "config/robot_urdf.hpp"
#include "tools/needlesteer/commands.hpp"

namespace needlesteer::tools {

app::Command add_urdf_command(CLI::App& app) {
  auto options = std::make_shared<app::ScenarioOptions>();
  CLI::App* command = app::add_scenario_command(
      app, "urdf",
      "Print the robot as a URDF: the scenario's DH table, base pose, needle holder and needle, "
      "the joints named as ros2.joint_names",
      *options);
  return {command, [options] { std::cout << config::robot_urdf(options->load()); }};
}

}  // namespace needlesteer::tools
