// needlesteerd's standard ROS 2 endpoints from outside (docs/DAEMON.md "From ROS 2"): their topic
// and type names on the wire, as DDS discovery shows them to any peer, and a robot driver's bad
// /joint_states refused with the reason while the robot is held still.
#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cstring>
#include <limits>
#include <set>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "ipc/endpoint.hpp"
#include "ipc/ros2_topics.hpp"
#include "running_daemon.hpp"

using namespace needlesteer;
using namespace std::chrono_literals;
using needlesteer::testing::client_settings;
using needlesteer::testing::RunningDaemon;
using needlesteer::testing::TemporaryFolder;
using needlesteer::testing::wait_status;

namespace {

using Endpoints = std::set<std::pair<std::string, std::string>>;  // topic, type

// The endpoints of other participants that discovery reported on the built-in topic
// (DCPSPublication or DCPSSubscription) within `timeout`, once `expected` are all there.
Endpoints discovered(const ipc::Participant& participant, dds_entity_t builtin_topic,
                     const Endpoints& expected, std::chrono::seconds timeout) {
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

TEST_CASE("needlesteerd's standard endpoints: ROS 2's topic and type names on the wire",
          "[daemon][dds][ros2]") {
  const TemporaryFolder folder;
  RunningDaemon daemon(folder, {"feedback.mode=tip"});
  REQUIRE(daemon.wait_for("READY=1", 60s));
  const ipc::Participant peer(client_settings(daemon.domain));
  const Endpoints writers{
      {"rt/forward_position_controller/commands", "std_msgs::msg::dds_::Float64MultiArray_"}};
  const Endpoints readers{{"rt/joint_states", "sensor_msgs::msg::dds_::JointState_"},
                          {"rt/needlesteer/tip_pose", "geometry_msgs::msg::dds_::PoseStamped_"}};
  const Endpoints published = discovered(peer, DDS_BUILTIN_TOPIC_DCPSPUBLICATION, writers, 10s);
  const Endpoints subscribed = discovered(peer, DDS_BUILTIN_TOPIC_DCPSSUBSCRIPTION, readers, 10s);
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
