// The DDS layer (ipc/): ROS 2 names, each topic's QoS at work, the fixed-size samples' round trip
// on loopback (the closed loop's measurements among them), the reader's checks, the stamps, and a
// bad configuration's message.
#include <catch2/catch.hpp>

#include <chrono>
#include <cmath>
#include <cstring>
#include <limits>
#include <thread>

#include "dds_test_domain.hpp"
#include "ipc/endpoint.hpp"
#include "ipc/measurement_samples.hpp"
#include "ipc/sample_checks.hpp"
#include "ipc/stamp.hpp"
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
  CHECK(type_name(setpoint.get()) == "needlesteer_msgs::msg::dds_::Setpoint_");
  const ipc::Reader<ipc::JointCommand> command(participant);
  CHECK(topic_name(command.get()) == "rt/needlesteer/joint_command");
  CHECK(type_name(command.get()) == "needlesteer_msgs::msg::dds_::JointCommand_");
  const ipc::Reader<ipc::TipError> tip(participant);
  CHECK(topic_name(tip.get()) == "rt/needlesteer/tip_error");
  CHECK(type_name(tip.get()) == "needlesteer_msgs::msg::dds_::TipError_");
}

TEST_CASE("A joint command crosses loopback unchanged", "[ipc]") {
  const ipc::Participant daemon(testing::test_dds_settings());
  const ipc::Participant client(testing::test_dds_settings());
  ipc::Writer<ipc::JointCommand> writer(daemon);
  ipc::Reader<ipc::JointCommand> reader(client);
  REQUIRE(wait_matched(writer, 1, &ipc::Writer<ipc::JointCommand>::matched_readers));

  ipc::JointCommand sent{};
  sent.stamp = {.sec_ = 12, .nanosec_ = 345};
  sent.sequence_number = 7;
  sent.state = 3;
  for (int i = 0; i < 6; ++i) {
    sent.position_rad[i] = 0.1 * i - 0.25;
    sent.velocity_rad_s[i] = -0.01 * i;
  }
  REQUIRE(writer.write(sent));
  ipc::JointCommand received{};
  REQUIRE(reader.wait_newest(received, 5s) == 1);
  CHECK(received.stamp.sec_ == 12);
  CHECK(received.stamp.nanosec_ == 345);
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

TEST_CASE("Stamps: seconds and nanoseconds of the wall clock, both ways", "[ipc]") {
  const ipc::Time stamp = ipc::to_stamp(1'765'000'000.123456789);
  CHECK(stamp.sec_ == 1'765'000'000);
  // A double holds the epoch's seconds to about 0.24 us: the nanoseconds round to within it.
  CHECK(std::abs(static_cast<double>(stamp.nanosec_) - 123'456'789.0) < 300.0);
  CHECK(ipc::stamp_s({.sec_ = 12, .nanosec_ = 500'000'000}) == 12.5);
  CHECK(ipc::to_stamp(12.5).nanosec_ == 500'000'000);
  // The wall clock: after 2025, and as stamp and seconds the same instant (within a second).
  const double now_s = ipc::wall_clock_s();
  CHECK(now_s > 1.7e9);
  CHECK(std::abs(ipc::stamp_s(ipc::wall_stamp()) - now_s) < 1.0);
}

TEST_CASE("The measurements' topics: ROS 2 names, a sensor stream's QoS, samples unchanged",
          "[ipc]") {
  const ipc::Participant plant(testing::test_dds_settings());
  const ipc::Participant daemon(testing::test_dds_settings());
  ipc::Writer<ipc::TipMeasurement> tip_writer(plant);
  ipc::Writer<ipc::MarkerMeasurement> marker_writer(plant);
  ipc::Reader<ipc::TipMeasurement> tip_reader(daemon);
  ipc::Reader<ipc::MarkerMeasurement> marker_reader(daemon);
  CHECK(topic_name(tip_writer.get()) == "rt/needlesteer/tip_measurement");
  CHECK(type_name(tip_writer.get()) == "needlesteer_msgs::msg::dds_::TipMeasurement_");
  CHECK(topic_name(marker_reader.get()) == "rt/needlesteer/marker_measurement");
  CHECK(type_name(marker_reader.get()) == "needlesteer_msgs::msg::dds_::MarkerMeasurement_");
  CHECK_FALSE(ipc::Topic<ipc::TipMeasurement>::qos.reliable);  // as joint_state: the newest counts
  CHECK_FALSE(ipc::Topic<ipc::MarkerMeasurement>::qos.transient_local);
  REQUIRE(wait_matched(tip_writer, 1, &ipc::Writer<ipc::TipMeasurement>::matched_readers));
  REQUIRE(wait_matched(marker_writer, 1, &ipc::Writer<ipc::MarkerMeasurement>::matched_readers));

  // fem's measurements to samples and back (ipc/measurement_samples.hpp), over loopback.
  const fem::TipMeasurement tip{1'765'000'000.25, {0.041, 0.03, 0.082}, {0.0, 0.6, -0.8}};
  fem::MarkerMeasurement markers;
  markers.t_s = 1'765'000'000.5;
  markers.count = 3;
  for (int i = 0; i < 3; ++i) {
    markers.p_W[static_cast<std::size_t>(i)] = {0.025 + 0.01 * i, 0.015, 0.1 - 1e-4 * i};
  }
  REQUIRE(tip_writer.write(ipc::to_sample(tip, 17)));
  REQUIRE(marker_writer.write(ipc::to_sample(markers, 18)));
  ipc::TipMeasurement tip_sample{};
  ipc::MarkerMeasurement marker_sample{};
  REQUIRE(tip_reader.wait_newest(tip_sample, 5s) == 1);
  REQUIRE(marker_reader.wait_newest(marker_sample, 5s) == 1);
  CHECK(tip_sample.sequence_number == 17);
  CHECK(marker_sample.sequence_number == 18);
  CHECK(marker_sample.count == 3);
  const fem::TipMeasurement tip_back = ipc::from_sample(tip_sample);
  CHECK(tip_back.t_s == Approx(tip.t_s).margin(1e-6));
  CHECK(tip_back.p_WTip == tip.p_WTip);
  CHECK(tip_back.u_WTip == tip.u_WTip);
  const fem::MarkerMeasurement markers_back = ipc::from_sample(marker_sample);
  CHECK(markers_back.t_s == Approx(markers.t_s).margin(1e-6));
  REQUIRE(markers_back.count == 3);
  for (std::size_t i = 0; i < 3; ++i) {
    CHECK(markers_back.p_W[i] == markers.p_W[i]);
  }
}

TEST_CASE("The reader's checks refuse measurements unstamped, not finite, far off or not unit",
          "[ipc]") {
  fem::FaultText reason;
  ipc::TipMeasurement tip =
      ipc::to_sample(fem::TipMeasurement{1'765'000'000.0, {0.04, 0.03, 0.09}, {0.0, 0.0, -1.0}}, 4);
  CHECK(ipc::accept_tip_measurement(tip, reason));
  const auto refused = [&](const ipc::TipMeasurement& sample) {
    const bool accepted = ipc::accept_tip_measurement(sample, reason);
    return accepted ? std::string("accepted") : std::string(reason.c_str());
  };
  ipc::TipMeasurement bad = tip;
  bad.stamp = {};
  CHECK(refused(bad) ==
        "tip_measurement 4 refused: stamp = 0 s 0 ns, not a wall-clock time (the time the reading "
        "describes, after the epoch)");
  bad.stamp = {.sec_ = 5, .nanosec_ = 1'000'000'000};  // not a valid nanosecond count
  CHECK_THAT(refused(bad), Contains("stamp = 5 s 1000000000 ns, not a wall-clock time"));
  bad = tip;
  bad.position_w_m[1] = std::numeric_limits<double>::quiet_NaN();
  CHECK(refused(bad) == "tip_measurement 4 refused: position's y = nan m, not finite");
  bad.position_w_m[1] = -std::numeric_limits<double>::infinity();
  CHECK(refused(bad) == "tip_measurement 4 refused: position's y = -inf m, not finite");
  bad.position_w_m[1] = 12.0;
  CHECK(refused(bad) ==
        "tip_measurement 4 refused: position is 12.000 m from the world origin, allowed within "
        "10 m");
  bad = tip;
  bad.direction_w[2] = -0.99;  // |u| = 0.99
  CHECK_THAT(refused(bad),
             Contains("direction = [0, 0, -0.99], length 0.99, allowed a unit vector"));
  bad.direction_w[2] = std::numeric_limits<double>::quiet_NaN();
  CHECK_THAT(refused(bad), Contains("length nan, allowed a unit vector"));
  bad.direction_w[2] = -1.0 + 5e-4;  // within the tolerance
  CHECK(refused(bad) == "accepted");

  ipc::MarkerMeasurement markers{};
  markers.stamp = tip.stamp;
  markers.sequence_number = 9;
  markers.count = 0;  // none tracked is a valid reading
  CHECK(ipc::accept_marker_measurement(markers, reason));
  markers.count = 8;
  CHECK(ipc::accept_marker_measurement(markers, reason));
  markers.count = 9;
  CHECK_FALSE(ipc::accept_marker_measurement(markers, reason));
  CHECK(std::string(reason.c_str()) == "marker_measurement 9 refused: count = 9, allowed 0 to 8");
  markers.count = 3;
  markers.positions_w_m[3 * 2 + 0] = std::numeric_limits<double>::infinity();
  CHECK_FALSE(ipc::accept_marker_measurement(markers, reason));
  CHECK(std::string(reason.c_str()) ==
        "marker_measurement 9 refused: marker 2's x = inf m, not "
        "finite");
  markers.count = 2;  // the bad one is past the count: not read
  CHECK(ipc::accept_marker_measurement(markers, reason));
  markers.stamp.sec_ = -3;
  CHECK_FALSE(ipc::accept_marker_measurement(markers, reason));
  CHECK_THAT(std::string(reason.c_str()), Contains("marker_measurement 9 refused: stamp = -3 s"));
}
