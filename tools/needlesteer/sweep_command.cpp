// `needlesteer sweep`: one run per value of one scenario key (the paper's sensitivity studies:
// controller.dq_rad, controller.blend_depth_m, gel.target_nodes, interaction.anchor_spacing_m),
// each in DIR/KEY=VALUE/, and a table of the results in DIR/sweep.csv and DIR/sweep.md
// (offline/sweep.hpp).
#include <unistd.h>

#include <fstream>
#include <iostream>
#include <memory>

#include <spdlog/fmt/fmt.h>
#include <spdlog/spdlog.h>

#include "app/scenario_options.hpp"
#include "offline/sweep.hpp"
#include "tools/needlesteer/commands.hpp"
#include "tools/needlesteer/offline_options.hpp"

namespace needlesteer::tools {

namespace {

struct SweepOptions {
  app::ScenarioOptions scenario;
  runtime::Controller controller = runtime::Controller::inverse;
  std::string key;
  std::vector<std::string> values;
  std::string out_dir = "results/sweep";
};

void run(const SweepOptions& options) {
  offline::SweepRequest request;
  request.run.scenario = scenario_source(options.scenario);
  request.run.controller = options.controller;
  request.key = options.key;
  request.values = options.values;
  request.out_dir = options.out_dir;
  request.progress = ::isatty(STDERR_FILENO) == 1;
  request.on_run = [&options](const std::string& value, const offline::RunResult& result) {
    std::cout << fmt::format("{} = {}: target error mean {:.3f} mm, max {:.3f} mm{}\n", options.key,
                             value, result.summary["target_error_mean_mm"].get<double>(),
                             result.summary["target_error_max_mm"].get<double>(),
                             result.fault.empty() ? "" : " (FAULT: " + result.fault + ")");
  };
  offline::run_sweep(request);
  std::ifstream table(request.out_dir / "sweep.md");
  std::cout << table.rdbuf();
  spdlog::info("wrote {}/sweep.csv and sweep.md", request.out_dir.string());
}

}  // namespace

app::Command add_sweep_command(CLI::App& app) {
  auto options = std::make_shared<SweepOptions>();
  CLI::App* command = app::add_scenario_command(
      app, "sweep",
      "One run per value of a scenario key; writes DIR/KEY=VALUE/ per run and DIR/sweep.csv, "
      "DIR/sweep.md",
      options->scenario);
  command->add_option("--param", options->key, "The scenario key, e.g. controller.dq_rad")
      ->required();
  command->add_option("--values", options->values, "Comma-separated values, e.g. 0.001,0.01,0.1")
      ->required()
      ->delimiter(',');
  add_controller_option(*command, options->controller);
  command->add_option("--out", options->out_dir, "Output folder")->capture_default_str();
  return {command, [options] { run(*options); }};
}

}  // namespace needlesteer::tools
