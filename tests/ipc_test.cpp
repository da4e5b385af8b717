// The DDS layer (ipc/): ROS 2 names, each topic's QoS at work, the fixed-size samples' round trip
// on loopback, and a bad configuration's message.
#include <catch2/catch.hpp>

#include <chrono>
#include <cstring>
#include <limits>
#include <thread>

#include "dds_test_domain.hpp"
#include "ipc/endpoint.hpp"
#include "ipc/sample_checks.hpp"
#include "robot/serial_chain.hpp"

using namespace needlesteer;
using Catch::Matchers::Contains;
using namespace std::chrono_literals;

namespace {

// Discovery on loopback takes a few milliseconds; a second is far more than it needs.
template <class Endpoint>
bool wait_matched(const Endpoint& endpoint, int count, int (Endpoint::*matched)() const) {
  const auto until = std::chrono::steady_clock::now() + 5s;
  while ((endpoint.*matched)() < count) {
    if (std::chrono::steady_clock::now() > until) {
      return false;
    }
    std::this_thread::sleep_for(1ms);
  }
  return true;
}

std::string topic_name(dds_entity_t endpoint) {
  std::array<char, 128> name{};
  dds_get_name(dds_get_topic(endpoint), name.data(), name.size());
  return name.data();
}

std::string type_name(dds_entity_t endpoint) {
  std::array<char, 128> name{};
  dds_get_type_name(dds_get_topic(endpoint), name.data(), name.size());
  return name.data();
}

}  // namespace

TEST_CASE("Topics and types are named as ROS 2 names them", "[ipc]") {
  const ipc::Participant participant(testing::test_dds_settings());
  const ipc::Writer<ipc::Setpoint> setpoint(participant);
  CHECK(topic_name(setpoint.get()) == "rt/needlesteer/setpoint");
  CHECK(type_name(setpoint.get()) == "needlesteer::msg::dds_::Setpoint_");
  const ipc::Reader<ipc::JointCommand> command(participant);
  CHECK(topic_name(command.get()) == "rt/needlesteer/joint_command");
  CHECK(type_name(command.get()) == "needlesteer::msg::dds_::JointCommand_");
  const ipc::Reader<ipc::TipError> tip(participant);
  CHECK(topic_name(tip.get()) == "rt/needlesteer/tip_error");
  CHECK(type_name(tip.get()) == "needlesteer::msg::dds_::TipError_");
}

TEST_CASE("A joint command crosses loopback unchanged", "[ipc]") {
  const ipc::Participant daemon(testing::test_dds_settings());
  const ipc::Participant client(testing::test_dds_settings());
  ipc::Writer<ipc::JointCommand> writer(daemon);
  ipc::Reader<ipc::JointCommand> reader(client);
  REQUIRE(wait_matched(writer, 1, &ipc::Writer<ipc::JointCommand>::matched_readers));

  ipc::JointCommand sent{};
  sent.stamp = {.sec = 12, .nanosec = 345};
  sent.sequence_number = 7;
  sent.state = 3;
  for (int i = 0; i < 6; ++i) {
    sent.position_rad[i] = 0.1 * i - 0.25;
    sent.velocity_rad_s[i] = -0.01 * i;
  }
  REQUIRE(writer.write(sent));
  ipc::JointCommand received{};
  REQUIRE(reader.wait_newest(received, 5s) == 1);
  CHECK(received.stamp.sec == 12);
  CHECK(received.stamp.nanosec == 345);
  CHECK(received.sequence_number == 7);
  CHECK(received.state == 3);
  for (int i = 0; i < 6; ++i) {
    CHECK(received.position_rad[i] == sent.position_rad[i]);
    CHECK(received.velocity_rad_s[i] == sent.velocity_rad_s[i]);
  }
}

TEST_CASE("The trajectory and the status reach a subscriber that joins late", "[ipc]") {
  const ipc::Participant daemon(testing::test_dds_settings());
  ipc::Writer<ipc::Trajectory> trajectory(daemon);
  ipc::Writer<ipc::Status> status(daemon);
  ipc::Trajectory path{};
  path.sequence_number = 1;
  path.point_count = 2;
  path.points_g_m[5] = 0.025;
  REQUIRE(trajectory.write(path));
  path.sequence_number = 2;  // keep-last 1: only this one is kept for late joiners
  REQUIRE(trajectory.write(path));
  ipc::Status state{};
  state.state = 6;
  std::strncpy(state.fault_reason, "the needle would yield", sizeof state.fault_reason - 1);
  REQUIRE(status.write(state));

  // Transient-local, keep-last 1: a subscriber created afterwards gets the last sample.
  const ipc::Participant client(testing::test_dds_settings());
  ipc::Reader<ipc::Trajectory> late_trajectory(client);
  ipc::Reader<ipc::Status> late_status(client);
  ipc::Trajectory got{};
  REQUIRE(late_trajectory.wait_newest(got, 5s) == 1);
  CHECK(got.sequence_number == 2);
  CHECK(got.point_count == 2);
  CHECK(got.points_g_m[5] == 0.025);
  ipc::Status got_state{};
  REQUIRE(late_status.wait_newest(got_state, 5s) == 1);
  CHECK(std::string(got_state.fault_reason) == "the needle would yield");

  // The joint commands are volatile: a late subscriber gets nothing of the past.
  ipc::Writer<ipc::JointCommand> command(daemon);
  REQUIRE(command.write(ipc::JointCommand{}));
  ipc::Reader<ipc::JointCommand> late_command(client);
  ipc::JointCommand none{};
  CHECK(late_command.wait_newest(none, 200ms) == 0);
}

TEST_CASE("A configuration Cyclone DDS rejects is reported with the configuration", "[ipc]") {
  ipc::DdsSettings settings = testing::test_dds_settings();
  settings.config =
      "<CycloneDDS><Domain><General><Interfaces><NetworkInterface name=\"no-such-nic0\"/>"
      "</Interfaces></General></Domain></CycloneDDS>";
  CHECK_THROWS_WITH(ipc::Participant(settings), Contains("DDS domain") && Contains("no-such-nic0"));
}

TEST_CASE("The reader's checks refuse what is not finite or out of range, saying why", "[ipc]") {
  fem::FaultText reason;
  ipc::Setpoint setpoint{};
  setpoint.sequence_number = 7;
  for (const double c : {0.0, 0.5, 1.0}) {
    setpoint.progress = c;
    CHECK(ipc::accept_setpoint(setpoint, reason));
  }
  for (const double c : {std::numeric_limits<double>::infinity(), 2.0, 1e308, -1e-9,
                         std::numeric_limits<double>::quiet_NaN()}) {
    setpoint.progress = c;
    CHECK_FALSE(ipc::accept_setpoint(setpoint, reason));
  }
  CHECK(std::string(reason.c_str()) == "setpoint 7 refused: progress = nan, allowed [0, 1]");

  const robot::JointLimits limits = robot::SerialChain::rv1a().limits();
  ipc::JointState state{};
  state.position_rad[2] = 1.5;  // joint 3's range is [60, 155] deg
  CHECK(ipc::accept_joint_state(state, limits, 0.05, reason));
  state.position_rad[4] = std::numeric_limits<double>::quiet_NaN();
  CHECK_FALSE(ipc::accept_joint_state(state, limits, 0.05, reason));
  CHECK(std::string(reason.c_str()) == "joint_state refused: joint 5 = nan rad, not finite");
  state.position_rad[4] = 0.0;
  state.position_rad[2] = 0.9;
  CHECK_FALSE(ipc::accept_joint_state(state, limits, 0.05, reason));
  CHECK_THAT(std::string(reason.c_str()),
             Catch::Matchers::Contains("joint 3 = 0.90000 rad, allowed [0.99720, 2.75526] rad"));

  ipc::Command command{};
  command.action = 5;
  CHECK(ipc::accept_command(command, reason));
  command.action = 0;
  CHECK_FALSE(ipc::accept_command(command, reason));

  ipc::Trajectory trajectory{};
  trajectory.sequence_number = 3;
  trajectory.point_count = 65;
  CHECK_FALSE(ipc::accept_trajectory(trajectory, reason));
  CHECK(std::string(reason.c_str()) == "trajectory 3 refused: point_count = 65, allowed 2 to 64");
  trajectory.point_count = 2;
  CHECK(ipc::accept_trajectory(trajectory, reason));
  trajectory.points_g_m[4] = std::numeric_limits<double>::infinity();
  CHECK_FALSE(ipc::accept_trajectory(trajectory, reason));
  CHECK(std::string(reason.c_str()) == "trajectory 3 refused: point 1's y = inf m, not finite");
}

TEST_CASE("The robot's namespace is in every topic's name, and must be a ROS 2 name", "[ipc]") {
  ipc::DdsSettings settings = testing::test_dds_settings();
  settings.robot_namespace = "lab/arm_2";
  const ipc::Participant participant(settings);
  CHECK(participant.topic_name("needlesteer/setpoint") == "rt/lab/arm_2/needlesteer/setpoint");
  for (const char* bad : {"2arm", "arm/", "/arm", "arm-2", "a//b"}) {
    settings.robot_namespace = bad;
    CHECK_THROWS_AS(ipc::Participant(settings), ipc::DdsError);
  }
}
