#pragma once
// A sweep (`needlesteer sweep`, the Python module's sweep): one run per value of one scenario key,
// each in DIR/KEY=VALUE/, one after another, and a table of their summaries in DIR/sweep.csv and
// DIR/sweep.md.
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "offline/insertion_run.hpp"
#include "offline/run_spec.hpp"

namespace needlesteer::offline {

struct SweepRequest {
  RunSpec run;      ///< what every run shares; each value is one more override of its scenario
  std::string key;  ///< the scenario key, e.g. controller.dq_rad
  std::vector<std::string> values;  ///< its values (TOML), as they name the runs' folders
  std::filesystem::path out_dir;
  int max_steps = 0;      ///< each run's (RunRequest::max_steps)
  bool progress = false;  ///< each run's progress line on stderr
  /// Called with each step's record of every run (RunRequest::on_step).
  std::function<void(const StepRecord&)> on_step;
  /// Called after each run, with its value and result, before the next run starts.
  std::function<void(const std::string& value, const RunResult&)> on_run;
};

/// Runs the values in order and writes the tables; throws as run_insertion and load_request do
/// (a value the key cannot take: config::ConfigError, the runs before it done).
void run_sweep(const SweepRequest& request);

}  // namespace needlesteer::offline
