// The offline layer's API as its callers use it (offline/run_spec.hpp, offline/sweep.hpp): a run
// named by files and overrides loads into the request the commands and the Python module run, and
// a sweep runs its values in order into DIR/KEY=VALUE/ with a table of their summaries.
#include <nlohmann/json.hpp>

#include <catch2/catch.hpp>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "config/config_error.hpp"
#include "offline/run_spec.hpp"
#include "offline/sweep.hpp"
#include "scenario_file.hpp"

using needlesteer::config::ConfigError;
using needlesteer::runtime::Controller;
using needlesteer::testing::TemporaryFolder;
namespace offline = needlesteer::offline;

namespace {

// A coarse gel in the deterministic sync mode: a session in well under a second.
const std::vector<std::string> kCoarse{"gel.target_nodes=300", "compliance.mode=\"sync\""};

std::string read(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// A sweep of key over values on the coarse gel, max_steps steps a run, into out_dir.
offline::SweepRequest coarse_sweep(const std::string& key, const std::vector<std::string>& values,
                                   const std::filesystem::path& out_dir, int max_steps) {
  offline::SweepRequest request;
  request.run.scenario = {std::nullopt, kCoarse};
  request.key = key;
  request.values = values;
  request.out_dir = out_dir;
  request.max_steps = max_steps;
  return request;
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> result;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    result.push_back(line);
  }
  return result;
}

}  // namespace

TEST_CASE("controller_named: runtime's names of the controllers, another refused naming it") {
  for (const Controller controller : {Controller::inverse, Controller::rigid, Controller::replay}) {
    CHECK(offline::controller_named(needlesteer::runtime::controller_name(controller)) ==
          controller);
  }
  CHECK_THROWS_MATCHES(
      offline::controller_named("pid"), ConfigError,
      Catch::Matchers::Message("controller \"pid\": allowed inverse, rigid or replay"));
}

TEST_CASE("load_request: the replay's motion from its file, else the scenario's push") {
  const TemporaryFolder folder;
  offline::RunSpec spec{{std::nullopt, kCoarse}, Controller::replay, "", std::nullopt};
  const auto middle = spec.scenario.load().robot.chain.limits().middle();
  const std::filesystem::path joints = folder.path() / "joints.csv";
  {
    std::ofstream out(joints);
    out << "t_s,q1_rad,q2_rad,q3_rad,q4_rad,q5_rad,q6_rad\n";
    for (const double t_s : {0.0, 2.5}) {
      out << t_s;
      for (int i = 0; i < 6; ++i) {
        out << ',' << middle(i);
      }
      out << '\n';
    }
  }

  const offline::RunRequest push = offline::load_request(spec);
  CHECK_FALSE(push.joints.has_value());  // run_insertion drives the scenario's straight push
  CHECK(push.scenario.gel.target_nodes == 300);
  CHECK_FALSE(push.plant.has_value());

  spec.joints_file = joints.string();
  const offline::RunRequest replay = offline::load_request(spec);
  REQUIRE(replay.joints.has_value());
  CHECK(replay.joints->size() == 2);
  CHECK(replay.joints->duration_s() == 2.5);
  CHECK(replay.controller == Controller::replay);

  spec.controller = Controller::inverse;  // a joints file is the replay's alone
  CHECK_FALSE(offline::load_request(spec).joints.has_value());

  spec.controller = Controller::replay;
  spec.joints_file = (folder.path() / "absent.csv").string();
  CHECK_THROWS_AS(offline::load_request(spec), ConfigError);
}

TEST_CASE("load_request: a plant's overrides go over the scenario's, which stays the model") {
  offline::RunSpec spec{{std::nullopt, kCoarse}, Controller::inverse, "", std::nullopt};
  spec.plant = offline::PlantSource{std::nullopt, {"gel.young_modulus_Pa=14e3"}};
  const offline::RunRequest request = offline::load_request(spec);
  REQUIRE(request.plant.has_value());
  CHECK(request.plant->gel.young_modulus_Pa == 14e3);
  CHECK(request.plant->gel.target_nodes == 300);  // the controller's overrides, under the plant's
  CHECK(request.scenario.gel.young_modulus_Pa != 14e3);
}

TEST_CASE("run_sweep: one run per value in order, in DIR/KEY=VALUE/, and the table of them") {
  const TemporaryFolder folder;
  offline::SweepRequest request =
      coarse_sweep("controller.dq_rad", {"1e-4", "2e-4"}, folder.path() / "sweep", 3);
  int steps = 0;
  request.on_step = [&steps](const offline::StepRecord& /*record*/) { ++steps; };
  std::vector<std::string> ran;
  request.on_run = [&ran](const std::string& value, const offline::RunResult& result) {
    CHECK(result.fault.empty());
    CHECK(result.summary["steps"] == 3);
    ran.push_back(value);
  };
  offline::run_sweep(request);

  CHECK(ran == request.values);
  CHECK(steps == 6);
  const std::vector<std::string> table = lines(read(request.out_dir / "sweep.csv"));
  REQUIRE(table.size() == 3);
  CHECK(table[0].rfind("controller.dq_rad,completed,target_error_mean_mm,", 0) == 0);
  for (std::size_t i = 0; i < 2; ++i) {
    const std::filesystem::path run = request.out_dir / ("controller.dq_rad=" + ran[i]);
    const nlohmann::json summary = nlohmann::json::parse(read(run / "summary.json"));
    CHECK(summary["steps"] == 3);
    CHECK(lines(read(run / "trace.csv")).size() == 4);  // the header and a row a step
    CHECK(table[i + 1].rfind(ran[i] + ",true,", 0) == 0);
  }
  CHECK(lines(read(request.out_dir / "sweep.md")).size() == 4);  // header, rule, a row a value
}

TEST_CASE("run_sweep: a value the key cannot take stops it there, the runs before it kept") {
  const TemporaryFolder folder;
  CHECK_THROWS_AS(offline::run_sweep(
                      coarse_sweep("gel.young_modulus_Pa", {"14e3", "\"soft\""}, folder.path(), 1)),
                  ConfigError);
  CHECK(std::filesystem::exists(folder.path() / "gel.young_modulus_Pa=14e3" / "summary.json"));
  CHECK_FALSE(std::filesystem::exists(folder.path() / "sweep.csv"));
}
