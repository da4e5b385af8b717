// The guards of docs/SAFETY.md on whole control cycles of the daemon, in the test's process: the
// command guard and the approach on their own; then no NaN measurement becomes a command, a new
// start pose is approached at limited speed, a setpoint jump is rate-limited and counted, DONE
// only at the path's end, one controller per robot, a driver gone before an insertion, and (closed
// loop) no fresh tip measurement is HOLD.
#include <chrono>
#include <cmath>
#include <limits>
#include <string>
#include <thread>
#include <vector>

#include <catch2/catch.hpp>

#include "config/start_pose.hpp"
#include "control_loop_fixture.hpp"
#include "ipc/stamp.hpp"
#include "ipc/state.hpp"
#include "motion_bounds.hpp"
#include "robot/serial_chain.hpp"
#include "runtime/command_guard.hpp"
#include "runtime/joint_approach.hpp"

using namespace needlesteer;
using Catch::Matchers::Contains;
using testing::LoopFixture;
using testing::MotionBounds;
using testing::small_scenario;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
const robot::JointLimits kLimits = robot::SerialChain::rv1a().limits();
constexpr double kPeriod_s = 0.025;

// The simple scenario's path moved 20 mm along x: another entry point, another start pose.
const char* const kMovedPath =
    "trajectory.points_m=[[0.060, 0.030, 0.100], [0.061, 0.030, 0.085], [0.063, 0.030, 0.070], "
    "[0.066, 0.030, 0.055]]";

robot::JointVector mid_range() { return kLimits.middle(); }

}  // namespace

TEST_CASE("A command that is not finite, outside the joint limits or too fast is not sent",
          "[safety][sanitize]") {
  runtime::CommandGuard guard(kLimits, kPeriod_s, mid_range());
  fem::FaultText reason;
  const robot::JointVector zero = robot::JointVector::Zero();
  robot::JointVector q = mid_range();
  q[2] = kNaN;
  CHECK_FALSE(guard.admit(q, zero, reason));
  CHECK_THAT(std::string(reason.c_str()), Contains("not finite (joint 3: nan rad"));
  q = mid_range();
  q[0] = kLimits.upper_rad[0] + 1e-6;
  CHECK_FALSE(guard.admit(q, zero, reason));
  CHECK_THAT(std::string(reason.c_str()), Contains("joint 1's command 2.617995 rad is outside"));
  // Joint 3 at 135 deg/s: 0.0589 rad in a period is its speed limit, a step of 0.06 over it.
  q = mid_range();
  q[2] += 0.06;
  CHECK_FALSE(guard.admit(q, zero, reason));
  CHECK_THAT(std::string(reason.c_str()), Contains("joint 3's command would move at 2.4000 rad/s"));
  CHECK(guard.last_q_rad() == mid_range());  // nothing refused was taken
  // From rest, a step of a_max dt^2 is the acceleration limit: just inside passes, just over not.
  const double largest_rad = kLimits.acceleration_max_rad_s2[1] * kPeriod_s * kPeriod_s;
  q = mid_range();
  q[1] += 0.999 * largest_rad;
  CHECK(guard.admit(q, zero, reason));
  q[1] += 0.999 * largest_rad + 1.01 * largest_rad;  // the speed doubled and a bit more
  CHECK_FALSE(guard.admit(q, zero, reason));
  CHECK_THAT(std::string(reason.c_str()), Contains("joint 2's command would accelerate"));
  CHECK(guard.admit(guard.last_q_rad(), zero, reason));  // a stop is always admitted
}

TEST_CASE("A stream of commands is judged by the guard's own rule: a stop from speed passes",
          "[safety][sanitize]") {
  // Joint 2 speeds up at 0.9 of its acceleration limit for 6 periods (to 0.675 of its speed
  // limit), stops at once, then starts again a little over the acceleration limit.
  const double a_rad_s2 = kLimits.acceleration_max_rad_s2[1];
  std::vector<robot::JointVector> stream;
  robot::JointVector q = mid_range();
  double speed_rad_s = 0.0;
  for (int k = 0; k < 6; ++k) {
    speed_rad_s += 0.9 * a_rad_s2 * kPeriod_s;
    q[1] += speed_rad_s * kPeriod_s;
    stream.push_back(q);
  }
  stream.push_back(q);  // the stop: to rest within one period
  q[1] += 1.01 * a_rad_s2 * kPeriod_s * kPeriod_s;
  stream.push_back(q);
  runtime::CommandGuard guard(kLimits, kPeriod_s, mid_range());
  MotionBounds bounds(kLimits, kPeriod_s, mid_range());
  fem::FaultText reason;
  std::vector<bool> admitted;
  for (const robot::JointVector& command : stream) {
    admitted.push_back(guard.admit(command, robot::JointVector::Zero(), reason));
    bounds.add(command);
  }
  CHECK(admitted == std::vector<bool>{true, true, true, true, true, true, true, false});
  CHECK(bounds.received() == 8);
  CHECK(bounds.refused() == 1);
  CHECK(bounds.first_refusal() == std::string(reason.c_str()));
  CHECK_THAT(bounds.first_refusal(), Contains("joint 2's command would accelerate"));
  CHECK(bounds.speed_ratio() == Approx(0.675));
  // The stop is at rest at once, as the guard has it: its braking is no acceleration.
  CHECK(bounds.acceleration_ratio() == Approx(1.01));
}

TEST_CASE("The approach to a new pose keeps inside its share of the limits, and arrives",
          "[safety][sanitize]") {
  runtime::JointApproach approach(kLimits, kPeriod_s, 0.25);
  robot::JointVector q = mid_range();
  robot::JointVector target = q;
  target << 0.5, -0.3, 1.9, 1.0, -0.8, 2.0;
  MotionBounds bounds(kLimits, kPeriod_s, q);
  int cycles = 0;
  while (q != target && cycles < 10000) {
    q = approach.next(q, target);
    bounds.add(q);
    ++cycles;
  }
  CHECK(q == target);
  CAPTURE(cycles, bounds.speed_ratio(), bounds.acceleration_ratio(), bounds.first_refusal());
  CHECK(bounds.refused() == 0);
  CHECK(bounds.speed_ratio() <= 0.25 + 1e-9);
  // The landing step brakes harder than the profile, still far inside the full limit.
  CHECK(bounds.acceleration_ratio() <= 1.0);
  // Joint 2 moves 2.39 rad... no: the longest move in joint-time units sets the duration.
  CHECK(cycles > 40);
}

TEST_CASE("A NaN in a measured joint state never becomes a command", "[safety][sanitize]") {
  LoopFixture run(small_scenario());
  const robot::JointVector start = run.exchange.first().start().ik.q_rad;
  run.inputs.joint_state_writers = 1;  // a robot driver is there
  run.inputs.joint_state.publish({start, 0, run.now_ns});
  run.send_setpoint(0.0);
  run.inputs.actions.push(ipc::Action::start);
  for (int k = 0; k < 10; ++k) {  // the driver measures the robot where it was told to go
    run.cycle();
    run.inputs.joint_state.publish(
        {run.commanded(), run.samples.command.sequence_number, run.now_ns});
  }
  REQUIRE(run.state() == daemon::State::approach);
  const robot::JointVector last = run.commanded();
  robot::JointVector broken = last;
  broken[3] = kNaN;  // as if the reader had let it through
  run.inputs.joint_state.publish({broken, run.samples.command.sequence_number, run.now_ns});
  for (int k = 0; k < 5; ++k) {
    run.cycle();
    CHECK(run.state() == daemon::State::fault);
    CHECK(run.commanded().allFinite());
    CHECK(run.commanded() == last);
  }
  CHECK_THAT(std::string(run.status.fault_reason), Contains("measured joint 4 is nan rad"));
}

TEST_CASE("A trajectory taken in READY is approached at limited speed, never jumped to",
          "[safety][sanitize]") {
  LoopFixture run(small_scenario());
  const robot::JointVector first_start = run.exchange.first().start().ik.q_rad;
  const config::Scenario moved = small_scenario({kMovedPath});
  run.exchange.offer(std::make_unique<runtime::InsertionSession>(moved));
  const robot::JointVector new_start = config::require_reachable_start(moved).ik.q_rad;
  REQUIRE((new_start - first_start).cwiseAbs().maxCoeff() > 0.05);  // a jump of over 3 degrees
  for (int k = 0; k < 10; ++k) {  // READY on the new path: the robot stays where it is
    run.cycle();
    CHECK(run.state() == daemon::State::ready);
    CHECK(run.commanded() == first_start);
  }
  run.send_setpoint(0.0);
  run.inputs.actions.push(ipc::Action::start);
  MotionBounds bounds(run.exchange.first().model().chain.limits(), run.period_s, first_start);
  int cycles = 0;
  while (run.commanded() != new_start && cycles < 400) {
    run.cycle();
    bounds.add(run.samples.command);
    CHECK(run.state() == daemon::State::approach);
    CHECK(run.status.progress == 0.0);  // the insertion waits for the start pose
    ++cycles;
  }
  CHECK(run.commanded() == new_start);
  CAPTURE(cycles, bounds.speed_ratio(), bounds.acceleration_ratio(), bounds.first_refusal());
  CHECK(bounds.speed_ratio() <= 0.25 + 1e-9);  // daemon.approach_speed_fraction
  CHECK(bounds.acceleration_ratio() <= 1.0);
  CHECK(cycles > 10);
  for (int k = 0; k < 20; ++k) {  // then the inverse steps, from the start pose
    run.send_setpoint(0.0025 * k);
    run.cycle();
    bounds.add(run.samples.command);
  }
  CHECK(run.state() == daemon::State::approach);
  CHECK(run.status.progress > 0.0);
  CHECK(bounds.refused() == 0);
  CHECK(bounds.acceleration_ratio() <= 1.0);
}

TEST_CASE("A setpoint jump is limited to the progress rate and counted, DONE at the path's end",
          "[safety]") {
  LoopFixture run(small_scenario());  // run.max_progress_rate_per_s = 0.1
  run.send_setpoint(0.0);
  run.inputs.actions.push(ipc::Action::start);
  run.cycle();
  run.send_setpoint(1.0);  // a jump from 0 to 1
  double last_progress = run.status.progress;
  int cycles = 0;
  while (run.state() != daemon::State::done && run.state() != daemon::State::fault &&
         cycles < 800) {
    run.cycle();
    CHECK(run.status.progress - last_progress <= 0.1 * run.period_s + 1e-12);
    last_progress = run.status.progress;
    ++cycles;
  }
  CAPTURE(run.status.fault_reason, cycles);
  REQUIRE(run.state() == daemon::State::done);
  CHECK(run.status.progress == 1.0);
  CHECK(cycles >= 400);  // 10 s at 0.1 per second
  CHECK(run.status.progress_limited_cycles >= 398);
  CHECK(run.status.target_error_final_m <= 0.005);  // daemon.done_tolerance_m
}

TEST_CASE("A tip that settles off the path's end is a FAULT, not DONE", "[safety]") {
  LoopFixture run(
      small_scenario({"run.max_progress_rate_per_s=0.5", "daemon.done_tolerance_m=1e-7"}));
  run.send_setpoint(1.0);
  run.inputs.actions.push(ipc::Action::start);
  int cycles = 0;
  for (; run.state() != daemon::State::fault && cycles < 2000; ++cycles) {
    run.cycle();
    REQUIRE(run.state() != daemon::State::done);
  }
  CAPTURE(cycles);
  CHECK(run.status.progress == 1.0);
  CHECK_THAT(
      std::string(run.status.fault_reason),
      Contains("mm from the path's end, over daemon.done_tolerance_m = 0.00 mm, 10.5 s after "
               "c = 1: not DONE"));
}

TEST_CASE("Another controller of the robot: FAULT naming it, no command sent, no reset meanwhile",
          "[safety][sanitize]") {
  LoopFixture run(small_scenario());
  run.cycle();
  REQUIRE(run.samples.send_command);
  daemon::OtherControllers other;
  other.count = 1;
  other.first = "needlesteerd pid 4242 on bench-2 (writer 0110)";
  run.inputs.other_controllers.publish(other);
  for (int k = 0; k < 3; ++k) {
    run.cycle();
    CHECK(run.state() == daemon::State::fault);
    CHECK_FALSE(run.samples.send_command);
  }
  CHECK_THAT(std::string(run.status.fault_reason),
             Contains("another controller commands this robot: needlesteerd pid 4242 on bench-2"));
  run.inputs.actions.push(ipc::Action::reset);  // refused while the other is there
  run.cycle();
  CHECK(run.state() == daemon::State::fault);
  run.inputs.other_controllers.publish({});  // alone again: commands (a reset is then taken: e2e)
  run.cycle();
  CHECK(run.samples.send_command);
  CHECK(run.state() == daemon::State::fault);
}

TEST_CASE("A driver gone before an insertion leaves the robot virtual, a silent one is stale",
          "[safety][sanitize]") {
  LoopFixture run(small_scenario());
  const robot::JointVector start = run.exchange.first().start().ik.q_rad;
  run.inputs.joint_state.publish({start, 0, run.now_ns});  // a driver published once, then left
  for (int k = 0; k < 20; ++k) {
    run.cycle();
  }
  run.inputs.joint_state_writers = 0;
  run.send_setpoint(0.0);
  run.inputs.actions.push(ipc::Action::start);
  for (int k = 0; k < 10; ++k) {
    run.cycle();
    CHECK(run.state() == daemon::State::approach);
  }
  run.inputs.actions.push(ipc::Action::abort);
  run.cycle();
  // A driver matched on joint_state but silent: its measurement is stale, a FAULT at once.
  LoopFixture silent(small_scenario());
  silent.inputs.joint_state_writers = 1;
  silent.send_setpoint(0.0);
  silent.inputs.actions.push(ipc::Action::start);
  silent.cycle();
  CHECK(silent.state() == daemon::State::fault);
  CHECK_THAT(
      std::string(silent.status.fault_reason),
      Contains("a robot driver is matched on joint_state but has sent no valid measurement"));
}

namespace {

// A tip tracker on the model itself: the session's own tip, stamped now on the wall clock (the
// clock the daemon judges the measurements' age by).
void measure_model_tip(LoopFixture& run) {
  const runtime::InsertionSession& session = run.exchange.first();
  run.inputs.tip_measurement.publish(
      {ipc::wall_clock_s(), session.data().needle.tip(), Eigen::Vector3d::UnitZ()});
}

}  // namespace

TEST_CASE("Closed loop: no fresh tip measurement is HOLD with its reason, a fresh one resumes",
          "[safety][sanitize]") {
  LoopFixture run(small_scenario({"feedback.mode=tip"}));  // feedback.max_age_s = 0.2
  run.send_setpoint(0.0);
  run.inputs.actions.push(ipc::Action::start);
  run.cycle();  // no measurement yet: the session holds, the state machine with it
  CHECK(run.state() == daemon::State::hold);
  CHECK(std::string(run.status.hold_reason) ==
        "closed loop: no tip measurement yet (feedback.mode needs the tracker)");
  CHECK(run.status.feedback_mode == static_cast<std::uint8_t>(ipc::FeedbackMode::tip));
  CHECK(std::isinf(run.status.measurement_age_s));
  // A measurement: registered at once, the insertion runs.
  double c = 0.0;
  for (int k = 0; k < 40; ++k) {
    measure_model_tip(run);
    run.send_setpoint(c += 0.002);
    run.cycle();
    CHECK(run.loop.machine().stepping());  // APPROACH, then INSERTING once it punctures
  }
  CHECK(run.status.measurements_accepted == 40);
  CHECK(run.status.measurements_refused == 0);
  CHECK(run.status.measurement_age_s < 0.1);
  CHECK(std::string(run.status.hold_reason).empty());
  // The tracker stops: once its newest is older than feedback.max_age_s, HOLD, the command held.
  const robot::JointVector before = run.commanded();
  std::this_thread::sleep_for(std::chrono::milliseconds(250));
  run.send_setpoint(c);
  run.cycle();
  CHECK(run.state() == daemon::State::hold);
  CHECK(std::string(run.status.hold_reason) ==
        "closed loop: the tip measurement is stale (older than feedback.max_age_s)");
  CHECK(run.status.measurement_age_s > 0.2);
  CHECK(run.commanded() == before);
  CHECK(Eigen::Map<const robot::JointVector>(run.samples.command.velocity_rad_s).isZero());
  // Paused as well: both reasons shown, and both must clear.
  run.inputs.actions.push(ipc::Action::pause);
  run.cycle();
  CHECK(std::string(run.status.hold_reason) ==
        "paused by the operator; closed loop: the tip measurement is stale (older than "
        "feedback.max_age_s)");
  measure_model_tip(run);
  run.cycle();
  CHECK(run.state() == daemon::State::hold);  // still paused
  CHECK(std::string(run.status.hold_reason) == "paused by the operator");
  run.inputs.actions.push(ipc::Action::resume);
  measure_model_tip(run);
  run.cycle();
  CHECK(run.loop.machine().stepping());
  CHECK(run.status.measurements_accepted == 42);
}
