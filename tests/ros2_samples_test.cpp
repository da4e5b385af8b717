// The standard ROS 2 messages as needlesteer's samples and back (ipc/ros2_samples.hpp), their DDS
// names (ipc/ros2_topics.hpp), and a round trip through Cyclone of a type with sequences and
// strings, whose reader keeps its samples' buffers between takes.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "dds_test_domain.hpp"
#include "ipc/endpoint.hpp"
#include "ipc/ros2_diagnostics.hpp"
#include "ipc/ros2_samples.hpp"
#include "ipc/ros2_view.hpp"
#include "ipc/sample_checks.hpp"
#include "robot/serial_chain.hpp"

namespace ros2 = needlesteer::ipc::ros2;
namespace ipc = needlesteer::ipc;
using Catch::Matchers::Contains;
using Catch::Matchers::Equals;
using Catch::Matchers::StartsWith;

namespace {

const ros2::JointNames kNames{"joint_1", "joint_2", "joint_3", "joint_4", "joint_5", "joint_6"};

// A JointState whose arrays point into the object (as Cyclone's C types take them).
struct JointStateSample {
  std::vector<std::string> names;
  std::vector<double> positions;
  std::vector<double> velocities;
  std::vector<char*> name_pointers;
  ros2::JointState sample{};

  JointStateSample(std::vector<std::string> joint_names, std::vector<double> q,
                   std::vector<double> qdot = {})
      : names(std::move(joint_names)), positions(std::move(q)), velocities(std::move(qdot)) {
    for (std::string& name : names) {
      name_pointers.push_back(name.data());
    }
    sample.name_ = {static_cast<std::uint32_t>(names.size()),
                    static_cast<std::uint32_t>(names.size()), name_pointers.data(), false};
    sample.position_ = {static_cast<std::uint32_t>(positions.size()),
                        static_cast<std::uint32_t>(positions.size()), positions.data(), false};
    sample.velocity_ = {static_cast<std::uint32_t>(velocities.size()),
                        static_cast<std::uint32_t>(velocities.size()), velocities.data(), false};
    sample.header_.frame_id_ = empty_.data();
  }
  JointStateSample(const JointStateSample&) = delete;  // the sample points into the object
  JointStateSample& operator=(const JointStateSample&) = delete;

 private:
  std::string empty_;
};

}  // namespace

TEST_CASE("joint_state_from: our six joints by name, in any order, other joints ignored",
          "[ipc][ros2]") {
  // A joint_state_broadcaster's order, and a gripper joint that is not the arm's.
  const JointStateSample state(
      {"joint_3", "gripper", "joint_1", "joint_6", "joint_2", "joint_5", "joint_4"},
      {3.0, 9.0, 1.0, 6.0, 2.0, 5.0, 4.0}, std::vector<double>(7, 0.0));
  ipc::JointState out{};
  needlesteer::fem::FaultText reason;
  REQUIRE(ros2::joint_state_from(state.sample, kNames, out, reason));
  for (int i = 0; i < 6; ++i) {
    CHECK(out.position_rad[i] == i + 1.0);
  }
  CHECK(out.command_sequence_number == 0);  // a ROS 2 driver does not say which command

  const JointStateSample no_velocity(
      {"joint_1", "joint_2", "joint_3", "joint_4", "joint_5", "joint_6"}, {1, 2, 3, 4, 5, 6});
  CHECK(ros2::joint_state_from(no_velocity.sample, kNames, out, reason));  // empty: allowed
}

TEST_CASE("joint_state_from refuses a missing or doubled joint and unequal arrays, saying why",
          "[ipc][ros2]") {
  ipc::JointState out{};
  needlesteer::fem::FaultText reason;
  const JointStateSample missing({"joint_1", "joint_2", "joint_3", "joint_5", "joint_6"},
                                 {1, 2, 3, 5, 6});
  CHECK_FALSE(ros2::joint_state_from(missing.sample, kNames, out, reason));
  CHECK_THAT(std::string(reason.c_str()),
             Equals("joint_states refused: no joint 'joint_4' among its 5 names "
                    "(ros2.joint_names)"));
  const JointStateSample doubled(
      {"joint_1", "joint_2", "joint_3", "joint_4", "joint_5", "joint_6", "joint_2"},
      {1, 2, 3, 4, 5, 6, 7});
  CHECK_FALSE(ros2::joint_state_from(doubled.sample, kNames, out, reason));
  CHECK_THAT(std::string(reason.c_str()),
             Equals("joint_states refused: joint 'joint_2' is named twice (names 2 and 7)"));
  const JointStateSample short_positions(
      {"joint_1", "joint_2", "joint_3", "joint_4", "joint_5", "joint_6"}, {1, 2, 3, 4, 5});
  CHECK_FALSE(ros2::joint_state_from(short_positions.sample, kNames, out, reason));
  CHECK_THAT(std::string(reason.c_str()),
             Equals("joint_states refused: 6 names, 5 positions, 0 velocities, 0 efforts; "
                    "allowed as many positions as names, and as many velocities and efforts or "
                    "none"));
  const JointStateSample short_velocities(
      {"joint_1", "joint_2", "joint_3", "joint_4", "joint_5", "joint_6"}, {1, 2, 3, 4, 5, 6},
      {0, 0, 0});
  CHECK_FALSE(ros2::joint_state_from(short_velocities.sample, kNames, out, reason));
  CHECK_THAT(std::string(reason.c_str()), Contains("6 names, 6 positions, 3 velocities"));
}

TEST_CASE("A NaN in a standard joint state is refused by the native check, naming the topic",
          "[ipc][ros2]") {
  const JointStateSample state({"joint_1", "joint_2", "joint_3", "joint_4", "joint_5", "joint_6"},
                               {0.0, std::numeric_limits<double>::quiet_NaN(), 1.0, 0.0, 0.5, 0.0});
  ipc::JointState out{};
  needlesteer::fem::FaultText reason;
  REQUIRE(ros2::joint_state_from(state.sample, kNames, out, reason));
  CHECK_FALSE(ipc::accept_joint_state(out, needlesteer::robot::SerialChain::rv1a().limits(), 0.05,
                                      reason, "joint_states"));
  CHECK_THAT(std::string(reason.c_str()),
             Equals("joint_states refused: joint 2 = nan rad, not finite"));
}

namespace {

ros2::PoseStamped pose_in(char* frame, const Eigen::Vector3d& p, const Eigen::Quaterniond& q) {
  ros2::PoseStamped pose{};
  pose.header_.stamp_ = {1'700'000'000, 5};
  pose.header_.frame_id_ = frame;
  pose.pose_.position_ = {p.x(), p.y(), p.z()};
  pose.pose_.orientation_ = {q.x(), q.y(), q.z(), q.w()};
  return pose;
}

ros2::Frames gel_frames() {
  ros2::Frames frames{"world", "gel", Eigen::Isometry3d::Identity()};
  frames.X_WG.translation() = Eigen::Vector3d(0.26, -0.03, 0.0);
  frames.X_WG.linear() = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return frames;
}

}  // namespace

TEST_CASE("tip_measurement_from: the position and the pose's z axis, in the world, from W or G",
          "[ipc][ros2]") {
  std::string world = "world";
  std::string gel = "gel";
  const ros2::Frames frames = gel_frames();
  // A quarter turn about x takes z to -y.
  const Eigen::Quaterniond q(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX()));
  ipc::TipMeasurement tip{};
  needlesteer::fem::FaultText reason;
  REQUIRE(ros2::tip_measurement_from(pose_in(world.data(), {0.3, 0.0, 0.1}, q), frames, "tip_pose",
                                     7, tip, reason));
  CHECK(tip.sequence_number == 7);
  CHECK(tip.stamp.sec_ == 1'700'000'000);
  CHECK(tip.stamp.nanosec_ == 5);
  CHECK((Eigen::Map<const Eigen::Vector3d>(tip.position_w_m) - Eigen::Vector3d(0.3, 0.0, 0.1))
            .norm() < 1e-15);
  CHECK((Eigen::Map<const Eigen::Vector3d>(tip.direction_w) - Eigen::Vector3d(0, -1, 0)).norm() <
        1e-15);
  CHECK(ipc::accept_tip_measurement(tip, reason, "tip_pose"));

  // In the gel's frame: through X_WG (a quarter turn about z takes G's -y to W's +x).
  REQUIRE(ros2::tip_measurement_from(pose_in(gel.data(), {0.04, 0.03, 0.1}, q), frames, "tip_pose",
                                     8, tip, reason));
  CHECK((Eigen::Map<const Eigen::Vector3d>(tip.position_w_m) - Eigen::Vector3d(0.23, 0.01, 0.1))
            .norm() < 1e-15);
  CHECK((Eigen::Map<const Eigen::Vector3d>(tip.direction_w) - Eigen::Vector3d(1, 0, 0)).norm() <
        1e-15);
}

TEST_CASE("tip_measurement_from refuses an unknown frame and an orientation that is not a rotation",
          "[ipc][ros2]") {
  std::string camera = "camera_link";
  std::string world = "world";
  const ros2::Frames frames = gel_frames();
  ipc::TipMeasurement tip{};
  needlesteer::fem::FaultText reason;
  CHECK_FALSE(ros2::tip_measurement_from(
      pose_in(camera.data(), {0.3, 0, 0.1}, Eigen::Quaterniond::Identity()), frames, "tip_pose", 3,
      tip, reason));
  CHECK_THAT(std::string(reason.c_str()),
             Equals("tip_pose 3 refused: frame_id 'camera_link', allowed 'world' (the world) or "
                    "'gel' (the gel)"));
  ros2::PoseStamped pose = pose_in(world.data(), {0.3, 0, 0.1}, Eigen::Quaterniond::Identity());
  pose.pose_.orientation_ = {0.0, 0.0, 0.0, 0.0};  // rclcpp's default-constructed message
  CHECK_FALSE(ros2::tip_measurement_from(pose, frames, "tip_pose", 4, tip, reason));
  CHECK_THAT(std::string(reason.c_str()),
             StartsWith("tip_pose 4 refused: orientation = [0, 0, 0, 0] (x, y, z, w), norm 0, "
                        "allowed a unit quaternion"));
  pose.pose_.orientation_.w_ = std::numeric_limits<double>::quiet_NaN();
  CHECK_FALSE(ros2::tip_measurement_from(pose, frames, "tip_pose", 5, tip, reason));
  pose.pose_.orientation_ = {0.0, 0.0, 0.0, 1.0};
  pose.header_.frame_id_ = nullptr;  // what a sample without one holds: refused as ''
  CHECK_FALSE(ros2::tip_measurement_from(pose, frames, "tip_pose", 6, tip, reason));
  CHECK_THAT(std::string(reason.c_str()), StartsWith("tip_pose 6 refused: frame_id ''"));
}

TEST_CASE("marker_measurement_from: the poses' positions in the world, at most kMaxMarkers",
          "[ipc][ros2]") {
  std::string gel = "gel";
  std::vector<geometry_msgs_msg_dds__Pose_> poses(2);
  poses[0].position_ = {0.01, 0.0, 0.0};
  poses[1].position_ = {0.0, 0.02, 0.05};
  ros2::PoseArray markers{};
  markers.header_.stamp_ = {1'700'000'000, 0};
  markers.header_.frame_id_ = gel.data();
  markers.poses_ = {2, 2, poses.data(), false};
  ipc::MarkerMeasurement out{};
  needlesteer::fem::FaultText reason;
  REQUIRE(ros2::marker_measurement_from(markers, gel_frames(), "gel_markers", 1, out, reason));
  REQUIRE(out.count == 2);
  CHECK((Eigen::Map<const Eigen::Vector3d>(out.positions_w_m) - Eigen::Vector3d(0.26, -0.02, 0))
            .norm() < 1e-15);
  CHECK((Eigen::Map<const Eigen::Vector3d>(out.positions_w_m + 3) -
         Eigen::Vector3d(0.24, -0.03, 0.05))
            .norm() < 1e-15);
  poses.resize(ipc::kMaxMarkers + 1);
  markers.poses_ = {static_cast<std::uint32_t>(poses.size()),
                    static_cast<std::uint32_t>(poses.size()), poses.data(), false};
  CHECK_FALSE(ros2::marker_measurement_from(markers, gel_frames(), "gel_markers", 2, out, reason));
  CHECK_THAT(std::string(reason.c_str()),
             Equals("gel_markers 2 refused: 9 poses, allowed at most 8 markers"));
}

namespace {

// A nav_msgs/Path in `frame` through `points`, its poses in `poses`.
ros2::Path path_in(char* frame, const std::vector<Eigen::Vector3d>& points,
                   std::vector<geometry_msgs_msg_dds__PoseStamped_>& poses) {
  poses.assign(points.size(), {});
  for (std::size_t i = 0; i < points.size(); ++i) {
    poses[i].pose_.position_ = {points[i].x(), points[i].y(), points[i].z()};
  }
  ros2::Path path{};
  path.header_.frame_id_ = frame;
  const auto count = static_cast<std::uint32_t>(poses.size());
  path.poses_ = {count, count, poses.data(), false};
  return path;
}

}  // namespace

TEST_CASE("trajectory_from: a path's positions in the gel frame, from G or W, 2 to 64 of them",
          "[ipc][ros2]") {
  std::string gel = "gel";
  std::string world = "world";
  std::vector<geometry_msgs_msg_dds__PoseStamped_> poses;
  ipc::Trajectory out{};
  needlesteer::fem::FaultText reason;
  REQUIRE(ros2::trajectory_from(path_in(gel.data(), {{0.04, 0.03, 0.1}, {0.04, 0.03, 0.05}}, poses),
                                gel_frames(), "planned_path", 9, out, reason));
  CHECK(out.sequence_number == 9);
  REQUIRE(out.point_count == 2);
  CHECK(std::vector<double>(out.points_g_m, out.points_g_m + 6) ==
        std::vector<double>{0.04, 0.03, 0.1, 0.04, 0.03, 0.05});
  // In the world: through X_WG's inverse (G's point [0.04, 0.03, 0.1] is W's [0.23, 0.01, 0.1]).
  REQUIRE(ros2::trajectory_from(path_in(world.data(), {{0.23, 0.01, 0.1}, {0.26, -0.03, 0}}, poses),
                                gel_frames(), "planned_path", 10, out, reason));
  CHECK((Eigen::Map<const Eigen::Vector3d>(out.points_g_m) - Eigen::Vector3d(0.04, 0.03, 0.1))
            .norm() < 1e-15);
  CHECK(Eigen::Map<const Eigen::Vector3d>(out.points_g_m + 3).norm() < 1e-15);

  CHECK_FALSE(ros2::trajectory_from(path_in(gel.data(), {{0.04, 0.03, 0.1}}, poses), gel_frames(),
                                    "planned_path", 11, out, reason));
  CHECK_THAT(std::string(reason.c_str()),
             Equals("planned_path 11 refused: 1 poses, allowed 2 to 64"));
  CHECK_FALSE(ros2::trajectory_from(
      path_in(gel.data(), std::vector<Eigen::Vector3d>(65, Eigen::Vector3d(0.04, 0.03, 0.1)),
              poses),
      gel_frames(), "planned_path", 12, out, reason));
  CHECK_THAT(std::string(reason.c_str()),
             Equals("planned_path 12 refused: 65 poses, allowed 2 to 64"));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  CHECK_FALSE(
      ros2::trajectory_from(path_in(gel.data(), {{0.04, 0.03, 0.1}, {0.04, nan, 0.05}}, poses),
                            gel_frames(), "planned_path", 13, out, reason));
  CHECK_THAT(std::string(reason.c_str()),
             Equals("planned_path 13 refused: pose 2's position = [0.04, nan, 0.05], allowed "
                    "finite numbers"));
  std::string map = "map";
  CHECK_FALSE(ros2::trajectory_from(path_in(map.data(), {{0, 0, 0}, {0, 0, 1}}, poses),
                                    gel_frames(), "planned_path", 14, out, reason));
  CHECK_THAT(std::string(reason.c_str()), StartsWith("planned_path 14 refused: frame_id 'map'"));
}

namespace {

Eigen::Vector3d vector_of(const geometry_msgs_msg_dds__Point_& p) { return {p.x_, p.y_, p.z_}; }

ros2::SceneParts scene_parts() {
  return {.world_frame = "world",
          .gel_frame = "gel",
          .needle_diameter_m = 0.001,
          .obstacles = {{{0.01, 0.02, 0.03}, 0.004}, {{0.05, 0.02, 0.03}, 0.002}},
          .gel_outline_G_m = {{0, 0, 0}, {0.08, 0, 0}},
          .max_needle_nodes = 3,
          .max_path_points = 4};
}

}  // namespace

TEST_CASE(
    "SceneMarkers: the needle, the path, the target, the obstacles and the gel's outline "
    "through Cyclone, and the path as nav_msgs/Path",
    "[ipc][ros2][dds]") {
  ros2::SceneMarkers scene(scene_parts());
  const std::vector<Eigen::Vector3d> needle{{0, 0, 0.2}, {0, 0, 0.15}, {0.001, 0, 0.1}};
  const std::vector<Eigen::Vector3d> path{{0, 0, 0.1}, {0, 0, 0.05}, {0.01, 0, 0.04}};
  const ros2::SceneNow now{.stamp = {1'700'000'000, 7},
                           .p_WNeedle = needle,
                           .p_WPath = path,
                           .p_WTarget = {0.0, 0.0, 0.09}};
  // Through Cyclone: every string and sequence of every marker is one it can write.
  const ipc::Participant participant(needlesteer::testing::test_dds_settings());
  const ipc::TopicSpec topic =
      ros2::topic<ros2::MarkerArray>("rt/test_markers", {.reliable = true, .depth = 4});
  ipc::Writer<ros2::MarkerArray> writer(participant, topic);
  ipc::Reader<ros2::MarkerArray> reader(participant, topic);
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  while (writer.matched_readers() == 0 && std::chrono::steady_clock::now() < until) {
  }
  REQUIRE(writer.write(scene.markers(now)));
  std::map<std::string, std::vector<std::vector<Eigen::Vector3d>>> points;  // ns: each marker's
  std::map<std::string, std::string> frames;
  std::vector<double> obstacle_diameters;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  while (points.empty() && std::chrono::steady_clock::now() < deadline) {
    reader.take_each([&](const ros2::MarkerArray& array) {
      for (std::uint32_t k = 0; k < array.markers_._length; ++k) {
        const ros2::Marker& m = array.markers_._buffer[k];
        CHECK(m.header_.stamp_.nanosec_ == 7);
        CHECK(m.action_ == 0);  // ADD, until replaced
        frames[m.ns_] = m.header_.frame_id_;
        auto& each = points[m.ns_].emplace_back();
        for (std::uint32_t i = 0; i < m.points_._length; ++i) {
          each.push_back(vector_of(m.points_._buffer[i]));
        }
        if (std::string(m.ns_) == "target" || std::string(m.ns_) == "obstacles") {
          each.push_back(vector_of(m.pose_.position_));
        }
        if (std::string(m.ns_) == "obstacles") {
          obstacle_diameters.push_back(m.scale_.x_);
          CHECK(m.id_ == static_cast<std::int32_t>(obstacle_diameters.size() - 1));
        }
      }
    });
  }
  CHECK(points["needle"] == std::vector<std::vector<Eigen::Vector3d>>{needle});
  CHECK(points["path"] == std::vector<std::vector<Eigen::Vector3d>>{path});
  CHECK(points["target"] == std::vector<std::vector<Eigen::Vector3d>>{{{0.0, 0.0, 0.09}}});
  CHECK(points["gel"] == std::vector<std::vector<Eigen::Vector3d>>{{{0, 0, 0}, {0.08, 0, 0}}});
  CHECK(points["obstacles"].size() == 2);
  CHECK(obstacle_diameters == std::vector<double>{0.008, 0.004});
  CHECK(frames == std::map<std::string, std::string>{{"needle", "world"},
                                                     {"path", "world"},
                                                     {"target", "world"},
                                                     {"obstacles", "gel"},
                                                     {"gel", "gel"}});
  // More needle nodes than the capacity: the first ones.
  const std::vector<Eigen::Vector3d> long_needle(5, Eigen::Vector3d::Zero());
  const ros2::SceneNow longer{
      .stamp = {}, .p_WNeedle = long_needle, .p_WPath = path, .p_WTarget = {}};
  CHECK(scene.markers(longer).markers_._buffer[0].points_._length == 3);

  // The path: the points, each pose's x axis along the path (the last along its last segment).
  const ros2::Path& sample = scene.path(now);
  REQUIRE(sample.poses_._length == 3);
  CHECK(std::string(sample.header_.frame_id_) == "world");
  const auto x_axis = [&](std::uint32_t i) {
    const auto& q = sample.poses_._buffer[i].pose_.orientation_;
    return Eigen::Quaterniond(q.w_, q.x_, q.y_, q.z_) * Eigen::Vector3d::UnitX();
  };
  CHECK((x_axis(0) - Eigen::Vector3d(0, 0, -1)).norm() < 1e-12);
  CHECK((x_axis(2) - Eigen::Vector3d(1, 0, -1).normalized()).norm() < 1e-12);
  CHECK(vector_of(sample.poses_._buffer[2].pose_.position_) == path[2]);
}

TEST_CASE(
    "CommandSamples: the joint command as a forward_position and a joint_trajectory "
    "controller take it",
    "[ipc][ros2]") {
  ros2::CommandSamples samples(kNames, 0.025);
  ipc::JointCommand command{};
  for (int i = 0; i < 6; ++i) {
    command.position_rad[i] = 0.1 * (i + 1);
    command.velocity_rad_s[i] = -0.01 * (i + 1);
  }
  const ros2::Float64MultiArray& forward = samples.forward_position(command);
  REQUIRE(forward.data_._length == 6);
  CHECK(forward.layout_.dim_._length == 0);  // a plain vector, in the joint names' order
  CHECK(forward.data_._buffer[2] == command.position_rad[2]);

  const ros2::JointTrajectory& trajectory = samples.joint_trajectory(command);
  CHECK(trajectory.header_.stamp_.sec_ == 0);  // "start at once"
  CHECK(trajectory.header_.stamp_.nanosec_ == 0);
  REQUIRE(trajectory.joint_names_._length == 6);
  CHECK_THAT(std::string(trajectory.joint_names_._buffer[5]), Equals("joint_6"));
  REQUIRE(trajectory.points_._length == 1);
  const ros2::JointTrajectoryPoint& point = trajectory.points_._buffer[0];
  REQUIRE(point.positions_._length == 6);
  REQUIRE(point.velocities_._length == 6);
  CHECK(point.accelerations_._length == 0);
  CHECK(point.positions_._buffer[4] == command.position_rad[4]);
  CHECK(point.velocities_._buffer[4] == command.velocity_rad_s[4]);
  CHECK(point.time_from_start_.sec_ == 0);
  CHECK(point.time_from_start_.nanosec_ == 25'000'000);  // one control period
}

TEST_CASE("ROS 2 topic names as DDS names them: rt/ and the fully qualified name", "[ipc][ros2]") {
  CHECK_THAT(ros2::dds_topic_name("joint_states", ""), Equals("rt/joint_states"));
  CHECK_THAT(ros2::dds_topic_name("joint_states", "arm_1"), Equals("rt/arm_1/joint_states"));
  CHECK_THAT(ros2::dds_topic_name("forward_position_controller/commands", "cell/arm_1"),
             Equals("rt/cell/arm_1/forward_position_controller/commands"));
  CHECK_THAT(ros2::dds_topic_name("/tf", "arm_1"), Equals("rt/tf"));
  CHECK_THAT(ros2::dds_topic_name("~/markers", "arm_1"), Equals("rt/arm_1/needlesteerd/markers"));
  CHECK_THAT(ros2::dds_topic_name("~/markers", ""), Equals("rt/needlesteerd/markers"));
}

TEST_CASE("A JointState through Cyclone: names and arrays of any length, again and again",
          "[ipc][ros2][dds]") {
  const ipc::Participant participant(needlesteer::testing::test_dds_settings());
  const ipc::TopicSpec topic =
      ros2::topic<ros2::JointState>("rt/test_joint_states", {.reliable = true, .depth = 16});
  ipc::Writer<ros2::JointState> writer(participant, topic);
  ipc::Reader<ros2::JointState> reader(participant, topic);
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  while (writer.matched_readers() == 0 && std::chrono::steady_clock::now() < until) {
  }
  REQUIRE(writer.matched_readers() == 1);
  // Longer, shorter, longer again: the reader's samples grow and are reused.
  const std::vector<std::pair<std::vector<std::string>, std::vector<double>>> sent{
      {{"a", "bb"}, {1.0, 2.0}},
      {{"joint_1", "joint_2", "joint_3", "joint_4", "joint_5", "joint_6", "a_much_longer_name"},
       {1, 2, 3, 4, 5, 6, 7}},
      {{"x"}, {3.0}},
      {{"joint_1", "joint_2", "joint_3", "joint_4", "joint_5", "joint_6", "gripper", "extra"},
       {1, 2, 3, 4, 5, 6, 7, 8}}};
  std::vector<std::vector<std::string>> names;
  std::vector<std::vector<double>> positions;
  for (const auto& [sent_names, sent_positions] : sent) {
    const JointStateSample sample(sent_names, sent_positions);
    REQUIRE(writer.write(sample.sample));
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
    std::size_t before = names.size();
    while (names.size() == before && std::chrono::steady_clock::now() < deadline) {
      reader.take_each([&](const ros2::JointState& got) {
        std::vector<std::string> n;
        for (std::uint32_t k = 0; k < got.name_._length; ++k) {
          n.emplace_back(got.name_._buffer[k]);
        }
        names.push_back(n);
        positions.emplace_back(got.position_._buffer,
                               got.position_._buffer + got.position_._length);
      });
    }
  }
  REQUIRE(names.size() == sent.size());
  for (std::size_t i = 0; i < sent.size(); ++i) {
    CHECK(names[i] == sent[i].first);
    CHECK(positions[i] == sent[i].second);
  }
}

TEST_CASE("DiagnosticsSample: the status as /diagnostics has it, FAULT an error, HOLD a warning",
          "[ipc][ros2]") {
  ros2::DiagnosticsSample diagnostics("arm_1");
  ipc::Status status{};
  status.state = 6;  // FAULT
  std::snprintf(status.fault_reason, sizeof status.fault_reason, "the robot does not follow");
  status.overruns = 3;
  status.step_time_p99_s = 0.0012345;
  const ros2::DiagnosticArray& array = diagnostics.of(status, {1'700'000'000, 7});
  CHECK(array.header_.stamp_.sec_ == 1'700'000'000);
  REQUIRE(array.status_._length == 1);
  const diagnostic_msgs_msg_dds__DiagnosticStatus_& s = array.status_._buffer[0];
  CHECK(s.level_ == 2);  // ERROR
  CHECK_THAT(std::string(s.name_), Equals("needlesteerd: controller"));
  CHECK_THAT(std::string(s.message_), Equals("FAULT: the robot does not follow"));
  CHECK_THAT(std::string(s.hardware_id_), Equals("arm_1"));
  std::map<std::string, std::string> values;
  for (std::uint32_t k = 0; k < s.values_._length; ++k) {
    values[s.values_._buffer[k].key_] = s.values_._buffer[k].value_;
  }
  CHECK(values.at("state") == "FAULT");
  CHECK(values.at("overruns") == "3");
  CHECK(values.at("step time p99 (ms)") == "1.234");
  CHECK(values.at("fault reason") == "the robot does not follow");
  CHECK(ros2::DiagnosticsSample::level_of(4) == 1);  // HOLD: WARN
  CHECK(ros2::DiagnosticsSample::level_of(3) == 0);  // INSERTING: OK
}
