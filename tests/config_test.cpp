// Scenario loading: the shipped scenario, the built-in default, --set overrides and the one-line
// messages for bad input (file:line, key, value, what is allowed).
#include <fstream>
#include <sstream>

#include <catch2/catch.hpp>

#include "config/config_error.hpp"
#include "config/path_report.hpp"
#include "config/path_spline.hpp"
#include "config/ros_name.hpp"
#include "config/scenario_geometry.hpp"
#include "config/scenario_loader.hpp"
#include "config/start_pose.hpp"
#include "scenario_file.hpp"

using Catch::Matchers::Contains;
using Catch::Matchers::StartsWith;
using Catch::Matchers::WithinAbs;
namespace config = needlesteer::config;
using needlesteer::config::ConfigError;
using needlesteer::config::load_scenario;
using needlesteer::config::Scenario;
using needlesteer::testing::ScenarioFile;

namespace {

const std::filesystem::path kSimple =
    std::filesystem::path(NEEDLESTEER_SOURCE_DIR) / "config/scenarios/simple.toml";

// The message of the ConfigError that loading text (plus overrides) throws; fails if none.
std::string load_error(std::string_view text, const std::vector<std::string>& overrides = {}) {
  const ScenarioFile file(text);
  try {
    load_scenario(file.path(), overrides);
  } catch (const ConfigError& error) {
    const std::string message = error.what();
    INFO(message);
    CHECK(message.find('\n') == std::string::npos);  // one line
    // Messages name the file; strip its folder so the tests can match on a stable name.
    std::string relative = message;
    const std::string prefix = file.path().string();
    if (relative.rfind(prefix, 0) == 0) {
      relative = "scenario.toml" + relative.substr(prefix.size());
    }
    return relative;
  }
  FAIL("no ConfigError for:\n" << text);
  return {};
}

std::string override_error(const std::vector<std::string>& overrides) {
  try {
    load_scenario(std::nullopt, overrides);
  } catch (const ConfigError& error) {
    return error.what();
  }
  FAIL("no ConfigError");
  return {};
}

}  // namespace

TEST_CASE("The shipped simple scenario loads with its documented values", "[config]") {
  const Scenario scenario = load_scenario(kSimple);
  CHECK(scenario.gel.target_nodes == 1500);
  CHECK(scenario.gel.young_modulus_Pa == 20e3);
  CHECK(scenario.gel.poisson_ratio == 0.45);
  CHECK(scenario.gel.is_box());
  CHECK(scenario.gel.fixed.size() == 1);
  CHECK(scenario.needle.young_modulus_Pa == 200e9);
  CHECK(scenario.needle.elements == 24);
  CHECK(scenario.interaction.puncture_force_N == 1.0);
  CHECK(scenario.interaction.anchor_spacing_m == 0.01);
  CHECK(scenario.controller.dq_rad == 0.01);
  CHECK(scenario.controller.blend_depth_m == 0.02);
  CHECK(scenario.compliance.mode == needlesteer::config::ComplianceMode::sync);
  CHECK(scenario.trajectory.points_G_m.size() == 6);
  CHECK(scenario.obstacles.size() == 1);
  CHECK(scenario.run.rate_Hz == 40.0);
  CHECK(scenario.robot.start_q_hint_rad[1] == Approx(30.0 * M_PI / 180.0));
}

TEST_CASE("The scenario's robot is the RV-1A model of robot-rv1a.md", "[config][robot]") {
  const Scenario scenario = load_scenario(std::nullopt);
  const auto rv1a = needlesteer::robot::SerialChain::rv1a();
  for (std::size_t i = 0; i < 6; ++i) {
    const auto& a = scenario.robot.chain.links()[i];
    const auto& b = rv1a.links()[i];
    CHECK(a.d_m == Approx(b.d_m).margin(1e-15));
    CHECK(a.a_m == Approx(b.a_m).margin(1e-15));
    CHECK(a.alpha_rad == Approx(b.alpha_rad).margin(1e-15));
    CHECK(a.theta_offset_rad == Approx(b.theta_offset_rad).margin(1e-15));
  }
  CHECK(scenario.robot.chain.limits().lower_rad.isApprox(rv1a.limits().lower_rad, 1e-15));
  CHECK(scenario.robot.chain.limits().upper_rad.isApprox(rv1a.limits().upper_rad, 1e-15));
}

TEST_CASE("The built-in default is the shipped simple.toml", "[config]") {
  std::ifstream in(kSimple);
  std::stringstream text;
  text << in.rdbuf();
  CHECK(text.str() == needlesteer::config::default_scenario_text());
}

TEST_CASE("The default start pose puts the tip in front of the entry, along the path",
          "[config][start]") {
  const Scenario scenario = load_scenario(std::nullopt);
  const auto start = needlesteer::config::plan_start_pose(scenario);
  REQUIRE(start.ik.converged);
  // Entry: the top face (z = 0.10 in G) above the first point; G sits at (0.26, -0.03, 0) in W.
  CHECK((start.p_WEntry - Eigen::Vector3d(0.30, 0.0, 0.10)).norm() < 1e-12);
  const Eigen::Vector3d p_WTip = scenario.robot.X_WR * start.X_RTip.translation();
  CHECK((p_WTip - (start.p_WEntry - 0.005 * start.u_WPath)).norm() < 1e-6);
  const Eigen::Vector3d z_WTip = scenario.robot.X_WR.linear() * start.X_RTip.linear().col(2);
  CHECK(z_WTip.dot(start.u_WPath) > std::cos(1e-6));
  CHECK(scenario.robot.chain.limits().contains(start.ik.q_rad));
}

TEST_CASE("A misspelt key is rejected with the allowed keys and a suggestion", "[config][errors]") {
  const std::string message = load_error("[gel]\nyoung_modulus = 30e3\n");
  CHECK_THAT(message, StartsWith("scenario.toml:2: unknown key gel.young_modulus (did you mean "
                                 "young_modulus_Pa?); allowed keys in [gel]: mesh_file, size_m,"));
}

TEST_CASE("An unknown section is rejected", "[config][errors]") {
  CHECK_THAT(load_error("[gell]\ntarget_nodes = 10\n"),
             StartsWith("scenario.toml:1: unknown key gell (did you mean gel?); allowed keys at "
                        "the top level: gel, needle, robot,"));
}

TEST_CASE("Out-of-range material values name file, line, key, value and range",
          "[config][errors]") {
  CHECK(load_error("[gel]\nyoung_modulus_Pa = 0\n") ==
        "scenario.toml:2: gel.young_modulus_Pa = 0: out of range: allowed > 0");
  CHECK(load_error("\n[needle]\nyoung_modulus_Pa = -2e9\n") ==
        "scenario.toml:3: needle.young_modulus_Pa = -2e+09: out of range: allowed > 0");
  CHECK_THAT(load_error("[gel]\npoisson_ratio = 0.5\n"),
             StartsWith("scenario.toml:2: gel.poisson_ratio = 0.5: out of range: allowed 0 <= "
                        "value < 0.5 (linear tetrahedra"));
  CHECK_THAT(load_error("[gel]\ntarget_nodes = \"many\"\n"),
             StartsWith("scenario.toml:2: gel.target_nodes = \"many\": expected an integer"));
  CHECK(load_error("[feedback]\nstiffness_adaptation_rate = 0.5\n") ==
        "scenario.toml:2: feedback.stiffness_adaptation_rate = 0.5: out of range: allowed 0 <= "
        "value <= 0.2");
}

TEST_CASE("Cross-field checks name the offending key", "[config][errors]") {
  CHECK(load_error("[needle]\ninner_radius_m = 0.001\n") ==
        "scenario.toml:2: needle.inner_radius_m = 0.001: must be < needle.outer_radius_m = "
        "0.000635 (0 for a solid needle)");
  CHECK(load_error("[[obstacles]]\ncenter_m = [0.046, 0.03, 0.05]\nradius_m = 0.004\n") ==
        "scenario.toml:3: obstacles[0].radius_m = 0.004: a needle on the path touches this "
        "obstacle: the path comes within 0.001171 m of the centre, allowed more than radius_m + "
        "needle.outer_radius_m");
  // 4.5 mm from the path: clear of a 4 mm obstacle's centre line, but 18 G's wall touches it.
  CHECK_THAT(load_error("[[obstacles]]\ncenter_m = [0.0455, 0.03, 0.05]\nradius_m = 0.0040\n"),
             StartsWith("scenario.toml:3: obstacles[0].radius_m = 0.004: a needle on the path "
                        "touches this obstacle"));
  CHECK_THAT(load_error("[[obstacles]]\ncenter_m = [0.01, 0.01, 0.01]\n"),
             StartsWith("scenario.toml:1: missing key obstacles[0].radius_m"));
  CHECK_THAT(
      load_error("[compliance]\nmode = \"fast\"\n"),
      StartsWith("scenario.toml:2: compliance.mode = \"fast\": allowed values: sync, async"));
}

TEST_CASE("A trajectory point outside the gel is rejected", "[config][errors]") {
  const std::string message =
      load_error("[trajectory]\npoints_m = [\n  [0.04, 0.03, 0.10],\n  [0.04, 0.03, -0.01],\n]\n");
  CHECK(message ==
        "scenario.toml:4: trajectory.points_m[1] = [0.04, 0.03, -0.01]: outside the gel: allowed "
        "[0, gel.size_m] on every axis");
}

TEST_CASE("A trajectory shorter than an insertion is rejected", "[config][errors]") {
  CHECK(load_error("[trajectory]\npoints_m = [[0.04, 0.03, 0.1], [0.04, 0.03, 0.099]]\n") ==
        "scenario.toml:2: trajectory.points_m = [[0.04, 0.03, 0.1], [0.04, 0.03, 0.099]]: the path "
        "is 1 mm long: at least 5 mm is an insertion");
  CHECK_THAT(load_error("[trajectory]\npoints_m = [[0.04, 0.03, 0.1], [0.04, 0.03, 0.099998]]\n"),
             Contains("the path is 0.002 mm long: at least 5 mm is an insertion"));
}

TEST_CASE("The daemon's DDS file must exist, its robot namespace be a ROS 2 name",
          "[config][errors]") {
  CHECK_THAT(load_error("[daemon]\ndds_config = \"missing.xml\"\n"),
             Contains("daemon.dds_config = \"missing.xml\": no such file: "));
  CHECK_THAT(load_error("[daemon]\nrobot_namespace = \"arm-2\"\n"),
             Contains("daemon.robot_namespace = \"arm-2\": \"arm-2\": allowed: segments of a "
                      "letter then letters, digits or '_', separated by '/'"));
}

TEST_CASE("[ros2]: the standard endpoints' defaults serve a ros2_control cell as it is",
          "[config][ros2]") {
  const Scenario scenario = load_scenario(std::nullopt);
  CHECK(scenario.ros2.enabled);
  CHECK(scenario.ros2.joint_names[0] == "joint_1");
  CHECK(scenario.ros2.joint_names[5] == "joint_6");
  CHECK(scenario.ros2.command_interface == config::CommandInterface::forward_position);
  CHECK(scenario.ros2.topics.joint_states == "joint_states");
  CHECK(scenario.ros2.topics.forward_position_commands == "forward_position_controller/commands");
  CHECK(scenario.ros2.frames.world == "world");
  const Scenario off =
      load_scenario(std::nullopt, {"ros2.topics.joint_states=\"\"", "ros2.command_interface=none",
                                   "ros2.topics.forward_position_commands=\"\""});
  CHECK(off.ros2.topics.joint_states.empty());  // "": that endpoint is off
  CHECK(off.ros2.command_interface == config::CommandInterface::none);
}

TEST_CASE("[ros2]: joint names, topic names and frame ids are checked, naming the key",
          "[config][ros2][errors]") {
  CHECK_THAT(
      override_error({"ros2.joint_names=[\"a\", \"b\"]"}),
      Contains(
          "ros2.joint_names = [\"a\", \"b\"]: expected an array of 6 strings in double quotes"));
  CHECK_THAT(override_error({"ros2.joint_names=[\"a\", \"b\", \"c\", \"d\", \"e\", \"a\"]"}),
             Contains("ros2.joint_names[5] = \"a\": named twice: each joint needs its own name"));
  CHECK_THAT(override_error({"ros2.topics.joint_states=\"2d/joints\""}),
             Contains("ros2.topics.joint_states = \"2d/joints\": allowed: '/', '~/' or nothing, "
                      "then tokens of letters, digits and '_' (not starting with a digit) "
                      "separated by '/'"));
  CHECK_THAT(override_error({"ros2.topics.tip_pose=\"joint_states\""}),
             Contains("ros2.topics.tip_pose = \"joint_states\": the topic of "
                      "ros2.topics.joint_states too: one topic a key"));
  CHECK_THAT(override_error(
                 {"ros2.command_interface=joint_trajectory", "ros2.topics.joint_trajectory=\"\""}),
             Contains("ros2.command_interface = \"joint_trajectory\": its topic, "
                      "ros2.topics.joint_trajectory, is \"\"; name it, or choose \"none\""));
  CHECK_THAT(override_error({"ros2.command_interface=velocity"}),
             Contains("ros2.command_interface = \"velocity\""));
  CHECK_THAT(override_error({"ros2.frames.world=\"/world\""}),
             Contains("ros2.frames.world = \"/world\": starts with '/', which tf2 refuses"));
  CHECK_THAT(override_error({"ros2.frames.gel=\"world\""}),
             Contains("ros2.frames.gel = \"world\": the frame id of ros2.frames.world too: each "
                      "frame needs its own"));
}

TEST_CASE("ROS 2 topic names: absolute, relative or private, tokens not starting with a digit",
          "[config][ros2]") {
  for (const char* good : {"joint_states", "/tf", "~/markers", "a/b_c/d2", "_hidden"}) {
    CHECK(config::ros_topic_error(good).empty());
  }
  for (const char* bad :
       {"", "/", "~", "~/", "a//b", "a/", "2a", "a/2b", "a b", "a-b", "a__b", "~a", "a/~/b"}) {
    INFO(bad);
    CHECK_FALSE(config::ros_topic_error(bad).empty());
  }
  CHECK(config::ros_frame_error("needle_tip").empty());
  CHECK_FALSE(config::ros_frame_error("").empty());
  CHECK_FALSE(config::ros_frame_error("a frame").empty());
}

TEST_CASE("The compliance worker's real-time priority must be below the control thread's",
          "[config][errors]") {
  CHECK(load_scenario(std::nullopt,
                      {"daemon.realtime_priority=80", "daemon.worker_realtime_priority=10"})
            .daemon.worker_realtime_priority == 10);
  CHECK(load_scenario(std::nullopt).daemon.worker_realtime_priority == 0);  // ordinary
  CHECK_THAT(load_error("[daemon]\nrealtime_priority = 80\nworker_realtime_priority = 80\n"),
             Contains("daemon.worker_realtime_priority = 80: the compliance worker must be "
                      "below the control thread's daemon.realtime_priority = 80 (allowed: 0, or "
                      "1 to 79)"));
  CHECK_THAT(override_error({"daemon.worker_realtime_priority=10"}),
             Contains("daemon.worker_realtime_priority = 10: the compliance worker must be "
                      "below the control thread's daemon.realtime_priority = 0 (allowed: 0)"));
}

TEST_CASE("The DDS domain is taken from the variable a scenario names when it is set",
          "[config][dds]") {
  const std::vector<std::string> ros = {"daemon.dds_domain=4",
                                        "daemon.dds_domain_variable=\"NEEDLESTEER_TEST_DOMAIN\""};
  unsetenv("NEEDLESTEER_TEST_DOMAIN");
  CHECK(load_scenario(std::nullopt, ros).daemon.dds_domain == 4);  // unset: dds_domain
  setenv("NEEDLESTEER_TEST_DOMAIN", "23", 1);
  CHECK(load_scenario(std::nullopt, ros).daemon.dds_domain == 23);
  CHECK(load_scenario(std::nullopt, {"daemon.dds_domain=4"}).daemon.dds_domain == 4);
  for (const char* bad : {"233", "-1", "07", "x", ""}) {
    setenv("NEEDLESTEER_TEST_DOMAIN", bad, 1);
    CHECK_THAT(override_error(ros),
               Contains(std::string("daemon.dds_domain_variable = \"NEEDLESTEER_TEST_DOMAIN\": "
                                    "NEEDLESTEER_TEST_DOMAIN = \"") +
                        bad + "\" in the environment, allowed a domain id in [0, 232]"));
  }
  unsetenv("NEEDLESTEER_TEST_DOMAIN");
  CHECK_THAT(override_error({"daemon.dds_domain_variable=\"ROS DOMAIN\""}),
             Contains("not an environment variable's name"));
  CHECK_THAT(override_error({"daemon.dds_interface=\"eth0:1\""}),
             Contains("daemon.dds_interface = \"eth0:1\": \"eth0:1\": a network interface's name "
                      "has no '/', ':' or white space"));
  CHECK(load_scenario(std::nullopt).daemon.dds_interface == "lo");
  const std::string ros2_xml = std::string(NEEDLESTEER_SOURCE_DIR) + "/config/dds/ros2.xml";
  CHECK_THAT(
      override_error({"daemon.dds_config=\"" + ros2_xml + "\"", "daemon.dds_interface=\"\""}),
      Contains("daemon.dds_interface = \"\": " + ros2_xml +
               " names the interface ${NEEDLESTEER_DDS_INTERFACE}: give it here"));
}

TEST_CASE("An unreachable start pose is rejected", "[config][errors]") {
  // The loader takes the scenario (it solves no inverse kinematics); setting up the insertion
  // refuses it, located where the path came from.
  const Scenario far = load_scenario(std::nullopt, {"gel.position_m=[1.2, 0.0, 0.0]"});
  std::string message;
  try {
    needlesteer::config::require_reachable_start(far);
  } catch (const ConfigError& error) {
    message = error.what();
  }
  CHECK_THAT(message, StartsWith("built-in default scenario (config/scenarios/simple.toml):"));
  CHECK_THAT(message, Contains("start pose (needle tip at [1.24, 0.03, 0.105] m in the robot base "
                               "frame"));
  CHECK_THAT(message, Contains("is not reachable within the joint limits"));
  CHECK_THAT(message, Contains("move the gel (gel.position_m)"));
}

TEST_CASE("TOML syntax errors give file, line and column", "[config][errors]") {
  CHECK_THAT(load_error("[gel]\ntarget_nodes = = 3\n"),
             StartsWith("scenario.toml:2:16: TOML syntax error:"));
}

TEST_CASE("A missing scenario file is reported", "[config][errors]") {
  CHECK_THROWS_WITH(load_scenario(std::filesystem::path("no/such/file.toml")),
                    "no/such/file.toml: cannot open scenario file (no such file)");
}

TEST_CASE("Command-line overrides reach any key and are validated like the file", "[config][set]") {
  const Scenario scenario =
      load_scenario(kSimple, {"gel.young_modulus_Pa=30e3", "compliance.mode=async",
                              "interaction.puncture_force_N = 2.5", "gel.target_nodes=600",
                              "run.setpoint_schedule=[[0, 0], [10, 0.5], [20, 1]]"});
  CHECK(scenario.gel.young_modulus_Pa == 30e3);
  CHECK(scenario.compliance.mode == needlesteer::config::ComplianceMode::async);
  CHECK(scenario.interaction.puncture_force_N == 2.5);
  CHECK(scenario.gel.target_nodes == 600);
  REQUIRE(scenario.run.setpoint_schedule.size() == 3);
  CHECK(scenario.run.setpoint_schedule[1].value == 0.5);

  CHECK(override_error({"gel.young_modulus_Pa=-1"}) ==
        "command line --set gel.young_modulus_Pa=-1: gel.young_modulus_Pa = -1: out of range: "
        "allowed > 0");
  CHECK_THAT(override_error({"gel.poisson_ratio=0.7"}),
             StartsWith("command line --set gel.poisson_ratio=0.7: gel.poisson_ratio = 0.7: out "
                        "of range: allowed 0 <= value < 0.5"));
  CHECK_THAT(override_error({"controller.dq=0.1"}),
             StartsWith("command line --set controller.dq=0.1: unknown key controller.dq (did you "
                        "mean dq_rad?)"));
  CHECK_THAT(override_error({"gel.young_modulus_Pa"}),
             StartsWith("command line --set gel.young_modulus_Pa: expected section.key=value"));
  CHECK_THAT(override_error({"run.setpoint_schedule=[[0, 0], [0, 1]]"}),
             StartsWith("command line --set run.setpoint_schedule=[[0, 0], [0, 1]]: "
                        "run.setpoint_schedule[1] = [0, 1]: times t_s must be >= 0 and "
                        "increasing"));
}

TEST_CASE("Overrides apply on top of the file, in order", "[config][set]") {
  const ScenarioFile file("[gel]\nyoung_modulus_Pa = 50e3\n");
  CHECK(load_scenario(file.path()).gel.young_modulus_Pa == 50e3);
  CHECK(load_scenario(file.path(), {"gel.young_modulus_Pa=60e3", "gel.young_modulus_Pa=70e3"})
            .gel.young_modulus_Pa == 70e3);
}

TEST_CASE("A mesh file is resolved from the scenario's folder and must exist", "[config]") {
  CHECK_THAT(load_error("[gel]\nmesh_file = \"gel.msh\"\n"),
             Contains("gel.mesh_file = \"gel.msh\": no such file: "));
}

TEST_CASE("Every shipped scenario loads, with its start pose reached", "[config][scenarios]") {
  int count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(
           std::filesystem::path(NEEDLESTEER_SOURCE_DIR) / "config/scenarios")) {
    if (entry.path().extension() != ".toml") {
      continue;
    }
    CAPTURE(entry.path().filename().string());
    const Scenario scenario = load_scenario(entry.path());
    CHECK(needlesteer::config::require_reachable_start(scenario).ik.converged);
    ++count;
  }
  CHECK(count >= 4);  // simple, cantilever, straight_insertion, complex
}

TEST_CASE("The path is the spline through its waypoints: smooth, through them, near-uniform",
          "[config]") {
  const config::Scenario scenario = config::load_scenario(std::nullopt, {});
  const std::vector<Eigen::Vector3d>& waypoints = scenario.trajectory.points_G_m;
  const std::vector<Eigen::Vector3d>& samples = scenario.trajectory.path_G_m;
  REQUIRE(samples.size() > 50);
  CHECK((samples.front() - waypoints.front()).norm() == 0.0);
  CHECK((samples.back() - waypoints.back()).norm() == 0.0);
  // Every waypoint lies on the sampled polyline, to its chord error (h^2 kappa / 8 < 1 um).
  for (const Eigen::Vector3d& w : waypoints) {
    double distance = 1.0;
    for (std::size_t i = 1; i < samples.size(); ++i) {
      distance = std::min(distance, config::distance_to_segment(w, samples[i - 1], samples[i]));
    }
    CHECK(distance < 1e-6);
  }
  // Near-uniform spacing, and the tangent turns by well under a degree per sample where the
  // waypoints' polyline turns by up to 5 degrees at once.
  for (std::size_t i = 2; i < samples.size(); ++i) {
    const Eigen::Vector3d a = samples[i - 1] - samples[i - 2];
    const Eigen::Vector3d b = samples[i] - samples[i - 1];
    CHECK(b.norm() < 1.1 * config::kPathSampleSpacing_m);
    CHECK(b.norm() > 0.8 * config::kPathSampleSpacing_m);
    CHECK(std::atan2(a.cross(b).norm(), a.dot(b)) < 0.5 * M_PI / 180.0);
  }
  // Two waypoints: their straight segment.
  const std::vector<Eigen::Vector3d> line = config::sample_path_spline(
      {Eigen::Vector3d::Zero(), Eigen::Vector3d(0.0, 0.0, -0.0105)}, config::kPathSampleSpacing_m);
  REQUIRE(line.size() == 12);
  CHECK_THAT(line[5].z(), WithinAbs(-0.0105 * 5.0 / 11.0, 1e-15));
  CHECK(line[5].head<2>().norm() < 1e-15);
  CHECK_THROWS_AS(config::sample_path_spline({Eigen::Vector3d::Zero()}, 1e-3),
                  std::invalid_argument);
}

TEST_CASE("A path whose spline leaves the gel is refused with its key", "[config][errors]") {
  // A sharp turn right under the top face: the spline overshoots above it.
  CHECK_THAT(load_error("[trajectory]\npoints_m = [[0.04, 0.03, 0.1], [0.07, 0.03, 0.099], "
                        "[0.07, 0.03, 0.05]]\n"),
             Contains("trajectory.points_m") && Contains("the smooth path through these points "
                                                         "leaves the gel"));
}

TEST_CASE("Path report: the path's shape and the obstacles' clearances from the needle's wall",
          "[config]") {
  // A straight path 8 mm beside a 4 mm obstacle: 8 - 4 - 0.635 mm from an 18 G needle's wall, on
  // the path and straight to its end alike.
  const Scenario scenario = load_scenario(
      std::nullopt, {"trajectory.points_m=[[0.04, 0.03, 0.1], [0.04, 0.03, 0.03]]",
                     "obstacles=[{center_m = [0.048, 0.03, 0.05], radius_m = 0.004}]"});
  const config::PathReport report = config::path_report(scenario);
  CHECK_THAT(report.shape.max_curvature_per_m, WithinAbs(0.0, 1e-6));  // the spline's samples
  CHECK_THAT(report.shape.turning_rad, WithinAbs(0.0, 1e-9));
  CHECK_THAT(report.needle_yield_curvature_per_m,
             WithinAbs(965e6 / (200e9 * 0.000635), 1e-9));  // 7.60 /m
  REQUIRE(report.obstacles.size() == 1);
  CHECK_THAT(report.obstacles[0].path_clearance_m, WithinAbs(0.008 - 0.004 - 0.000635, 1e-12));
  CHECK_THAT(report.obstacles[0].straight_clearance_m, WithinAbs(0.008 - 0.004 - 0.000635, 1e-12));

  // The shipped complex scenario: what its comment states.
  const config::PathReport complex = config::path_report(load_scenario(
      std::filesystem::path(NEEDLESTEER_SOURCE_DIR) / "config/scenarios/complex.toml"));
  const double ratio = complex.shape.max_curvature_per_m / complex.needle_yield_curvature_per_m;
  CHECK(ratio >= 1.0);
  CHECK(ratio <= 1.5);
  CHECK(complex.shape.turning_rad * 180.0 / M_PI >= 30.0);
  REQUIRE(complex.obstacles.size() == 3);
  CHECK(complex.obstacles[0].straight_clearance_m < 0.0);  // a straight needle hits it
  for (const config::ObstacleReport& o : complex.obstacles) {
    CHECK(o.path_clearance_m >= 0.0015);
    CHECK(o.path_clearance_m <= 0.003);
  }
}

TEST_CASE("A key that moved is refused naming its new place", "[config]") {
  CHECK_THAT(override_error({"daemon.max_progress_rate_per_s=0.2"}),
             Contains("daemon.max_progress_rate_per_s = 0.2: this key moved: set "
                      "run.max_progress_rate_per_s instead"));
  CHECK(load_scenario(std::nullopt, {"run.max_progress_rate_per_s=0.2"})
            .run.max_progress_rate_per_s == 0.2);
}
