// needlesteer: the offline tool (ARCHITECTURE.md section 5). Each subcommand takes the scenario
// file as an optional first positional argument and --set overrides, and exits with status 2 on
// invalid configuration.
#include <string>

#include "app/logging.hpp"
#include "app/run_cli.hpp"
#include "tools/needlesteer/commands.hpp"

int main(int argc, char** argv) {
  using namespace needlesteer;
  CLI::App app{"needlesteer: offline tool of the needle-insertion controller", "needlesteer"};
  app.require_subcommand(1);
  app.fallthrough();  // --log-level may follow the subcommand too
  std::string log_level = "warn";
  app::add_log_level_option(app, log_level);
  const std::vector<app::Command> commands{
      tools::add_kinematics_command(app),  tools::add_start_pose_command(app),
      tools::add_equilibrium_command(app), tools::add_run_command(app),
      tools::add_sweep_command(app),       tools::add_plant_command(app),
      tools::add_bench_command(app),       tools::add_urdf_command(app),
  };
  return app::run_cli(app, commands, argc, argv, [&] { app::setup_logging(log_level); });
}
