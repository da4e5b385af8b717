// needlesteerd's standard ROS 2 endpoints from outside (docs/DAEMON.md "From ROS 2"): their topic
// and type names on the wire, as DDS discovery shows them to any peer, and a robot driver's bad
// /joint_states refused with the reason while the robot is held still.
#include <catch2/catch.hpp>

#include <Eigen/Core>

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cstring>
#include <limits>
#include <map>
#include <set>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "ipc/endpoint.hpp"
#include "ipc/ros2_node_info.hpp"
#include "ipc/ros2_topics.hpp"
#include "run_program.hpp"
#include "running_daemon.hpp"

using namespace needlesteer;
using namespace std::chrono_literals;
using needlesteer::testing::client_settings;
using needlesteer::testing::RunningDaemon;
using needlesteer::testing::TemporaryFolder;
using needlesteer::testing::wait_status;

namespace {

using Endpoints = std::set<std::pair<std::string, std::string>>;   // topic, type
using Keys = std::map<std::string, std::array<std::uint8_t, 16>>;  // topic: the endpoint's GUID

// The endpoints of other participants that discovery reported on the built-in topic
// (DCPSPublication or DCPSSubscription) within `timeout`, once `expected` are all there.
Endpoints discovered(const ipc::Participant& participant, dds_entity_t builtin_topic,
                     const Endpoints& expected, std::chrono::seconds timeout,
                     Keys* keys = nullptr) {
  const ipc::Entity reader(
      ipc::checked(dds_create_reader(participant.get(), builtin_topic, nullptr, nullptr),
                   "DDS reader of the discovered endpoints"));
  dds_guid_t own{};
  ipc::checked(dds_get_guid(participant.get(), &own), "DDS participant GUID");
  Endpoints found;
  const auto until = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < until) {
    std::array<void*, 16> samples{};
    std::array<dds_sample_info_t, 16> infos{};
    const int n = dds_take(reader.get(), samples.data(), infos.data(), 16, 16);
    for (std::size_t i = 0; i < static_cast<std::size_t>(std::max(n, 0)); ++i) {
      const auto* endpoint = static_cast<const dds_builtintopic_endpoint_t*>(samples[i]);
      if (infos[i].valid_data && std::memcmp(&endpoint->participant_key, &own, sizeof own) != 0) {
        found.emplace(endpoint->topic_name, endpoint->type_name);
        if (keys != nullptr) {
          std::copy(std::begin(endpoint->key.v), std::end(endpoint->key.v),
                    (*keys)[endpoint->topic_name].begin());
        }
      }
    }
    if (n > 0) {
      dds_return_loan(reader.get(), samples.data(), n);
    }
    if (std::includes(found.begin(), found.end(), expected.begin(), expected.end())) {
      return found;
    }
    std::this_thread::sleep_for(20ms);
  }
  return found;
}

// Takes the reader's samples, each to `each`, every 10 ms until `done()` or `timeout`.
template <class Sample, class Each, class Done>
void take_until(ipc::Reader<Sample>& reader, const Each& each, const Done& done,
                std::chrono::milliseconds timeout) {
  const auto until = std::chrono::steady_clock::now() + timeout;
  while (!done() && std::chrono::steady_clock::now() < until) {
    std::this_thread::sleep_for(10ms);
    reader.take_each(each);
  }
}

// A sensor_msgs/JointState whose arrays point into the object.
struct StandardJointState {
  std::vector<std::string> names;
  std::vector<double> positions;
  std::vector<char*> name_pointers;
  std::string frame;
  ipc::ros2::JointState sample{};

  StandardJointState(std::vector<std::string> joint_names, std::vector<double> q)
      : names(std::move(joint_names)), positions(std::move(q)) {
    for (std::string& name : names) {
      name_pointers.push_back(name.data());
    }
    const auto count = [](const auto& v) { return static_cast<std::uint32_t>(v.size()); };
    sample.name_ = {count(names), count(names), name_pointers.data(), false};
    sample.position_ = {count(positions), count(positions), positions.data(), false};
    sample.header_.frame_id_ = frame.data();
  }
  StandardJointState(const StandardJointState&) = delete;
  StandardJointState& operator=(const StandardJointState&) = delete;
};

const std::vector<std::string> kNames{"joint_1", "joint_2", "joint_3",
                                      "joint_4", "joint_5", "joint_6"};

std::vector<double> joints_of(const ipc::JointCommand& command) {
  return {command.position_rad, command.position_rad + 6};
}

}  // namespace

TEST_CASE(
    "needlesteerd's standard endpoints: ROS 2's topic and type names on the wire, the node in "
    "ros_discovery_info",
    "[daemon][dds][ros2]") {
  const TemporaryFolder folder;
  RunningDaemon daemon(folder, {"feedback.mode=tip"});
  REQUIRE(daemon.wait_for("READY=1", 60s));
  const ipc::Participant peer(client_settings(daemon.domain));
  const Endpoints writers{
      {"rt/forward_position_controller/commands", "std_msgs::msg::dds_::Float64MultiArray_"},
      {"rt/needlesteer/joint_command", "needlesteer_msgs::msg::dds_::JointCommand_"},
      {"rt/robot_description", "std_msgs::msg::dds_::String_"},
      {"rt/diagnostics", "diagnostic_msgs::msg::dds_::DiagnosticArray_"}};
  const Endpoints readers{{"rt/joint_states", "sensor_msgs::msg::dds_::JointState_"},
                          {"rt/needlesteer/setpoint", "needlesteer_msgs::msg::dds_::Setpoint_"},
                          {"rt/needlesteer/tip_pose", "geometry_msgs::msg::dds_::PoseStamped_"}};
  Keys writer_keys;
  Keys reader_keys;
  const Endpoints published =
      discovered(peer, DDS_BUILTIN_TOPIC_DCPSPUBLICATION, writers, 10s, &writer_keys);
  const Endpoints subscribed =
      discovered(peer, DDS_BUILTIN_TOPIC_DCPSSUBSCRIPTION, readers, 10s, &reader_keys);
  for (const auto& endpoint : writers) {
    INFO(endpoint.first << " " << endpoint.second);
    CHECK(published.count(endpoint) == 1);
  }
  for (const auto& endpoint : readers) {
    INFO(endpoint.first << " " << endpoint.second);
    CHECK(subscribed.count(endpoint) == 1);
  }
  // A joint_trajectory_controller's topic only when that interface is chosen; the markers'
  // only when the loop closes on them too.
  for (const auto& [topic, type] : published) {
    CHECK(topic != "rt/joint_trajectory_controller/joint_trajectory");
  }
  for (const auto& [topic, type] : subscribed) {
    CHECK(topic != "rt/needlesteer/gel_markers");
  }
  // ros_discovery_info: the node /needlesteerd and its endpoints, by their GUIDs (Humble's gid).
  ipc::Reader<ipc::ros2::ParticipantEntitiesInfo> graph(
      peer, {"ros_discovery_info", &rmw_dds_common_msg_dds__ParticipantEntitiesInfo__desc,
             ipc::ros2::kDiscoveryInfo});
  std::set<std::array<std::uint8_t, 16>> node_readers;
  std::set<std::array<std::uint8_t, 16>> node_writers;
  std::string node;
  const auto gids = [](const dds_sequence_rmw_dds_common_msg_dds__Gid_& seq, auto& into) {
    for (std::uint32_t k = 0; k < seq._length; ++k) {
      std::array<std::uint8_t, 16> guid{};
      std::copy(seq._buffer[k].data_, seq._buffer[k].data_ + 16, guid.begin());
      CHECK(std::all_of(seq._buffer[k].data_ + 16, seq._buffer[k].data_ + 24,
                        [](std::uint8_t b) { return b == 0; }));
      into.insert(guid);
    }
  };
  take_until(
      graph,
      [&](const ipc::ros2::ParticipantEntitiesInfo& info) {
        if (info.node_entities_info_seq_._length == 1) {
          const auto& entities = info.node_entities_info_seq_._buffer[0];
          node = std::string(entities.node_namespace_) + "|" + entities.node_name_;
          gids(entities.reader_gid_seq_, node_readers);
          gids(entities.writer_gid_seq_, node_writers);
        }
      },
      [&] { return !node.empty(); }, 2s);
  CHECK(node == "/|needlesteerd");
  CHECK(node_writers.count(writer_keys["rt/forward_position_controller/commands"]) == 1);
  CHECK(node_writers.count(writer_keys["rt/needlesteer/joint_command"]) == 1);
  CHECK(node_readers.count(reader_keys["rt/joint_states"]) == 1);
  CHECK(node_readers.count(reader_keys["rt/needlesteer/setpoint"]) == 1);
  CHECK(daemon.process.terminate() == 0);
}

TEST_CASE(
    "needlesteerd's /robot_description and /diagnostics: the URDF for a late RViz, the "
    "state once a second",
    "[daemon][dds][ros2]") {
  const TemporaryFolder folder;
  RunningDaemon daemon(folder, {});
  REQUIRE(daemon.wait_for("READY=1", 60s));
  const ipc::Participant peer(client_settings(daemon.domain));
  // A late RViz gets the robot's URDF (transient local): `needlesteer urdf`'s.
  ipc::Reader<ipc::ros2::String> description(
      peer, ipc::ros2::topic<ipc::ros2::String>("rt/robot_description", ipc::ros2::kLatched));
  std::string urdf;
  take_until(
      description, [&](const ipc::ros2::String& text) { urdf = text.data_; },
      [&] { return !urdf.empty(); }, 2s);
  const auto expected = testing::run_program(testing::kTool + " urdf");
  REQUIRE(expected.status == 0);
  CHECK(urdf == expected.out);
  CHECK_THAT(urdf, Catch::Matchers::Contains("<joint name=\"joint_6\" type=\"revolute\">"));
  // /diagnostics once a second: READY is OK.
  ipc::Reader<ipc::ros2::DiagnosticArray> diagnostics(
      peer, ipc::ros2::topic<ipc::ros2::DiagnosticArray>("rt/diagnostics", ipc::ros2::kStream));
  std::string message;
  int level = -1;
  take_until(
      diagnostics,
      [&](const ipc::ros2::DiagnosticArray& array) {
        if (array.status_._length == 1) {
          message = array.status_._buffer[0].message_;
          level = array.status_._buffer[0].level_;
        }
      },
      [&] { return !message.empty(); }, 3s);
  CHECK(message == "READY");
  CHECK(level == 0);
  CHECK(daemon.process.terminate() == 0);
}

TEST_CASE(
    "needlesteerd: standard joint states with a joint missing, a NaN or unequal arrays, or beside "
    "the native ones, are refused with the reason, the robot held still",
    "[daemon][dds][ros2][safety]") {
  const TemporaryFolder folder;
  RunningDaemon daemon(folder, {});
  REQUIRE(daemon.wait_for("READY=1", 60s));
  const ipc::Participant driver(client_settings(daemon.domain));
  ipc::Writer<ipc::ros2::JointState> standard(
      driver, ipc::ros2::topic<ipc::ros2::JointState>("rt/joint_states", ipc::ros2::kStream));
  ipc::Writer<ipc::JointState> native(driver);
  ipc::Reader<ipc::JointCommand> commands(driver);
  ipc::Reader<ipc::Status> statuses(driver);
  const auto until = std::chrono::steady_clock::now() + 10s;
  while ((standard.matched_readers() == 0 || native.matched_readers() == 0 ||
          statuses.matched_writers() == 0) &&
         std::chrono::steady_clock::now() < until) {
    std::this_thread::sleep_for(5ms);
  }
  ipc::JointCommand hold{};
  REQUIRE(commands.wait_newest(hold, 2s) > 0);
  const std::vector<double> q = joints_of(hold);
  // Every command from now on: the hold, unchanged.
  std::atomic<bool> attacked{false};
  int held = 0;
  int moved = 0;
  std::thread watch([&] {
    while (!attacked.load()) {
      ipc::JointCommand command{};
      if (commands.wait_newest(command, 50ms) > 0) {
        (joints_of(command) == q ? held : moved) += 1;
      }
    }
  });

  std::uint32_t refused = 0;
  // Each sample judged before the next is sent; the status's reason is the last refusal's.
  const auto refusal = [&](const auto& sample, auto& writer) {
    writer.write(sample);
    const std::uint32_t count = ++refused;
    return wait_status(
        statuses, [count](const ipc::Status& s) { return s.rejected_sample_count >= count; }, 5s);
  };
  const StandardJointState missing({"joint_1", "joint_2", "joint_3", "joint_5", "joint_6"},
                                   {q[0], q[1], q[2], q[4], q[5]});
  CHECK_THAT(std::string(refusal(missing.sample, standard).rejected_sample_reason),
             Catch::Matchers::Equals(
                 "joint_states refused: no joint 'joint_4' among its 5 names (ros2.joint_names)"));
  std::vector<double> nan_q = q;
  nan_q[1] = std::numeric_limits<double>::quiet_NaN();
  const StandardJointState nan(kNames, nan_q);
  CHECK_THAT(std::string(refusal(nan.sample, standard).rejected_sample_reason),
             Catch::Matchers::Equals("joint_states refused: joint 2 = nan rad, not finite"));
  const StandardJointState unequal(kNames, {q[0], q[1], q[2], q[3], q[4]});
  CHECK_THAT(std::string(refusal(unequal.sample, standard).rejected_sample_reason),
             Catch::Matchers::StartsWith("joint_states refused: 6 names, 5 positions"));
  // A valid standard state, then a native one at once: two sources, the second refused.
  const StandardJointState valid(kNames, q);
  standard.write(valid.sample);
  ipc::JointState native_state{};
  std::copy(q.begin(), q.end(), native_state.position_rad);
  CHECK_THAT(std::string(refusal(native_state, native).rejected_sample_reason),
             Catch::Matchers::StartsWith(
                 "joint states on both rt/needlesteer/joint_state and rt/joint_states: one source "
                 "of the robot's state at a time"));
  attacked = true;
  watch.join();
  CHECK(held > 10);
  CHECK(moved == 0);
  CHECK(daemon.process.terminate() == 0);
}

TEST_CASE(
    "needlesteerd: another writer of the ROS 2 controller's commands is a second controller: "
    "no command on either topic",
    "[daemon][dds][ros2][safety]") {
  const TemporaryFolder folder;
  RunningDaemon daemon(folder, {});
  REQUIRE(daemon.wait_for("READY=1", 60s));
  const ipc::Participant teleoperation(client_settings(daemon.domain));
  const ipc::TopicSpec topic = ipc::ros2::topic<ipc::ros2::Float64MultiArray>(
      "rt/forward_position_controller/commands", ipc::ros2::kStream);
  ipc::Reader<ipc::ros2::Float64MultiArray> standard(teleoperation, topic);
  ipc::Reader<ipc::JointCommand> native(teleoperation);
  ipc::Reader<ipc::Status> statuses(teleoperation);
  int before = 0;
  for (int k = 0; k < 50 && before == 0; ++k) {
    std::this_thread::sleep_for(20ms);
    before += standard.take_each([](const auto&) {});
  }
  CHECK(before > 0);  // the daemon commands the controller
  {
    ipc::Writer<ipc::ros2::Float64MultiArray> writer(teleoperation, topic);
    const ipc::Status status = wait_status(
        statuses, [](const ipc::Status& s) { return s.state == 6; }, 10s);  // FAULT
    CHECK_THAT(std::string(status.fault_reason),
               Catch::Matchers::StartsWith("another controller commands this robot: a writer "
                                           "without identity"));
    std::this_thread::sleep_for(200ms);  // the commands on the way drained
    standard.take_each([](const auto&) {});
    native.take_each([](const auto&) {});
    std::this_thread::sleep_for(500ms);
    CHECK(standard.take_each([](const auto&) {}) == 0);
    CHECK(native.take_each([](const auto&) {}) == 0);
  }
  CHECK(daemon.process.terminate() == 0);
}

namespace {

double stamp_s(const ipc::Time& stamp) { return stamp.sec_ + 1e-9 * stamp.nanosec_; }

using PointsByStamp = std::map<double, Eigen::Vector3d>;

// The tip errors' tips the reader has, by their stamps.
void take_tips(ipc::Reader<ipc::TipError>& tips, PointsByStamp& by_stamp) {
  tips.take_each([&](const ipc::TipError& tip) {
    by_stamp[stamp_s(tip.stamp)] = Eigen::Map<const Eigen::Vector3d>(tip.tip_w_m);
  });
}

// Each point drawn at a tip error's stamp is that tip error's tip, to the bit: how many were.
int same_as_tips(const PointsByStamp& points, const PointsByStamp& tip_errors) {
  int compared = 0;
  for (const auto& [stamp, p] : points) {
    if (const auto tip = tip_errors.find(stamp); tip != tip_errors.end()) {
      CHECK((tip->second - p).norm() == 0.0);
      ++compared;
    }
  }
  return compared;
}

}  // namespace

TEST_CASE(
    "needlesteerd's /tf and /tf_static: the gel, the needle's base and tip and the target, "
    "children of the world, the tip the tip error's",
    "[daemon][dds][ros2]") {
  const TemporaryFolder folder;
  RunningDaemon daemon(folder, {});
  REQUIRE(daemon.wait_for("READY=1", 60s));
  const ipc::Participant peer(client_settings(daemon.domain));
  ipc::Reader<ipc::ros2::TFMessage> statics(
      peer, ipc::ros2::topic<ipc::ros2::TFMessage>("rt/tf_static", ipc::ros2::kLatched));
  ipc::Reader<ipc::ros2::TFMessage> transforms(
      peer, ipc::ros2::topic<ipc::ros2::TFMessage>("rt/tf", ipc::ros2::kTf));
  ipc::Reader<ipc::TipError> tips(peer);
  std::map<std::string, std::pair<std::string, Eigen::Vector3d>> frames;  // child: parent, p
  PointsByStamp tf_tips;
  PointsByStamp tip_errors;
  const auto take = [&](const ipc::ros2::TFMessage& message) {
    for (std::uint32_t k = 0; k < message.transforms_._length; ++k) {
      const auto& t = message.transforms_._buffer[k];
      const Eigen::Vector3d p(t.transform_.translation_.x_, t.transform_.translation_.y_,
                              t.transform_.translation_.z_);
      frames[t.child_frame_id_] = {t.header_.frame_id_, p};
      if (std::string(t.child_frame_id_) == "needle_tip") {
        tf_tips[stamp_s(t.header_.stamp_)] = p;
      }
    }
  };
  for (int k = 0; k < 100 && (tf_tips.size() < 10 || frames.size() < 4); ++k) {
    std::this_thread::sleep_for(20ms);
    statics.take_each(take);
    transforms.take_each(take);
    take_tips(tips, tip_errors);
  }
  for (const char* child : {"gel", "needle_base", "needle_tip", "target"}) {
    INFO(child);
    REQUIRE(frames.count(child) == 1);
    CHECK(frames[child].first == "world");  // one tree, rooted where the URDF's is
  }
  // The default gel's pose (gel.position_m).
  CHECK((frames["gel"].second - Eigen::Vector3d(0.26, -0.03, 0.0)).norm() < 1e-12);
  CHECK(same_as_tips(tf_tips, tip_errors) >= 5);
  CHECK(daemon.process.terminate() == 0);
}

namespace {

Eigen::Vector3d vector_of(const geometry_msgs_msg_dds__Point_& p) { return {p.x_, p.y_, p.z_}; }

// A nav_msgs/Path whose poses point into the object.
struct StandardPath {
  std::string frame;
  std::vector<geometry_msgs_msg_dds__PoseStamped_> poses;
  ipc::ros2::Path sample{};

  StandardPath(std::string frame_id, const std::vector<Eigen::Vector3d>& points)
      : frame(std::move(frame_id)), poses(points.size()) {
    for (std::size_t i = 0; i < points.size(); ++i) {
      poses[i].header_.frame_id_ = frame.data();
      poses[i].pose_.position_ = {points[i].x(), points[i].y(), points[i].z()};
      poses[i].pose_.orientation_.w_ = 1.0;
    }
    const auto count = static_cast<std::uint32_t>(poses.size());
    sample.header_.frame_id_ = frame.data();
    sample.poses_ = {count, count, poses.data(), false};
  }
  StandardPath(const StandardPath&) = delete;
  StandardPath& operator=(const StandardPath&) = delete;
};

}  // namespace

TEST_CASE(
    "needlesteerd's live view: the MarkerArray's needle ends at the tip error's tip, the path "
    "taken from a nav_msgs/Path in the gel frame and drawn, a path in an unknown frame refused",
    "[daemon][dds][ros2]") {
  const TemporaryFolder folder;
  RunningDaemon daemon(folder, {});
  REQUIRE(daemon.wait_for("READY=1", 60s));
  const ipc::Participant peer(client_settings(daemon.domain));
  ipc::Reader<ipc::ros2::MarkerArray> markers(
      peer, ipc::ros2::topic<ipc::ros2::MarkerArray>("rt/needlesteer/markers", ipc::ros2::kStream));
  ipc::Reader<ipc::ros2::Path> paths(
      peer, ipc::ros2::topic<ipc::ros2::Path>("rt/needlesteer/path", ipc::ros2::kStream));
  ipc::Reader<ipc::TipError> tips(peer);
  PointsByStamp needle_tips;
  PointsByStamp tip_errors;
  std::map<std::string, int> namespaces;  // of the last array: how many markers
  std::size_t outline_points = 0;
  const auto take_markers = [&](const ipc::ros2::MarkerArray& array) {
    namespaces.clear();
    for (std::uint32_t k = 0; k < array.markers_._length; ++k) {
      const ipc::ros2::Marker& marker = array.markers_._buffer[k];
      ++namespaces[marker.ns_];
      if (std::string(marker.ns_) == "needle" && marker.points_._length > 0) {
        needle_tips[stamp_s(marker.header_.stamp_)] =
            vector_of(marker.points_._buffer[marker.points_._length - 1]);
      }
      if (std::string(marker.ns_) == "gel") {
        outline_points = marker.points_._length;
      }
    }
  };
  // Every tip error (40 Hz) and every view (10 Hz) for two seconds.
  for (int k = 0; k < 400; ++k) {
    std::this_thread::sleep_for(5ms);
    take_tips(tips, tip_errors);
    markers.take_each(take_markers);
  }
  CHECK(namespaces == std::map<std::string, int>{
                          {"needle", 1}, {"path", 1}, {"target", 1}, {"obstacles", 1}, {"gel", 1}});
  CHECK(outline_points > 24);  // the box's twelve edges, each a few cells long, two points a cell

  CHECK(needle_tips.size() >= 10);
  CHECK(same_as_tips(needle_tips, tip_errors) >= 10);

  // A path in the gel frame: 50 mm straight down, 12 mm beside the default's obstacle.
  ipc::Writer<ipc::ros2::Path> planned(
      peer, ipc::ros2::topic<ipc::ros2::Path>("rt/needlesteer/planned_path", ipc::ros2::kStream));
  ipc::Reader<ipc::Status> statuses(peer);
  const auto until = std::chrono::steady_clock::now() + 10s;
  while (planned.matched_readers() == 0 && std::chrono::steady_clock::now() < until) {
    std::this_thread::sleep_for(5ms);
  }
  const std::vector<Eigen::Vector3d> points_G{
      {0.048, 0.030, 0.100}, {0.048, 0.030, 0.075}, {0.048, 0.030, 0.050}};
  const StandardPath path("gel", points_G);
  planned.write(path.sample);
  const ipc::Status loaded = wait_status(
      statuses, [](const ipc::Status& s) { return s.trajectory_sequence_number == 0x80000000U; },
      30s);
  INFO("trajectory_error: " << loaded.trajectory_error
                            << "; refused: " << loaded.rejected_sample_reason);
  REQUIRE(loaded.trajectory_sequence_number == 0x80000000U);
  CHECK(loaded.path_length_m == Approx(0.05).margin(1e-9));
  // Drawn in the world (the default gel stands at [0.26, -0.03, 0]), from its entry to its end.
  const Eigen::Vector3d p_WG(0.26, -0.03, 0.0);
  std::vector<Eigen::Vector3d> drawn;
  take_until(
      paths,
      [&](const ipc::ros2::Path& sample) {
        drawn.clear();
        for (std::uint32_t k = 0; k < sample.poses_._length; ++k) {
          drawn.push_back(vector_of(sample.poses_._buffer[k].pose_.position_));
        }
      },
      [&] { return !drawn.empty() && (drawn.back() - (p_WG + points_G.back())).norm() < 1e-9; },
      3s);
  REQUIRE(drawn.size() >= 2);
  CHECK((drawn.front() - (p_WG + points_G.front())).norm() < 1e-9);
  CHECK((drawn.back() - (p_WG + points_G.back())).norm() < 1e-9);

  // A path in a frame the daemon does not know: refused with the reason, the path in use kept.
  const StandardPath elsewhere("map", points_G);
  planned.write(elsewhere.sample);
  const ipc::Status refused = wait_status(
      statuses, [](const ipc::Status& s) { return s.rejected_sample_count > 0; }, 5s);
  CHECK_THAT(std::string(refused.rejected_sample_reason),
             Catch::Matchers::Equals("planned_path 2147483649 refused: frame_id 'map', allowed "
                                     "'world' (the world) or 'gel' (the gel)"));
  CHECK(refused.trajectory_sequence_number == 0x80000000U);
  CHECK(daemon.process.terminate() == 0);
}
