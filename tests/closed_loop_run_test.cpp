// The closed loop offline: `needlesteer run --plant` lock-step against a plant that is
// not the model, on a short insertion (the first 30 % of the default path, 600-node gel): the
// seeded run reproduces to the last digit, the plant's true errors are in the summary, and the
// loop closed on the tracked tip beats the open loop on a gel 30 % softer than the model.
#include <nlohmann/json.hpp>

#include <catch2/catch.hpp>

#include <fstream>
#include <sstream>
#include <utility>

#include "csv_table.hpp"
#include "run_program.hpp"
#include "scenario_file.hpp"

using Catch::Matchers::WithinAbs;
using needlesteer::testing::CsvTable;
using needlesteer::testing::kShortRun;
using needlesteer::testing::kTool;
using needlesteer::testing::read_csv;
using needlesteer::testing::run_program;
using needlesteer::testing::TemporaryFolder;

namespace {

// A noisy, late tracker that drops readings: everything the seed decides.
const std::string kNoisyPlant =
    " --plant-set plant.tip_tracker.noise_rms_m=0.0003 --plant-set "
    "plant.tip_tracker.latency_s=0.025"
    " --plant-set plant.tip_tracker.dropout_probability=0.1 --plant-set plant.joint_noise_rad=1e-5"
    " --plant-set plant.seed=7";

std::string read_whole_file(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// trace.csv without the columns of wall-clock times (every column but *_ms), row by row.
std::vector<std::vector<std::string>> untimed_trace(const TemporaryFolder& out) {
  const CsvTable trace = read_csv(out.path() / "trace.csv");
  std::vector<std::vector<std::string>> rows;
  for (const auto& row : trace.rows) {
    std::vector<std::string> kept;
    for (std::size_t i = 0; i < row.size(); ++i) {
      const std::string& name = trace.header.at(i);
      if (name.size() < 3 || name.substr(name.size() - 3) != "_ms") {
        kept.push_back(row[i]);
      }
    }
    rows.push_back(kept);
  }
  return rows;
}

nlohmann::json run_with_plant(const TemporaryFolder& out, const std::string& arguments) {
  const auto result =
      run_program(kTool + " run" + kShortRun + arguments + " --out " + out.path().string());
  INFO(result.err);
  REQUIRE(result.status == 0);
  return nlohmann::json::parse(read_whole_file(out.path() / "summary.json"));
}

}  // namespace

TEST_CASE("needlesteer run --plant: a seeded closed-loop run reproduces to the last digit",
          "[closed_loop]") {
  const TemporaryFolder first;
  const TemporaryFolder second;
  const std::string arguments = " --set feedback.mode=tip" + kNoisyPlant;
  const nlohmann::json a = run_with_plant(first, arguments);
  const nlohmann::json b = run_with_plant(second, arguments);
  CHECK(a["plant_target_error_mean_mm"] == b["plant_target_error_mean_mm"]);
  const auto trace = untimed_trace(first);
  // 260 cycles of the short run's schedule and settling, and 39 more where the controller's pace
  // slowed it (the standoff closed before c moves on).
  CHECK(trace.size() == 299);
  CHECK(trace == untimed_trace(second));
  // 10 % of the readings lost, none refused; the model is registered to the others.
  CHECK(a["measurements_accepted"].get<int>() > 200);
  INFO(a["measurement_refusal_reason"]);
  CHECK(a["measurements_refused"].get<int>() == 0);
  // Another seed, another noise: the run differs.
  const TemporaryFolder third;
  const nlohmann::json c = run_with_plant(third, arguments + " --plant-set plant.seed=8");
  CHECK(c["plant_target_error_mean_mm"] != a["plant_target_error_mean_mm"]);
}

TEST_CASE("needlesteer run --plant-set: a matched, noiseless plant's true errors are the model's",
          "[closed_loop]") {
  const TemporaryFolder out;
  const nlohmann::json s = run_with_plant(out, " --plant-set plant.seed=3");
  // The plant is the same simulation driven by the same joints: its tip is the model's.
  CHECK(s["plant_target_error_mean_mm"].get<double>() ==
        Approx(s["target_error_mean_mm"].get<double>()).margin(1e-9));
  CHECK(s["plant_obstacle_hits"] == 0);
  CHECK(s["feedback_mode"] == "none");
}

TEST_CASE("needlesteer run --plant: closed on tip and markers, a misplaced gel is followed closer",
          "[closed_loop]") {
  // The gel 2 mm off (+x) where the model believes it: open loop the tip goes where the model's
  // path is (2.1 mm mean at this size); the markers, read before the needle touches the gel,
  // register its pose (2.000 mm), and the insertion is then nearly the matched plant's (the start
  // pose aims at the believed entry, so a little worse).
  const std::string misplaced = " --plant-set 'gel.position_m=[0.262, -0.03, 0.0]'";
  const TemporaryFolder open;
  const TemporaryFolder closed;
  const nlohmann::json o = run_with_plant(open, misplaced);
  const nlohmann::json c =
      run_with_plant(closed, misplaced + " --set feedback.mode=tip_and_markers");
  const double open_mm = o["plant_target_error_mean_mm"].get<double>();
  const double closed_mm = c["plant_target_error_mean_mm"].get<double>();
  INFO("open loop " << open_mm << " mm, closed loop " << closed_mm << " mm");
  CHECK(open_mm > 1.5);
  CHECK(closed_mm < 0.3);
  CHECK_THAT(c["gel_registered_shift_mm"].get<double>(), WithinAbs(2.0, 0.01));
  CHECK(c["plant_final_target_error_mm"].get<double>() < 0.1);
}

TEST_CASE("needlesteer run --plant: the online stiffness estimate finds the plant's gel",
          "[closed_loop]") {
  // The whole default path at 600 nodes, noiseless sensors: after the puncture the markers'
  // displacements, against the model's unpulled ones, give the gel's stiffness against the
  // model's (measured: 1.324 and 0.719).
  const auto [young_modulus_Pa, factor] = GENERATE(std::pair{26e3, 1.3}, std::pair{14e3, 0.7});
  const TemporaryFolder out;
  const auto result = run_program(
      kTool + " run --set gel.target_nodes=600 --set feedback.mode=tip_and_markers --set " +
      "feedback.stiffness_adaptation_rate=0.05 --plant-set gel.young_modulus_Pa=" +
      std::to_string(young_modulus_Pa) + " --out " + out.path().string());
  INFO(result.err);
  REQUIRE(result.status == 0);
  const nlohmann::json summary =
      nlohmann::json::parse(read_whole_file(out.path() / "summary.json"));
  CHECK_THAT(summary["gel_stiffness_estimate"].get<double>(), WithinAbs(factor, 0.05));
  CHECK(summary["plant_target_error_mean_mm"].get<double>() < 0.12);
}

TEST_CASE("needlesteer run --plant: a plant file that does not exist is refused by name",
          "[closed_loop]") {
  const TemporaryFolder out;
  const auto result =
      run_program(kTool + " run --plant /nonexistent/plant.toml --out " + out.path().string());
  CHECK(result.status != 0);
  CHECK_THAT(result.err, Catch::Matchers::Contains("/nonexistent/plant.toml"));
}
