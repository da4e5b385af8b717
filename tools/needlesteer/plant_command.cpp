// `needlesteer plant [SCENARIO] [--set k=v]... [--summary FILE.json]`: the plant as a process over
// DDS (tools/needlesteer/plant_node.hpp), a robot cell that is not the controller's model, on the
// scenario's daemon.dds_domain, daemon.dds_config and daemon.robot_namespace (the daemon's own
// settings, so that the two meet). SIGINT or SIGTERM ends it (exit 0): its true errors are
// printed, and written to FILE.json with --summary.
#include <csignal>
#include <fstream>
#include <iostream>
#include <memory>

#include <spdlog/spdlog.h>

#include "app/scenario_options.hpp"
#include "app/stop_signals.hpp"
#include "config/config_error.hpp"
#include "ipc/dds_settings.hpp"
#include "runtime/thread_pools.hpp"
#include "tools/needlesteer/commands.hpp"
#include "tools/needlesteer/plant_node.hpp"

namespace needlesteer::tools {

namespace {

struct PlantOptions {
  app::ScenarioOptions scenario;
  std::string summary_file;
};

// Opened before the run, so that a folder that does not exist is said at once, not at the end.
std::ofstream open_summary(const std::string& file) {
  std::ofstream out;
  if (!file.empty()) {
    out.open(file);
    if (!out) {
      throw config::ConfigError("--summary " + file + ": cannot write the file");
    }
  }
  return out;
}

void run(const PlantOptions& options) {
  const config::Scenario scenario = options.scenario.load();
  if (scenario.daemon.security.enabled()) {
    throw config::ConfigError(
        "daemon.security: the plant process takes no part in DDS Security (its identity would "
        "be the daemon's); run it against a daemon without [daemon.security]");
  }
  std::ofstream summary = open_summary(options.summary_file);
  app::flag_stop_signals();
  // The plant's factorisations, beside the daemon's on the same machine (runtime/thread_pools.hpp).
  runtime::limit_blas_threads(runtime::worker_pool_threads(scenario.compliance.worker_threads));
  PlantNode node(scenario, ipc::dds_settings(scenario.daemon, "needlesteer plant"));
  spdlog::info("plant ready: {} Hz, {} nodes, DDS domain {}; tip tracker {} Hz, markers {} Hz",
               scenario.run.rate_Hz, scenario.gel.target_nodes, scenario.daemon.dds_domain,
               scenario.plant.tip_tracker.rate_Hz, scenario.plant.markers.rate_Hz);
  node.run(app::stop_flag());
  std::cout << node.describe() << '\n';
  if (summary.is_open()) {
    summary << node.summary().dump(2) << '\n';
    spdlog::info("wrote {}", options.summary_file);
  }
}

}  // namespace

app::Command add_plant_command(CLI::App& app) {
  auto options = std::make_shared<PlantOptions>();
  CLI::App* command = app::add_scenario_command(
      app, "plant",
      "The plant as a process over DDS, in place of the robot cell: follows joint_command, "
      "publishes joint_state, tip_measurement and marker_measurement ([plant]); until SIGINT or "
      "SIGTERM, then prints its true errors",
      options->scenario);
  command->add_option("--summary", options->summary_file,
                      "Write the true errors to FILE.json at the end (plant_target_error_mean_mm, "
                      "..., steps, faults)");
  return {command, [options] { run(*options); }};
}

}  // namespace needlesteer::tools
