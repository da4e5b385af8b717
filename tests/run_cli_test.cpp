// `needlesteer run --controller replay` end to end: the result files, the puncture threshold,
// replaying a trace, and bad joint files.
#include <nlohmann/json.hpp>

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "run_program.hpp"
#include "scenario_file.hpp"

using Catch::Matchers::Contains;
using Catch::Matchers::WithinAbs;
using needlesteer::testing::kTool;
using needlesteer::testing::run_program;
using needlesteer::testing::TemporaryFolder;

namespace {

const std::string kStraight =
    std::string(NEEDLESTEER_SOURCE_DIR) + "/config/scenarios/straight_insertion.toml";
// A coarse gel and a 15 mm push at 10 mm/s: 60 steps.
const std::string kFast =
    " --set gel.target_nodes=600 --set 'replay.push=[[0.0, 0.0], [1.5, 0.015]]'";

nlohmann::json run_replay(const TemporaryFolder& out, const std::string& extra = "") {
  const auto result = run_program(kTool + " run " + kStraight + kFast +
                                  " --controller replay --out " + out.path().string() + extra);
  INFO(result.err);
  REQUIRE(result.status == 0);
  std::ifstream in(out.path() / "summary.json");
  return nlohmann::json::parse(in);
}

std::vector<std::string> lines_of(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) {
    lines.push_back(line);
  }
  return lines;
}

}  // namespace

TEST_CASE("needlesteer run punctures, inserts and writes trace.csv and summary.json",
          "[cli][run]") {
  const TemporaryFolder out;
  const nlohmann::json summary = run_replay(out);
  for (const char* key :
       {"punctured", "puncture_step", "max_contact_force_N", "anchors_max", "insertion_depth_mm",
        "gel_max_displacement_mm", "needle_max_deflection_mm", "steps", "step_time_ms_median"}) {
    CAPTURE(key);
    CHECK(summary.contains(key));
  }
  CHECK(summary["punctured"] == true);
  CHECK(summary["steps"] == 60);
  CHECK(summary["anchors_max"].get<int>() >= 1);
  CHECK(summary["max_contact_force_N"].get<double>() >= 1.0);
  // 15 mm of push minus the 5 mm standoff and the few millimetres the surface indented first.
  const double depth_mm = summary["insertion_depth_mm"].get<double>();
  CHECK(depth_mm > 5.0);
  CHECK(depth_mm < 10.0);
  const std::vector<std::string> trace = lines_of(out.path() / "trace.csv");
  REQUIRE(trace.size() == 61);
  CHECK_THAT(trace[0], Contains("contact_force_N") && Contains("anchors") &&
                           Contains("fm_ms,cd_ms,cc_ms,sc_ms"));
  CHECK_THAT(trace[60], Contains("punctured"));
  // Per constraint and step, by persistent id: chi (id 0) every step, then the anchors (2, 3, ...).
  const std::vector<std::string> constraints = lines_of(out.path() / "constraints.csv");
  CHECK_THAT(constraints[0], Contains("step,id,kind,rows,force_x_N"));
  CHECK_THAT(constraints[1], Contains("1,0,chi,6,"));
  CHECK_THAT(constraints.back(), Contains(",psi,3,"));
}

TEST_CASE("needlesteer run: --set interaction.puncture_force_N moves the puncture", "[cli][run]") {
  const TemporaryFolder soft;
  const TemporaryFolder hard;
  const nlohmann::json a = run_replay(soft, " --set interaction.puncture_force_N=0.5");
  const nlohmann::json b = run_replay(hard, " --set interaction.puncture_force_N=1.2");
  REQUIRE(a["punctured"] == true);
  REQUIRE(b["punctured"] == true);
  CHECK(a["puncture_step"].get<int>() < b["puncture_step"].get<int>());
  // Within one step's force increment (about 0.09 N at 0.25 mm a step on this mesh) above p_f.
  CHECK(a["max_contact_force_N"].get<double>() >= 0.5);
  CHECK(a["max_contact_force_N"].get<double>() < 0.6);
  CHECK(b["max_contact_force_N"].get<double>() >= 1.2);
  CHECK(b["max_contact_force_N"].get<double>() < 1.3);
}

TEST_CASE("needlesteer run --joints replays the joints of a trace", "[cli][run]") {
  const TemporaryFolder first;
  const TemporaryFolder second;
  const nlohmann::json original = run_replay(first);
  const nlohmann::json replayed =
      run_replay(second, " --joints " + (first.path() / "trace.csv").string());
  // The trace starts at step 1: the replay holds its first row for the first step, then agrees.
  CHECK(replayed["steps"] == 60);
  CHECK(replayed["puncture_step"] == original["puncture_step"]);
  CHECK_THAT(replayed["insertion_depth_mm"].get<double>(),
             WithinAbs(original["insertion_depth_mm"].get<double>(), 1e-3));
}

TEST_CASE("needlesteer run names a bad joints file with exit status 2", "[cli][run]") {
  const needlesteer::testing::ScenarioFile joints("t_s,q1_rad,q2_rad\n0,0,0\n", "joints.csv");
  const auto result = run_program(kTool + " run " + kStraight + kFast +
                                  " --controller replay --joints " + joints.path().string());
  CHECK(result.status == 2);
  CHECK_THAT(result.err, Contains("joints.csv:1: missing column \"q3_rad\""));
  const needlesteer::testing::ScenarioFile bad_number(
      "t_s,q1_rad,q2_rad,q3_rad,q4_rad,q5_rad,q6_rad\n0,0,0,2,0,0,0\n0.1,0,zero,2,0,0,0\n",
      "joints.csv");
  const auto bad = run_program(kTool + " run " + kStraight + kFast +
                               " --controller replay --joints " + bad_number.path().string());
  CHECK(bad.status == 2);
  CHECK_THAT(bad.err, Contains("joints.csv:3: column 3 = \"zero\": not a finite number"));
}

TEST_CASE("needlesteer run refuses joints outside the robot's limits at load with exit status 2",
          "[cli][run]") {
  // q2 = 3 rad is past the RV-1A's 120 degrees (simple.toml); it used to fail at step 1.
  const needlesteer::testing::ScenarioFile joints(
      "t_s,q1_rad,q2_rad,q3_rad,q4_rad,q5_rad,q6_rad\n0,0,0.5,2,0,0.5,0\n1,0,3,2,0,0.5,0\n",
      "joints.csv");
  const TemporaryFolder out;
  const auto result =
      run_program(kTool + " run " + kStraight + kFast + " --controller replay --joints " +
                  joints.path().string() + " --out " + out.path().string());
  CHECK(result.status == 2);
  CHECK_THAT(result.err, Contains("joints.csv:3: column 3 (q2_rad) = 3: outside the robot's joint "
                                  "limits: allowed -1.047 <= q2_rad <= 2.094 "
                                  "(robot.joint_min_deg / joint_max_deg: -60 / 120 deg)"));
  CHECK_FALSE(std::filesystem::exists(out.path() / "trace.csv"));
  // Below a lower limit too: q3's is 60 degrees.
  const needlesteer::testing::ScenarioFile q3_low(
      "t_s,q1_rad,q2_rad,q3_rad,q4_rad,q5_rad,q6_rad\n0,0,0.5,2,0,0.5,0\n1,0,0.5,0.5,0,0.5,0\n",
      "joints.csv");
  const auto low = run_program(kTool + " run " + kStraight + kFast +
                               " --controller replay --joints " + q3_low.path().string());
  CHECK(low.status == 2);
  CHECK_THAT(low.err, Contains("joints.csv:3: column 4 (q3_rad) = 0.5: outside the robot's joint "
                               "limits: allowed 1.047 <= q3_rad <= 2.705"));
}

TEST_CASE("needlesteer run refuses joints that are not finite numbers at load", "[cli][run]") {
  for (const std::string value : {"nan", "inf", "-1e999"}) {
    const needlesteer::testing::ScenarioFile joints(
        "t_s,q1_rad,q2_rad,q3_rad,q4_rad,q5_rad,q6_rad\n0,0,0.5,2,0,0.5,0\n1,0,0.5,2,0," + value +
            ",0\n",
        "joints.csv");
    const auto result = run_program(kTool + " run " + kStraight + kFast +
                                    " --controller replay --joints " + joints.path().string());
    CHECK(result.status == 2);
    CHECK_THAT(result.err,
               Contains("joints.csv:3: column 6 = \"" + value + "\": not a finite number"));
  }
}

TEST_CASE("needlesteer run takes a joints file's header from its first non-blank line",
          "[cli][run]") {
  // Blank lines first: the header was taken for data read from column 1 only (every joint = t_s).
  const needlesteer::testing::ScenarioFile joints("\n\nt_s,q1_rad,q2_rad\n0,0,0\n", "joints.csv");
  const auto result = run_program(kTool + " run " + kStraight + kFast +
                                  " --controller replay --joints " + joints.path().string());
  CHECK(result.status == 2);
  CHECK_THAT(result.err, Contains("joints.csv:3: missing column \"q3_rad\""));
}

TEST_CASE("needlesteer run stops on a FAULT with its reason, exit status 1 and the files so far",
          "[cli][run]") {
  const TemporaryFolder out;
  // A 20 G needle buckles (0.92 N) before it can puncture at 3 N.
  const auto result =
      run_program(kTool + " run " + kStraight + kFast +
                  " --set needle.outer_radius_m=0.000454 --set needle.inner_radius_m=0.0003015"
                  " --set interaction.puncture_force_N=3 --controller replay --out " +
                  out.path().string());
  CHECK(result.status == 1);
  CHECK_THAT(result.err, Contains("FAULT at step") && Contains("the needle buckles"));
  std::ifstream in(out.path() / "summary.json");
  const nlohmann::json summary = nlohmann::json::parse(in);
  CHECK_THAT(summary["fault"].get<std::string>(), Contains("buckles"));
  CHECK(summary["punctured"] == false);
  CHECK(lines_of(out.path() / "trace.csv").size() ==
        static_cast<std::size_t>(summary["steps"].get<int>()) + 1);
}

TEST_CASE("needlesteer sweep runs once per value and tabulates the results", "[cli][sweep]") {
  const TemporaryFolder out;
  const auto result = run_program(kTool + " sweep " + kStraight + kFast +
                                  " --controller replay --param interaction.puncture_force_N"
                                  " --values 0.5,1.2 --out " +
                                  out.path().string());
  INFO(result.err);
  REQUIRE(result.status == 0);
  const std::vector<std::string> csv = lines_of(out.path() / "sweep.csv");
  REQUIRE(csv.size() == 3);
  CHECK_THAT(csv[0], Contains("interaction.puncture_force_N,completed,target_error_mean_mm"));
  CHECK_THAT(csv[1], Contains("0.5,true"));
  CHECK_THAT(csv[2], Contains("1.2,true"));
  CHECK(std::filesystem::is_regular_file(out.path() / "interaction.puncture_force_N=0.5" /
                                         "summary.json"));
  CHECK_THAT(result.out, Contains("| interaction.puncture_force_N | completed |"));
}

TEST_CASE("needlesteer run stops with a FAULT before the needle would yield", "[cli][run]") {
  const TemporaryFolder out;
  // The straight push bends the needle to about 10 MPa at puncture: a 5 MPa yield stress is
  // reached on the way, and the step that would exceed it is not committed.
  const auto result = run_program(kTool + " run " + kStraight + kFast +
                                  " --set needle.yield_stress_Pa=5e6 --controller replay --out " +
                                  out.path().string());
  CHECK(result.status == 1);
  CHECK_THAT(result.err, Contains("the needle would yield") &&
                             Contains("exceeds needle.yield_stress_Pa = 5 MPa"));
  std::ifstream in(out.path() / "summary.json");
  const nlohmann::json summary = nlohmann::json::parse(in);
  CHECK(summary["needle_max_stress_MPa"].get<double>() <= 5.0);
  CHECK(summary["needle_max_stress_MPa"].get<double>() > 1.0);
}
