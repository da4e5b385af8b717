// A slow compliance worker slows an offline run instead of ending it (offline/insertion_run.hpp,
// runtime/progress_limiter.hpp): the worker is throttled through the session's seam
// (tests/fault_injection.hpp) to about 0.15 s a refresh (6 periods) on a run paced as needlesteerd
// cycles. The progress slows, holds when the tip is compliance.hold_distance_m from the linearised
// state, resumes by itself, and the run ends at the path's end as accurately as the sync run.
#include <nlohmann/json.hpp>

#include <catch2/catch.hpp>

#include <filesystem>

#include "csv_table.hpp"
#include "fault_injection.hpp"
#include "offline/insertion_run.hpp"
#include "offline/run_spec.hpp"
#include "scenario_file.hpp"

using needlesteer::testing::CsvTable;
using needlesteer::testing::read_csv;
using needlesteer::testing::TemporaryFolder;
namespace offline = needlesteer::offline;

TEST_CASE("A slow compliance worker slows the paced run, which holds, resumes and completes",
          "[offline][async]") {
  needlesteer::testing::FaultInjection faults;
  faults.worker_delay_s = 0.15;
  const TemporaryFolder out;
  offline::RunSpec spec;
  spec.scenario = {
      std::filesystem::path(NEEDLESTEER_SOURCE_DIR) / "config/scenarios/simple.toml",
      {"gel.target_nodes=600", "compliance.mode=async", "compliance.hold_distance_m=0.001"}};
  offline::RunRequest request = offline::load_request(spec);
  request.out_dir = out.path();
  request.paced = true;
  request.seam = &faults;
  const nlohmann::json s = offline::run_insertion(request).summary;
  INFO(s.dump(2));
  CHECK(s["completed"] == true);
  CHECK(s["obstacle_hits"] == 0);
  CHECK(s["reached_target"] == true);
  CHECK(s["target_error_mean_mm"].get<double>() < 0.1);
  CHECK(s["target_error_max_mm"].get<double>() < 0.6);
  CHECK(s["worker_held_steps"].get<int>() > 10);               // held
  CHECK(s["steps"].get<int>() > 1.2 * 820);                    // slowed: the path takes 820 cycles
  CHECK(s["worker_refresh_ms_median"].get<double>() > 150.0);  // the throttle's
  const CsvTable trace = read_csv(out.path() / "trace.csv");
  const std::size_t held = trace.column("held");
  int resumed = 0;  // held cycles followed by a step
  for (std::size_t row = 1; row < trace.rows.size(); ++row) {
    resumed += trace.rows[row - 1][held] == "1" && trace.rows[row][held] == "0" ? 1 : 0;
  }
  CHECK(resumed >= 3);
}
