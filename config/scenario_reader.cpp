#include "config/scenario_reader.hpp"

#include "config/path_spline.hpp"

#include "config/closed_loop_reader.hpp"
#include "config/daemon_reader.hpp"

#include <array>
#include <cstdio>
#include <numbers>

#include "config/layers.hpp"
#include "config/ros2_reader.hpp"
#include "config/scenario_geometry.hpp"
#include "config/toml_reader.hpp"
#include "robot/rotation.hpp"

namespace needlesteer::config {

namespace {

constexpr double kRadPerDeg = std::numbers::pi / 180.0;

// A shorter path is a tap of the surface, no insertion: the controller hands its objective over
// from the entry to the tip's direction over the first millimetres (controller.blend_depth_m).
constexpr double kMinPathLength_m = 5e-3;

double polyline_length(const std::vector<Eigen::Vector3d>& points) {
  double length_m = 0.0;
  for (std::size_t i = 1; i < points.size(); ++i) {
    length_m += (points[i] - points[i - 1]).norm();
  }
  return length_m;
}

std::string format_length(double length_m) {
  std::array<char, 32> text{};
  std::snprintf(text.data(), text.size(), "%.4g mm", length_m * 1e3);
  return text.data();
}

Eigen::Isometry3d read_pose(TableReader& table, std::string_view position_key,
                            std::string_view rpy_key) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = table.vector3(position_key, Range::closed(-10.0, 10.0));
  X.linear() =
      robot::rotation_from_rpy(table.vector3(rpy_key, Range::closed(-360, 360)) * kRadPerDeg);
  return X;
}

robot::JointVector read_joints_deg(TableReader& table, std::string_view key, const Range& range) {
  const std::vector<double> values = table.numbers(key, robot::kJointCount, range);
  return Eigen::Map<const robot::JointVector>(values.data()) * kRadPerDeg;
}

FixedRegion read_fixed_region(TableReader table) {
  FixedRegion region;
  const Eigen::Vector3d min_m = table.vector3("min_m");
  const Eigen::Vector3d max_m = table.vector3("max_m");
  if ((min_m.array() > max_m.array()).any()) {
    table.fail("max_m", "must be >= min_m on every axis");
  }
  region.box_G_m = Eigen::AlignedBox3d(min_m, max_m);
  const std::string components = table.text("components");
  region.components = {false, false, false};
  for (const char axis : components) {
    if (axis < 'x' || axis > 'z') {
      table.fail("components", "allowed: a non-empty subset of \"xyz\"");
    }
    region.components[static_cast<std::size_t>(axis - 'x')] = true;
  }
  if (components.empty()) {
    table.fail("components", "allowed: a non-empty subset of \"xyz\"");
  }
  table.finish();
  return region;
}

GelConfig read_gel(TableReader table, const std::filesystem::path& base_dir) {
  GelConfig gel;
  gel.mesh_file = table.existing_file("mesh_file", base_dir);
  gel.size_m = table.vector3("size_m", Range::left_open(0.0, 2.0));
  gel.X_WG = read_pose(table, "position_m", "rpy_deg");
  gel.target_nodes = table.integer("target_nodes", Range::closed(100, 200000));
  gel.young_modulus_Pa = table.number("young_modulus_Pa", Range::greater_than(0.0));
  gel.poisson_ratio = table.number("poisson_ratio", Range::left_closed(0.0, 0.5),
                                   "linear tetrahedra need nu < 0.5, see docs/configuration.md");
  for (TableReader& region : table.tables("fixed")) {
    gel.fixed.push_back(read_fixed_region(region));
  }
  if (gel.fixed.empty()) {
    table.fail("fixed", "at least one fixed region is needed: a gel held nowhere floats");
  }
  gel.markers_G_m = read_markers(table, gel);
  table.finish();
  return gel;
}

NeedleConfig read_needle(TableReader table) {
  NeedleConfig needle;
  needle.length_m = table.number("length_m", Range::left_open(0.0, 1.0));
  needle.outer_radius_m = table.number("outer_radius_m", Range::left_open(0.0, 0.01));
  needle.inner_radius_m = table.number("inner_radius_m", Range::at_least(0.0));
  if (needle.inner_radius_m >= needle.outer_radius_m) {
    table.fail("inner_radius_m",
               "must be < needle.outer_radius_m = " + format_number(needle.outer_radius_m) +
                   " (0 for a solid needle)");
  }
  needle.young_modulus_Pa = table.number("young_modulus_Pa", Range::greater_than(0.0));
  needle.poisson_ratio = table.number("poisson_ratio", Range::left_closed(0.0, 0.5));
  needle.yield_stress_Pa = table.number("yield_stress_Pa", Range::greater_than(0.0));
  needle.elements = table.integer("elements", Range::closed(1, kMaxNeedleElements));
  table.finish();
  return needle;
}

robot::DhTable read_dh_table(TableReader& table) {
  std::vector<TableReader> rows = table.tables("dh");
  if (rows.size() != robot::kJointCount) {
    table.fail("dh", "expected 6 rows {d_m, a_m, alpha_deg, theta_offset_deg}, one per joint");
  }
  robot::DhTable links;
  for (std::size_t i = 0; i < links.size(); ++i) {
    links[i].d_m = rows[i].number("d_m", Range::closed(-5.0, 5.0));
    links[i].a_m = rows[i].number("a_m", Range::closed(-5.0, 5.0));
    links[i].alpha_rad = rows[i].number("alpha_deg", Range::closed(-360, 360)) * kRadPerDeg;
    links[i].theta_offset_rad =
        rows[i].number("theta_offset_deg", Range::closed(-360, 360)) * kRadPerDeg;
    rows[i].finish();
  }
  return links;
}

robot::JointLimits read_joint_limits(TableReader& table) {
  robot::JointLimits limits;
  limits.lower_rad = read_joints_deg(table, "joint_min_deg", Range::closed(-720, 720));
  limits.upper_rad = read_joints_deg(table, "joint_max_deg", Range::closed(-720, 720));
  for (int i = 0; i < robot::kJointCount; ++i) {
    if (limits.lower_rad[i] >= limits.upper_rad[i]) {
      table.fail_element("joint_max_deg", static_cast<std::size_t>(i),
                         "must be > robot.joint_min_deg[" + std::to_string(i) + "]");
    }
  }
  limits.speed_max_rad_s =
      read_joints_deg(table, "joint_speed_max_deg_s", Range::left_open(0, 3600));
  limits.acceleration_max_rad_s2 =
      read_joints_deg(table, "joint_acceleration_max_deg_s2", Range::left_open(0, 36000));
  return limits;
}

RobotConfig read_robot(TableReader table) {
  const robot::DhTable links = read_dh_table(table);
  const robot::JointLimits limits = read_joint_limits(table);
  RobotConfig robot{robot::SerialChain(links, limits)};
  robot.X_WR = read_pose(table, "base_position_m", "base_rpy_deg");
  robot.X_EB = read_pose(table, "needle_base_position_m", "needle_base_rpy_deg");
  robot.start_q_hint_rad = read_joints_deg(table, "start_q_deg", Range::closed(-720, 720));
  if (const auto joint = limits.first_violation(robot.start_q_hint_rad)) {
    table.fail_element("start_q_deg", static_cast<std::size_t>(*joint),
                       "outside the joint limits robot.joint_min_deg / joint_max_deg");
  }
  table.finish();
  return robot;
}

InteractionConfig read_interaction(TableReader table) {
  InteractionConfig interaction;
  interaction.puncture_force_N = table.number("puncture_force_N", Range::greater_than(0.0));
  interaction.tip_friction_coefficient =
      table.number("tip_friction_coefficient", Range::closed(0.0, 10.0));
  interaction.shaft_friction_N = table.number("shaft_friction_N", Range::at_least(0.0));
  interaction.anchor_spacing_m = table.number("anchor_spacing_m", Range::left_open(0.0, 0.1));
  table.finish();
  return interaction;
}

ControllerConfig read_controller(TableReader table) {
  ControllerConfig controller;
  controller.dq_rad = table.number("dq_rad", Range::left_open(0.0, 0.5));
  controller.differences = table.choice<FiniteDifferences>(
      "differences",
      {{"forward", FiniteDifferences::forward}, {"central", FiniteDifferences::central}});
  controller.blend_depth_m = table.number("blend_depth_m", Range::left_open(0.0, 1.0));
  controller.tolerance_m = table.number("tolerance_m", Range::at_least(0.0));
  controller.angle_weight_m = table.number("angle_weight_m", Range::closed(0.0, 1.0));
  controller.lookahead_m = table.number("lookahead_m", Range::closed(0.0, 0.1));
  controller.pursuit_m = table.number("pursuit_m", Range::closed(0.0, 0.1));
  controller.damping = table.number("damping", Range::at_least(0.0));
  controller.step_smoothing = table.number("step_smoothing", Range::at_least(0.0));
  controller.max_joint_step_rad = table.number("max_joint_step_rad", Range::left_open(0.0, 1.0));
  controller.max_needle_stress_ratio =
      table.number("max_needle_stress_ratio", Range::left_open(0.0, 1.0));
  table.finish();
  return controller;
}

TrajectoryConfig read_trajectory(TableReader table, const GelConfig& gel) {
  TrajectoryConfig trajectory;
  trajectory.points_G_m = table.points("points_m", 2);
  const auto& points = trajectory.points_G_m;
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (gel.is_box() && !box_contains(gel.size_m, points[i])) {
      table.fail_element("points_m", i, "outside the gel: allowed [0, gel.size_m] on every axis");
    }
    if (i > 0 && (points[i] - points[i - 1]).norm() < 1e-6) {
      table.fail_element("points_m", i, "repeats the previous point: points must be 1 um apart");
    }
  }
  if (const double length_m = polyline_length(points); !(length_m >= kMinPathLength_m)) {
    table.fail("points_m", "the path is " + format_length(length_m) + " long: at least " +
                               format_length(kMinPathLength_m) + " is an insertion");
  }
  // The programs follow the spline through the points (config/path_spline.hpp): it must stay
  // inside the gel too, which a sharp turn near a face can break.
  trajectory.path_G_m = sample_path_spline(points, kPathSampleSpacing_m);
  for (const Eigen::Vector3d& sample : trajectory.path_G_m) {
    if (gel.is_box() && !box_contains(gel.size_m, sample)) {
      table.fail("points_m", "the smooth path through these points leaves the gel near " +
                                 format_vector(sample) + ": move the points off the faces");
    }
  }
  table.finish();
  return trajectory;
}

std::vector<Obstacle> read_obstacles(TableReader& root, const GelConfig& gel,
                                     const TrajectoryConfig& trajectory,
                                     const NeedleConfig& needle) {
  std::vector<Obstacle> obstacles;
  for (TableReader& table : root.tables("obstacles")) {
    Obstacle obstacle;
    obstacle.center_G_m = table.vector3("center_m");
    obstacle.radius_m = table.number("radius_m", Range::left_open(0.0, 1.0));
    if (gel.is_box() && !box_contains(gel.size_m, obstacle.center_G_m)) {
      table.fail("center_m", "outside the gel: allowed [0, gel.size_m] on every axis");
    }
    // A needle on the path at rest would touch the obstacle with its wall.
    const double clearance = path_clearance(obstacle.center_G_m, trajectory);
    if (clearance <= obstacle.radius_m + needle.outer_radius_m) {
      table.fail("radius_m", "a needle on the path touches this obstacle: the path comes within " +
                                 format_rounded(clearance) +
                                 " m of the centre, allowed more than radius_m + "
                                 "needle.outer_radius_m");
    }
    table.finish();
    obstacles.push_back(obstacle);
  }
  return obstacles;
}

ComplianceConfig read_compliance(TableReader table) {
  ComplianceConfig compliance;
  compliance.mode = table.choice<ComplianceMode>(
      "mode", {{"sync", ComplianceMode::sync}, {"async", ComplianceMode::async}});
  compliance.refresh_every_steps = table.integer("refresh_every_steps", Range::closed(0, 10000));
  compliance.hold_distance_m = table.number("hold_distance_m", Range::left_open(0.0, 0.1));
  compliance.max_age_s = table.number("max_age_s", Range::left_open(0.0, 60.0));
  compliance.worker_threads = table.integer("worker_threads", Range::closed(0, 256));
  table.finish();
  return compliance;
}

// [[t_s, value], ...] with increasing times from 0 and values in range.
std::vector<Knot> read_knots(TableReader& table, const std::string& key, const Range& values) {
  std::vector<Knot> knots;
  for (const auto& row : table.rows(key, 2)) {
    const std::size_t index = knots.size();
    const Knot knot{row[0], row[1]};
    if (knot.t_s < 0.0 || (index > 0 && knot.t_s <= knots.back().t_s)) {
      table.fail_element(key, index, "times t_s must be >= 0 and increasing");
    }
    if (!values.contains(knot.value)) {
      table.fail_element(key, index, "value out of range: allowed " + values.describe());
    }
    knots.push_back(knot);
  }
  return knots;
}

RunConfig read_run(TableReader table) {
  RunConfig run;
  run.rate_Hz = table.number("rate_Hz", Range::left_open(0.0, 1000.0));
  run.setpoint_speed_per_s = table.number("setpoint_speed_per_s", Range::left_open(0.0, 10.0));
  run.setpoint_schedule = read_knots(table, "setpoint_schedule", Range::closed(0.0, 1.0));
  run.max_progress_rate_per_s =
      table.number("max_progress_rate_per_s", Range::left_closed(0.0, 10.0));
  run.start_standoff_m = table.number("start_standoff_m", Range::left_open(0.0, 0.1));
  run.output_dir = table.text("output_dir");  // relative to the working directory, like a CLI path
  run.write_vtk = table.boolean("write_vtk");
  table.finish();
  return run;
}

PointLoad read_point_load(TableReader table) {
  PointLoad load;
  load.target = table.choice<LoadTarget>("on", {{"needle_node", LoadTarget::needle_node},
                                                {"gel_node", LoadTarget::gel_node},
                                                {"gel_region", LoadTarget::gel_region}});
  if (load.target == LoadTarget::gel_region) {
    const Eigen::Vector3d min_m = table.vector3("min_m");
    const Eigen::Vector3d max_m = table.vector3("max_m");
    if ((min_m.array() > max_m.array()).any()) {
      table.fail("max_m", "must be >= min_m on every axis");
    }
    load.region_G_m = Eigen::AlignedBox3d(min_m, max_m);
  } else {
    load.node = table.integer("node", Range::closed(-1e6, 1e6));
  }
  load.force_W_N = table.vector3("force_N", Range::closed(-1e4, 1e4));
  table.finish();
  return load;
}

ReplayConfig read_replay(TableReader table, const std::filesystem::path& base_dir) {
  ReplayConfig replay;
  const std::string joints_file = table.text("joints_file");
  if (!joints_file.empty()) {
    replay.joints_file = base_dir / joints_file;
  }
  replay.push = read_knots(table, "push", Range::closed(-0.5, 0.5));
  if (replay.push.size() < 2) {
    table.fail("push", "needs at least two knots [t_s, advance_m]");
  }
  table.finish();
  return replay;
}

LoadConfig read_load(TableReader table) {
  LoadConfig load;
  load.alpha = table.number("alpha", Range::closed(-100.0, 100.0));
  for (TableReader& point : table.tables("points")) {
    load.points.push_back(read_point_load(point));
  }
  table.finish();
  return load;
}

EquilibriumConfig read_equilibrium(TableReader table) {
  EquilibriumConfig equilibrium;
  equilibrium.bodies = table.choice<Bodies>(
      "bodies", {{"needle", Bodies::needle}, {"gel", Bodies::gel}, {"both", Bodies::both}});
  equilibrium.load_steps = table.integer("load_steps", Range::closed(1, 10000));
  equilibrium.max_iterations = table.integer("max_iterations", Range::closed(1, 1000));
  equilibrium.residual_tolerance_N = table.number("residual_tolerance_N", Range::greater_than(0.0));
  table.finish();
  return equilibrium;
}

}  // namespace

Scenario read_scenario(const toml::table& document, const std::filesystem::path& base_dir) {
  TableReader root(document, "");
  Scenario scenario;
  scenario.gel = read_gel(root.table("gel"), base_dir);
  scenario.needle = read_needle(root.table("needle"));
  scenario.robot = read_robot(root.table("robot"));
  scenario.interaction = read_interaction(root.table("interaction"));
  scenario.controller = read_controller(root.table("controller"));
  scenario.trajectory = read_trajectory(root.table("trajectory"), scenario.gel);
  scenario.obstacles = read_obstacles(root, scenario.gel, scenario.trajectory, scenario.needle);
  scenario.compliance = read_compliance(root.table("compliance"));
  scenario.run = read_run(root.table("run"));
  scenario.replay = read_replay(root.table("replay"), base_dir);
  scenario.load = read_load(root.table("load"));
  scenario.equilibrium = read_equilibrium(root.table("equilibrium"));
  scenario.daemon = read_daemon(root.table("daemon"), base_dir);
  scenario.feedback = read_feedback(root.table("feedback"), scenario.gel);
  scenario.plant = read_plant(root.table("plant"), scenario.gel);
  scenario.ros2 = read_ros2(root.table("ros2"));
  root.finish();
  return scenario;
}

}  // namespace needlesteer::config
