// No motion before the robot is known (docs/SAFETY.md rules 6 and 9), on whole control cycles of
// the daemon in the test's process: no joint command before discovery had its time, none before
// an expected robot driver's joint states agree, the first one that pose exactly, and a robot
// found with its needle in the gel (a daemon restarted mid-insertion) is a FAULT that no reset
// clears while it stays there; and a reset whose fresh session cannot be built says why.
#include <memory>
#include <string>

#include <catch2/catch.hpp>

#include "control_loop_fixture.hpp"
#include "daemon/measured_robot.hpp"
#include "ipc/state.hpp"

using namespace needlesteer;
using Catch::Matchers::Contains;
using testing::LoopFixture;
using testing::small_scenario;

namespace {

// A driver's sample of the robot standing at q_rad, as the DDS input thread hands it over.
void measure(LoopFixture& run, const robot::JointVector& q_rad) {
  run.inputs.joint_state.publish({q_rad, 0, run.now_ns});
}

// Where the robot stands a fifth of the way along the default path (the needle 15 mm in the
// gel): an insertion run on a daemon of its own, without a driver.
robot::JointVector pose_in_gel() {
  LoopFixture run(small_scenario());
  run.ramp_setpoint(0.2 / 120.0);
  run.inputs.actions.push(ipc::Action::start);
  for (int k = 0; k < 200 && run.status.progress < 0.2; ++k) {
    run.cycle();
  }
  REQUIRE(run.state() == daemon::State::inserting);
  return run.commanded();
}

}  // namespace

TEST_CASE("No joint command before DDS discovery had its time, and START waits for it",
          "[safety][sanitize]") {
  LoopFixture run(small_scenario({"daemon.discovery_wait_s=0.5"}));  // 20 cycles
  run.send_setpoint(0.0);
  run.inputs.actions.push(ipc::Action::start);
  for (int k = 0; k < 20; ++k) {
    run.cycle();
    CHECK_FALSE(run.samples.send_command);
    CHECK(run.state() == daemon::State::ready);
  }
  CHECK_THAT(std::string(run.status.hold_reason), Contains("daemon.discovery_wait_s"));
  run.cycle();  // the wait is over: the START that waited is taken
  CHECK(run.samples.send_command);
  CHECK(run.state() == daemon::State::approach);
  CHECK(std::string(run.status.hold_reason).empty());
}

TEST_CASE("With a driver expected, no command until its samples agree, and the first is that pose",
          "[safety][sanitize]") {
  LoopFixture run(small_scenario({"daemon.expect_robot_driver=true"}));
  const robot::JointVector start = run.exchange.first().start().ik.q_rad;
  robot::JointVector standing = start;
  standing[0] += 0.3;  // the robot stands 0.3 rad away, the needle well outside the gel
  run.inputs.joint_state_writers = 1;
  run.send_setpoint(0.0);
  for (int k = 0; k < 10; ++k) {  // no sample yet: nothing sent, START refused
    run.inputs.actions.push(ipc::Action::start);
    run.cycle();
    CHECK_FALSE(run.samples.send_command);
    CHECK(run.state() == daemon::State::ready);
  }
  CHECK_THAT(std::string(run.status.hold_reason), Contains("daemon.expect_robot_driver"));
  // A driver publishing a default pose, then the real one: the run of agreeing samples restarts.
  measure(run, robot::JointVector::Zero());
  run.cycle();
  for (int k = 0; k < daemon::MeasuredRobot::kAgreeingSamples - 1; ++k) {
    measure(run, standing);
    run.cycle();
    CHECK_FALSE(run.samples.send_command);
  }
  measure(run, standing);
  run.cycle();
  REQUIRE(run.samples.send_command);
  CHECK(run.commanded() == standing);  // adopting it is no motion
  CHECK(std::string(run.status.hold_reason).empty());
  // START now approaches the start pose from where the robot stands, at limited speed.
  run.inputs.actions.push(ipc::Action::start);
  run.cycle();
  CHECK(run.state() == daemon::State::approach);
  CHECK((run.commanded() - standing).cwiseAbs().maxCoeff() < 0.01);
}

TEST_CASE("A robot found with the needle in the gel is not resumed: FAULT, and no command moves it",
          "[safety][sanitize]") {
  const robot::JointVector in_gel = pose_in_gel();
  // A fresh daemon (a restart after a SIGKILL mid-insertion) whose driver measures it there.
  const config::Scenario scenario = small_scenario({"daemon.expect_robot_driver=true"});
  LoopFixture run(scenario);
  REQUIRE(run.exchange.first().needle_in_gel(in_gel));
  CHECK_FALSE(run.exchange.first().needle_in_gel(run.exchange.first().start().ik.q_rad));
  run.inputs.joint_state_writers = 1;
  run.send_setpoint(0.0);
  for (int k = 0; k < 2 * daemon::MeasuredRobot::kAgreeingSamples; ++k) {
    measure(run, in_gel);
    run.cycle();
    CHECK((!run.samples.send_command || run.commanded() == in_gel));
  }
  REQUIRE(run.state() == daemon::State::fault);
  CHECK_THAT(std::string(run.status.fault_reason), Contains("needle in the gel"));
  // START is refused; a reset builds a fresh session, and the robot still there faults again.
  run.inputs.actions.push(ipc::Action::start);
  run.inputs.actions.push(ipc::Action::reset);
  for (int k = 0; k < 400 && run.state() == daemon::State::fault; ++k) {
    measure(run, in_gel);
    run.cycle();
    if (run.exchange.take_fresh_session_request()) {  // as the session loader thread does
      run.exchange.offer(std::make_unique<runtime::InsertionSession>(scenario));
    }
    CHECK(run.commanded() == in_gel);
  }
  for (int k = 0; k < 2 * daemon::MeasuredRobot::kAgreeingSamples; ++k) {
    measure(run, in_gel);
    run.cycle();
    CHECK(run.commanded() == in_gel);
  }
  CHECK(run.state() == daemon::State::fault);
  CHECK_THAT(std::string(run.status.fault_reason), Contains("needle in the gel"));
}

TEST_CASE(
    "A reset whose fresh session cannot be built is a FAULT with the reason, and may be retried",
    "[safety][sanitize]") {
  const config::Scenario scenario = small_scenario();
  LoopFixture run(scenario);
  run.inputs.actions.push(ipc::Action::abort);
  run.cycle();
  REQUIRE(run.state() == daemon::State::fault);
  run.inputs.actions.push(ipc::Action::reset);
  run.cycle();
  REQUIRE(run.exchange.take_fresh_session_request());
  // What the session loader does when the build throws (daemon/session_loader.cpp).
  run.exchange.fail_fresh_session("gel.mesh_file: cannot read \"gone.msh\"");
  run.cycle();
  CHECK(run.state() == daemon::State::fault);
  CHECK(std::string(run.status.fault_reason) ==
        "the reset failed: gel.mesh_file: cannot read \"gone.msh\"");
  // The reset is answered: another may be asked for, and a session built for it is taken.
  run.inputs.actions.push(ipc::Action::reset);
  run.cycle();
  REQUIRE(run.exchange.take_fresh_session_request());
  run.exchange.offer(std::make_unique<runtime::InsertionSession>(scenario));
  run.cycle();
  CHECK(run.state() == daemon::State::ready);
  CHECK(std::string(run.status.fault_reason).empty());
}
