// `needlesteer sweep`: one run per value of one scenario key (the paper's sensitivity studies:
// controller.dq_rad, controller.blend_depth_m, gel.target_nodes, interaction.anchor_spacing_m),
// each in DIR/KEY=VALUE/, and a table of the results in DIR/sweep.csv and DIR/sweep.md.
#include <unistd.h>

#include <fstream>
#include <iostream>
#include <memory>

#include <spdlog/fmt/fmt.h>
#include <spdlog/spdlog.h>

#include "app/scenario_options.hpp"
#include "offline/insertion_run.hpp"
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

// The table's columns: summary keys.
const std::vector<std::string> kColumns{"completed",
                                        "target_error_mean_mm",
                                        "target_error_max_mm",
                                        "path_error_mean_mm",
                                        "path_error_max_mm",
                                        "final_target_error_mm",
                                        "obstacle_hits",
                                        "gel_max_displacement_mm",
                                        "needle_max_deflection_mm",
                                        "nodes",
                                        "step_time_ms_median"};

std::string cell(const nlohmann::json& value) {
  if (value.is_number_float()) {
    return fmt::format("{:.4g}", value.get<double>());
  }
  return value.dump();
}

void write_tables(const std::filesystem::path& dir, const std::string& key,
                  const std::vector<std::pair<std::string, nlohmann::json>>& rows) {
  std::ofstream csv(dir / "sweep.csv");
  std::ofstream md(dir / "sweep.md");
  csv << key;
  md << "| " << key;
  for (const std::string& column : kColumns) {
    csv << ',' << column;
    md << " | " << column;
  }
  csv << '\n';
  md << " |\n|---";
  for (std::size_t i = 0; i < kColumns.size(); ++i) {
    md << "|---";
  }
  md << "|\n";
  for (const auto& [value, summary] : rows) {
    csv << value;
    md << "| " << value;
    for (const std::string& column : kColumns) {
      csv << ',' << cell(summary[column]);
      md << " | " << cell(summary[column]);
    }
    csv << '\n';
    md << " |\n";
  }
}

void run(const SweepOptions& options) {
  const std::filesystem::path dir(options.out_dir);
  std::filesystem::create_directories(dir);
  std::vector<std::pair<std::string, nlohmann::json>> rows;
  for (const std::string& value : options.values) {
    app::ScenarioOptions scenario = options.scenario;
    scenario.overrides.push_back(options.key + "=" + value);
    offline::RunRequest request;
    request.scenario = scenario.load();
    request.controller = options.controller;
    request.out_dir = dir / (options.key + "=" + value);
    request.progress = ::isatty(STDERR_FILENO) == 1;
    const offline::RunResult result = offline::run_insertion(request);
    std::cout << fmt::format("{} = {}: target error mean {:.3f} mm, max {:.3f} mm{}\n", options.key,
                             value, result.summary["target_error_mean_mm"].get<double>(),
                             result.summary["target_error_max_mm"].get<double>(),
                             result.fault.empty() ? "" : " (FAULT: " + result.fault + ")");
    rows.emplace_back(value, result.summary);
  }
  write_tables(dir, options.key, rows);
  std::ifstream table(dir / "sweep.md");
  std::cout << table.rdbuf();
  spdlog::info("wrote {}/sweep.csv and sweep.md", dir.string());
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
