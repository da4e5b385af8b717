// The DDS layer (ipc/): ROS 2 names, each topic's QoS at work, the fixed-size samples' round trip
// on loopback, and a bad configuration's message.
#include <catch2/catch.hpp>

#include <chrono>
#include <cstring>
#include <thread>

#include "dds_test_domain.hpp"
#include "ipc/endpoint.hpp"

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
