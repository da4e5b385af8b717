#include "offline/sweep.hpp"

#include <fstream>
#include <utility>

#include <spdlog/fmt/fmt.h>
#include <nlohmann/json.hpp>

namespace needlesteer::offline {

namespace {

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

}  // namespace

void run_sweep(const SweepRequest& request) {
  std::filesystem::create_directories(request.out_dir);
  std::vector<std::pair<std::string, nlohmann::json>> rows;
  for (const std::string& value : request.values) {
    const std::string name = request.key + "=" + value;
    RunSpec spec = request.run;
    spec.scenario = spec.scenario.with(name);
    RunRequest run = load_request(spec);
    run.out_dir = request.out_dir / name;
    run.max_steps = request.max_steps;
    run.progress = request.progress;
    run.on_step = request.on_step;
    const RunResult result = run_insertion(run);
    if (request.on_run) {
      request.on_run(value, result);
    }
    rows.emplace_back(value, result.summary);
  }
  write_tables(request.out_dir, request.key, rows);
}

}  // namespace needlesteer::offline
