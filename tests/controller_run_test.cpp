// The inverse controller end to end: a short insertion on the default scenario (the first 30 % of
// the path, 600-node gel) through `needlesteer run`, against thresholds and the rigid baseline.
#include <nlohmann/json.hpp>

#include <catch2/catch.hpp>

#include <algorithm>
#include <fstream>

#include "csv_table.hpp"
#include "run_program.hpp"
#include "scenario_file.hpp"

using needlesteer::testing::CsvTable;
using needlesteer::testing::kShortRun;
using needlesteer::testing::kTool;
using needlesteer::testing::read_csv;
using needlesteer::testing::run_program;
using needlesteer::testing::TemporaryFolder;

namespace {

nlohmann::json run_controller(const TemporaryFolder& out, const std::string& controller) {
  const auto result = run_program(kTool + " run" + kShortRun + " --controller " + controller +
                                  " --out " + out.path().string());
  INFO(result.err);
  REQUIRE(result.status == 0);
  std::ifstream in(out.path() / "summary.json");
  return nlohmann::json::parse(in);
}

// A run of config/scenarios/SCENARIO on a 600-node gel with settings (" --set ..."); its summary.
nlohmann::json run_scenario(const TemporaryFolder& out, const std::string& scenario,
                            const std::string& settings) {
  const auto result = run_program(kTool + " run " + std::string(NEEDLESTEER_SOURCE_DIR) +
                                  "/config/scenarios/" + scenario + " --set gel.target_nodes=600" +
                                  settings + " --out " + out.path().string());
  INFO(result.err);
  REQUIRE(result.status == 0);
  std::ifstream in(out.path() / "summary.json");
  return nlohmann::json::parse(in);
}

// The run completed, hit no obstacle, and tracked within mean_mm and max_mm.
void check_completed_clear_within(const nlohmann::json& summary, double mean_mm, double max_mm) {
  CHECK(summary["completed"] == true);
  CHECK(summary["obstacle_hits"] == 0);
  CHECK(summary["target_error_mean_mm"].get<double>() < mean_mm);
  CHECK(summary["target_error_max_mm"].get<double>() < max_mm);
}

// The largest needle_max_stress_MPa of trace.csv from `skip` steps after the puncture on.
double largest_stress_after_puncture_MPa(const TemporaryFolder& out, int skip) {
  const CsvTable trace = read_csv(out.path() / "trace.csv");
  const std::size_t phase = trace.column("phase");
  const std::size_t stress = trace.column("needle_max_stress_MPa");
  double largest = 0.0;
  int punctured = 0;
  for (const auto& row : trace.rows) {
    if (row.at(phase) == "punctured" && ++punctured > skip) {
      largest = std::max(largest, std::stod(row.at(stress)));
    }
  }
  CHECK(punctured > 100);
  return largest;
}

// The largest weight of the objective's pursuit rows (trace.csv wp).
double largest_pursuit_weight(const TemporaryFolder& out) {
  const CsvTable trace = read_csv(out.path() / "trace.csv");
  const std::size_t wp = trace.column("wp");
  double largest = 0.0;
  for (const auto& row : trace.rows) {
    largest = std::max(largest, std::stod(row.at(wp)));
  }
  return largest;
}

}  // namespace

TEST_CASE("The inverse controller follows the path, and far better than the rigid baseline",
          "[cli][controller]") {
  const TemporaryFolder inverse_out;
  const nlohmann::json inverse = run_controller(inverse_out, "inverse");
  CHECK(inverse["controller"] == "inverse");
  CHECK(inverse["mode"] == "sync");
  CHECK(inverse["completed"] == true);
  CHECK(inverse["reached_target"] == true);
  CHECK(inverse["obstacle_hits"] == 0);
  // The thresholds: the paper's accuracy (0.5 / 1.8 mm mean / max over its whole insertion),
  // halved.
  CHECK(inverse["target_error_mean_mm"].get<double>() < 0.25);
  CHECK(inverse["target_error_max_mm"].get<double>() < 0.9);
  CHECK(inverse["path_error_mean_mm"].get<double>() < 0.25);
  CHECK(inverse["path_error_max_mm"].get<double>() < 0.9);
  CHECK(inverse["final_target_error_mm"].get<double>() < 0.1);
  // The insertion is real: the needle is in and the gel moved.
  CHECK(inverse["insertion_depth_mm"].get<double>() > 20.0);
  CHECK(inverse["gel_max_displacement_mm"].get<double>() > 1.0);
  // The needle bends along this path without yielding: the pursuit rows stay off.
  CHECK(largest_pursuit_weight(inverse_out) == 0.0);

  const TemporaryFolder rigid_out;
  const nlohmann::json rigid = run_controller(rigid_out, "rigid");
  CHECK(rigid["controller"] == "rigid");
  // Measured mean 0.399 mm (3.2 times the inverse controller's; the rigid error grows with depth,
  // to 6 mm over the whole path) and final 1.015 mm.
  CHECK(rigid["target_error_mean_mm"].get<double>() >
        2.5 * inverse["target_error_mean_mm"].get<double>());
  CHECK(rigid["final_target_error_mm"].get<double>() > 0.5);
}

TEST_CASE("The inverse controller keeps the needle's bending stress under its bound",
          "[cli][controller]") {
  // Unbounded, the short insertion bends the needle to 86 MPa; bounded at 6 % of its 965 MPa
  // yield stress (57.9 MPa) it follows the path as closely (the bound is met along J's null
  // space). The bound is linearised: after the puncture the committed stress stays within 4 %
  // of it (measured 60.4 MPa), and the puncture step itself reached 62.9 MPa.
  const TemporaryFolder out;
  const auto result =
      run_program(kTool + " run" + kShortRun + " --set controller.max_needle_stress_ratio=0.06" +
                  " --controller inverse --out " + out.path().string());
  INFO(result.err);
  REQUIRE(result.status == 0);
  std::ifstream in(out.path() / "summary.json");
  const nlohmann::json summary = nlohmann::json::parse(in);
  CHECK(summary["completed"] == true);
  CHECK(summary["target_error_mean_mm"].get<double>() < 0.25);
  const double bound_MPa = 0.06 * 965.0;
  CHECK(summary["needle_max_stress_MPa"].get<double>() < 1.1 * bound_MPa);
  CHECK(largest_stress_after_puncture_MPa(out, 3) < 1.06 * bound_MPa);
}

TEST_CASE("A setpoint faster than the joints can follow slows the insertion, and the tip stays on",
          "[cli][controller]") {
  // The whole default path at twice its speed (c at 0.1 /s, run.max_progress_rate_per_s): the
  // joint step bound (controller.max_joint_step_rad, 0.08 rad/s) cannot translate the needle base
  // that fast. Taken at the setpoint's pace the tip fell behind, the needle bent to its stress
  // bound and the run ended 2.06 mm from the target (mean 0.77 mm, 420 steps); slowed to the
  // joints' pace (fem::JointStep::pace), measured 0.102 / 0.41 mm mean / max, final 0.056 mm, in
  // 670 steps.
  const TemporaryFolder out;
  const nlohmann::json fast =
      run_scenario(out, "simple.toml", " --set run.setpoint_speed_per_s=0.1");
  check_completed_clear_within(fast, 0.2, 0.6);
  CHECK(fast["final_target_error_mm"].get<double>() < 0.15);
  CHECK(fast["final_c"].get<double>() == 1.0);
  // It took longer than the setpoint's 10 s (400 steps) and the 0.5 s of settling.
  CHECK(fast["steps"].get<int>() > 500);
}

TEST_CASE("On the complex path the inverse controller passes the obstacles the rigid one hits",
          "[cli][controller]") {
  // complex.toml: an S bending at up to 1.4 times the needle's yield curvature, one obstacle on the
  // straight line from the entry to the end. Measured at 600 nodes: inverse 0.566 / 2.52 mm mean /
  // max, no hit (the 1500-node targets 1.3 / 3.0 mm); rigid 4.63 mm mean and 1 obstacle
  // hit (the paper's naive approach "leads straight inside an obstacle").
  const TemporaryFolder inverse_out;
  const nlohmann::json inverse = run_scenario(inverse_out, "complex.toml", " --controller inverse");
  check_completed_clear_within(inverse, 0.85, 3.0);
  // What `needlesteer run` records of the path (config/path_report.hpp).
  CHECK(inverse["path_max_curvature_per_m"].get<double>() >
        inverse["needle_yield_curvature_per_m"].get<double>());
  CHECK(inverse["path_turning_deg"].get<double>() > 30.0);

  const TemporaryFolder rigid_out;
  const nlohmann::json rigid = run_scenario(rigid_out, "complex.toml", " --controller rigid");
  CHECK(rigid["obstacle_hits"].get<int>() >= 1);
  CHECK(rigid["target_error_mean_mm"].get<double>() >
        5.0 * inverse["target_error_mean_mm"].get<double>());
}

TEST_CASE("On the S-curve limit the pursuit rows anticipate the bends the needle cannot follow",
          "[cli][controller]") {
  // The S-curve limit bends at up to 31 /m, four times the needle's yield curvature: chasing its
  // tangent, the tip falls 14 mm behind where the path turns back; aiming 25 mm ahead there, it
  // stays within 4.3 mm (measured at 600 nodes: 1.95 / 4.23 mm mean / max, pursuit off 3.23 /
  // 14.1 mm; the paper's 2.6 / 6.0 mm, validation.md section 3). The mean's bound fails pursuit
  // rows that also set the depth along the needle (2.30 mm at 600 nodes: the tip lagged t).
  const TemporaryFolder pursuit_out;
  const nlohmann::json pursuit = run_scenario(pursuit_out, "s_curve_limit.toml", "");
  check_completed_clear_within(pursuit, 2.25, 5.0);
  CHECK(largest_pursuit_weight(pursuit_out) == 1.0);  // 31 /m: four times the yield curvature

  const TemporaryFolder chase_out;
  const nlohmann::json chase =
      run_scenario(chase_out, "s_curve_limit.toml", " --set controller.pursuit_m=0");
  CHECK(chase["target_error_max_mm"].get<double>() >
        2.0 * pursuit["target_error_max_mm"].get<double>());
}
