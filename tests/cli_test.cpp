// The needlesteer program end to end: kinematics against robot-rv1a.md, start-pose, exit codes.
#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include <catch2/catch.hpp>

#include <fstream>

#include "run_program.hpp"
#include "scenario_file.hpp"

using Catch::Matchers::Contains;
using needlesteer::testing::kTool;
using needlesteer::testing::run_program;

namespace {

const std::string kSimple = std::string(NEEDLESTEER_SOURCE_DIR) + "/config/scenarios/simple.toml";

Eigen::Vector3d vec3(const nlohmann::json& j) {
  return {j[0].get<double>(), j[1].get<double>(), j[2].get<double>()};
}

Eigen::Matrix3d rotation(const nlohmann::json& rows) {
  Eigen::Matrix3d R;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) {
      R(r, c) = rows[static_cast<std::size_t>(r)][static_cast<std::size_t>(c)].get<double>();
    }
  }
  return R;
}

nlohmann::json kinematics(const std::string& arguments) {
  const auto result = run_program(kTool + " kinematics " + arguments);
  INFO(result.err);
  REQUIRE(result.status == 0);
  return nlohmann::json::parse(result.out);
}

}  // namespace

TEST_CASE("needlesteer kinematics matches the reference poses of robot-rv1a.md", "[cli][fk]") {
  // Tolerances of robot-rv1a.md's precision: 0.01 mm in position, 1e-5 in rotation.
  const auto home = kinematics(kSimple + " --q-deg 0,0,90,0,0,0");
  CHECK((vec3(home["flange"]["position_m"]) - Eigen::Vector3d(0.232, 0.0, 0.640)).norm() < 1e-5);
  Eigen::Matrix3d R_home;
  R_home << 0, 0, 1, 0, 1, 0, -1, 0, 0;
  CHECK((rotation(home["flange"]["rotation"]) - R_home).cwiseAbs().maxCoeff() < 1e-5);
  // Needle tip: 20 mm holder + 120 mm needle along the tool axis (+x of the base here).
  CHECK((vec3(home["needle_tip"]["position_m"]) - Eigen::Vector3d(0.372, 0.0, 0.640)).norm() <
        1e-9);
  CHECK(home["within_limits"] == true);

  const auto general = kinematics("--q-deg 30,20,100,-40,50,60");
  CHECK(
      (vec3(general["flange"]["position_m"]) - Eigen::Vector3d(0.26716, 0.11331, 0.47313)).norm() <
      1e-5);
  Eigen::Matrix3d R;
  R << -0.863334, 0.172623, 0.474190, 0.029051, 0.955116, -0.294805, -0.503797, -0.240739,
      -0.829598;
  CHECK((rotation(general["flange"]["rotation"]) - R).cwiseAbs().maxCoeff() < 1e-5);
}

TEST_CASE("needlesteer kinematics accepts radians and --set changes the tool", "[cli][fk]") {
  const auto home = kinematics("--q-rad 0,0,1.5707963267948966,0,0,0 --set needle.length_m=0.1");
  CHECK((vec3(home["needle_tip"]["position_m"]) - Eigen::Vector3d(0.352, 0.0, 0.640)).norm() <
        1e-9);
}

TEST_CASE("needlesteer exits with status 2 and a one-line message on bad input", "[cli][errors]") {
  const auto bad_set =
      run_program(kTool + " kinematics --q-deg 0,0,90,0,0,0 --set gel.poisson_ratio=0.5");
  CHECK(bad_set.status == 2);
  CHECK(bad_set.out.empty());
  CHECK(bad_set.err ==
        "needlesteer: error: command line --set gel.poisson_ratio=0.5: gel.poisson_ratio = 0.5: "
        "out of range: allowed 0 <= value < 0.5 (linear tetrahedra need nu < 0.5, see "
        "docs/configuration.md)\n");

  const auto missing_q = run_program(kTool + " kinematics");
  CHECK(missing_q.status == 2);
  CHECK_THAT(missing_q.err, Contains("--q-deg a,b,c,d,e,f or --q-rad"));

  const auto five_joints = run_program(kTool + " kinematics --q-deg 0,0,90,0,0");
  CHECK(five_joints.status == 2);

  const auto no_file = run_program(kTool + " start-pose does-not-exist.toml");
  CHECK(no_file.status == 2);
  CHECK(no_file.err ==
        "needlesteer: error: does-not-exist.toml: cannot open scenario file (no such file)\n");

  const auto unknown = run_program(kTool + " fly");
  CHECK(unknown.status == 2);
}

TEST_CASE("needlesteer start-pose places the tip in front of the entry point", "[cli][start]") {
  const auto result = run_program(kTool + " start-pose --json");
  INFO(result.err);
  REQUIRE(result.status == 0);
  const auto out = nlohmann::json::parse(result.out);
  const Eigen::Vector3d entry = vec3(out["entry_point_W_m"]);
  const Eigen::Vector3d tangent = vec3(out["path_tangent_W"]);
  const Eigen::Vector3d tip = vec3(out["needle_tip"]["position_m"]);  // base frame = world here
  CHECK((tip - (entry - 0.005 * tangent)).norm() < 1e-6);
  CHECK(rotation(out["needle_tip"]["rotation"]).col(2).dot(tangent) > std::cos(1e-6));

  const auto text = run_program(kTool + " start-pose --log-level info");
  CHECK(text.status == 0);
  CHECK_THAT(text.out, Contains("joints (deg)"));
  CHECK_THAT(text.err, Contains("scenario: built-in default scenario"));
}

TEST_CASE("needlesteer equilibrium reproduces the elastica at alpha = 2", "[cli][equilibrium]") {
  const needlesteer::testing::TemporaryFolder dir;
  const auto result = run_program(kTool + " equilibrium " + std::string(NEEDLESTEER_SOURCE_DIR) +
                                  "/config/scenarios/cantilever.toml --set load.alpha=2 --out " +
                                  dir.path().string());
  INFO(result.err);
  REQUIRE(result.status == 0);
  std::ifstream in(dir.path() / "summary.json");
  const auto summary = nlohmann::json::parse(in);
  // validation.md section 1: w/L 0.49346, u/L 0.16064; the tolerance 0.5 %.
  CHECK(summary["needle"]["tip_deflection_over_L"].get<double>() == Approx(0.49346).epsilon(0.005));
  CHECK(summary["needle"]["tip_shortening_over_L"].get<double>() == Approx(0.16064).epsilon(0.005));
  CHECK(summary["needle"]["converged"] == true);
  CHECK_FALSE(summary.contains("gel"));
}

TEST_CASE("needlesteer equilibrium loads a gel meshed by gmsh and writes VTK",
          "[cli][equilibrium]") {
  const needlesteer::testing::TemporaryFolder dir;
  const std::string msh = (dir.path() / "gel.msh").string();
  const auto gmsh = run_program("gmsh " + std::string(NEEDLESTEER_SOURCE_DIR) +
                                "/tests/data/gel_box.geo -3 -format msh41 -v 0 -o " + msh);
  REQUIRE(gmsh.status == 0);
  // A 1 N downward load spread over the top face (z = 0.02 m) of the 40 x 30 x 20 mm block.
  const auto result = run_program(
      kTool + " equilibrium --set gel.mesh_file='\"" + msh + "\"' --set equilibrium.bodies=gel " +
      "--set 'trajectory.points_m=[[0.02, 0.015, 0.02], [0.02, 0.015, 0.005]]' --set "
      "obstacles=[] " +
      "--set 'load.points=[{on=\"gel_region\", min_m=[-1, -1, 0.0199], max_m=[1, 1, 1], " +
      "force_N=[0, 0, -1]}]' --vtk --out " + dir.path().string());
  INFO(result.err);
  REQUIRE(result.status == 0);
  std::ifstream in(dir.path() / "summary.json");
  const auto summary = nlohmann::json::parse(in);
  CHECK(summary["gel"]["converged"] == true);
  // Order of magnitude of a column: F h / (E A) = 1 * 0.02 / (20e3 * 1.2e-3) = 0.83 mm. The
  // load is shared equally by the top nodes, so edge nodes carry more than their area and the
  // maximum (at an edge) is larger: 1.5 mm on this mesh. A factor-of-two window around 1 mm.
  const double max_u = summary["gel"]["max_displacement_m"].get<double>();
  CHECK(max_u > 0.5e-3);
  CHECK(max_u < 3e-3);
  CHECK(std::filesystem::file_size(dir.path() / "gel.vtu") > 1000);
}

TEST_CASE("needlesteer equilibrium names a bad load with exit status 2", "[cli][equilibrium]") {
  const needlesteer::testing::TemporaryFolder dir;
  const auto result = run_program(kTool +
                                  " equilibrium --set 'load.points=[{on=\"gel_node\", node=99999, "
                                  "force_N=[0,0,1]}]' --set equilibrium.bodies=gel --out " +
                                  dir.path().string());
  CHECK(result.status == 2);
  CHECK_THAT(result.err, Contains("load.points[0].node = 99999: out of range"));
}
