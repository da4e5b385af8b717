// The control cycle's pieces on their own (daemon/input_checks, daemon/measured_robot,
// daemon/end_check, daemon/status_encoding): each rule the loop applies, without a loop.
#include <cmath>
#include <limits>
#include <string>

#include <catch2/catch.hpp>

#include "daemon/end_check.hpp"
#include "daemon/input_checks.hpp"
#include "daemon/joint_state_sources.hpp"
#include "daemon/measured_robot.hpp"
#include "daemon/status_encoding.hpp"

using Catch::Matchers::Equals;
using needlesteer::daemon::CommandHistory;
using needlesteer::daemon::EndCheck;
using needlesteer::daemon::HoldReasons;
using needlesteer::daemon::JointStateLimits;
using needlesteer::daemon::MeasuredRobot;
using needlesteer::daemon::OverrunWatch;
using needlesteer::daemon::TimedJointState;
using needlesteer::fem::FaultText;
using needlesteer::robot::JointVector;

namespace {

constexpr std::int64_t kNow_ns = 50'000'000'000;
constexpr JointStateLimits kLimits{.max_age_s = 0.1, .max_deviation_rad = 0.05};

TimedJointState measured(const JointVector& q_rad, double age_s, std::uint32_t answers = 0) {
  return {q_rad, answers, kNow_ns - static_cast<std::int64_t>(age_s * 1e9)};
}

}  // namespace

TEST_CASE("following_error: the measured joints less the command they answer, or why not",
          "[daemon]") {
  const JointVector command_rad = JointVector::Constant(0.3);
  JointVector error_rad;
  FaultText reason;
  JointVector q_rad = command_rad;
  q_rad[2] += 0.01;
  REQUIRE(needlesteer::daemon::following_error(measured(q_rad, 0.02), command_rad, kNow_ns, kLimits,
                                               error_rad, reason));
  CHECK(error_rad[2] == Approx(0.01));
  CHECK(error_rad.cwiseAbs().sum() == Approx(0.01));

  CHECK_FALSE(
      needlesteer::daemon::following_error({}, command_rad, kNow_ns, kLimits, error_rad, reason));
  CHECK_THAT(std::string(reason.c_str()), Equals("a robot driver is matched on joint_state but "
                                                 "has sent no valid measurement: the robot's "
                                                 "joints are not known"));
  CHECK_FALSE(needlesteer::daemon::following_error(measured(q_rad, 0.25), command_rad, kNow_ns,
                                                   kLimits, error_rad, reason));
  CHECK_THAT(std::string(reason.c_str()),
             Equals("the measured joint state is 0.250 s old (daemon.joint_state_max_age_s = "
                    "0.100 s): the robot driver stopped"));
  q_rad[4] -= 0.2;
  CHECK_FALSE(needlesteer::daemon::following_error(measured(q_rad, 0.0), command_rad, kNow_ns,
                                                   kLimits, error_rad, reason));
  CHECK_THAT(std::string(reason.c_str()),
             Equals("measured joint 5 is 0.2000 rad from the command "
                    "(daemon.max_joint_deviation_rad = 0.0500): the robot does not follow"));
  q_rad = command_rad;
  q_rad[1] = std::numeric_limits<double>::quiet_NaN();  // the reader's refusal missed: still off
  CHECK_FALSE(needlesteer::daemon::following_error(measured(q_rad, 0.0), command_rad, kNow_ns,
                                                   kLimits, error_rad, reason));
  CHECK_THAT(std::string(reason.c_str()), Catch::Matchers::StartsWith("measured joint 2 is nan"));
}

TEST_CASE("CommandHistory: the command a measurement answers while remembered", "[daemon]") {
  CommandHistory history;
  const JointVector fallback = JointVector::Constant(-1.0);
  for (std::uint32_t k = 1; k <= 100; ++k) {
    history.record(k, JointVector::Constant(k));
  }
  CHECK(history.answered(100, fallback)[0] == 100.0);
  CHECK(history.answered(37, fallback)[0] == 37.0);  // the last 64 are kept
  CHECK(history.answered(36, fallback)[0] == -1.0);  // overwritten by 100
  CHECK(history.answered(0, fallback)[0] == -1.0);   // 0: not known
  CHECK(history.answered(101, fallback)[0] == -1.0);
}

TEST_CASE(
    "CommandHistory: the point of the recent commands' path nearest a measurement, for a "
    "driver that does not say which command it answers",
    "[daemon]") {
  CommandHistory history;
  const JointVector fallback = JointVector::Constant(-1.0);
  CHECK(history.on_path(JointVector::Zero(), fallback)[0] == -1.0);  // none yet
  history.record(1, JointVector::Constant(0.001));
  CHECK(history.on_path(JointVector::Zero(), fallback)[0] == 0.001);  // one: that one
  for (std::uint32_t k = 2; k <= 100; ++k) {
    JointVector q = JointVector::Constant(0.001 * k);
    q[5] = 0.0;  // a joint that does not move
    history.record(k, q);
  }
  // A forward position controller's robot, two cycles behind: at the command before the last.
  JointVector at_98 = JointVector::Constant(0.098);
  at_98[5] = 0.0;
  CHECK((history.on_path(at_98, fallback) - at_98).norm() < 1e-15);
  // A trajectory controller's, between two commands: the point between them, not the nearer one.
  JointVector between = JointVector::Constant(0.0704);
  between[5] = 0.0;
  CHECK((history.on_path(between, fallback) - between).norm() < 1e-15);
  // Off the path (a following error): the nearest point of it, the error what is left.
  JointVector off = between;
  off[5] = 0.02;
  CHECK((history.on_path(off, fallback) - between).norm() < 1e-15);
  // Further back than the last 64: the oldest remembered, whose distance the check then judges.
  JointVector old = JointVector::Constant(0.037);
  old[5] = 0.0;
  CHECK((history.on_path(JointVector::Zero(), fallback) - old).norm() < 1e-15);
  CHECK(history.on_path(JointVector::Constant(std::nan("")), fallback)[0] == -1.0);
}

TEST_CASE("JointStateSources: one source of the robot's state at a time, refused from both",
          "[daemon]") {
  using needlesteer::daemon::JointStateSources;
  JointStateSources sources(0.1, "rt/needlesteer/joint_state", "rt/joint_states");
  FaultText reason;
  CHECK(sources.accept(JointStateSources::ros2, kNow_ns, reason));
  CHECK(sources.accept(JointStateSources::ros2, kNow_ns + 10'000'000, reason));
  CHECK_FALSE(sources.accept(JointStateSources::native, kNow_ns + 20'000'000, reason));
  CHECK_THAT(std::string(reason.c_str()),
             Equals("joint states on both rt/needlesteer/joint_state and rt/joint_states: one "
                    "source of the robot's state at a time (stop one driver, or turn the standard "
                    "topic off: ros2.topics.joint_states = \"\")"));
  // While both publish, both are refused: the state goes stale rather than mixed.
  CHECK_FALSE(sources.accept(JointStateSources::ros2, kNow_ns + 30'000'000, reason));
  CHECK_FALSE(sources.accept(JointStateSources::native, kNow_ns + 40'000'000, reason));
  // The standard driver stopped: once its newest is older than the age allowed, native is taken.
  CHECK(sources.accept(JointStateSources::native, kNow_ns + 140'000'000, reason));
  CHECK(sources.accept(JointStateSources::native, kNow_ns + 150'000'000, reason));
}

TEST_CASE("OverrunWatch: FAULT after so many overruns in a row, never with 0", "[daemon]") {
  OverrunWatch watch(3);
  CHECK_FALSE(watch.exceeded(1));
  CHECK_FALSE(watch.exceeded(2));
  CHECK_FALSE(watch.exceeded(2));  // a cycle on time: the count starts again
  CHECK_FALSE(watch.exceeded(3));
  CHECK_FALSE(watch.exceeded(4));
  CHECK(watch.exceeded(5));
  OverrunWatch never(0);
  for (std::uint64_t overruns = 1; overruns < 100; ++overruns) {
    CHECK_FALSE(never.exceeded(overruns));
  }
}

TEST_CASE("MeasuredRobot: an insertion is measured when a driver is there at its start",
          "[daemon]") {
  needlesteer::runtime::LatestValue<TimedJointState> mailbox;
  MeasuredRobot robot(kLimits);
  const JointVector last_rad = JointVector::Constant(0.2);
  CommandHistory commands;
  JointVector error_rad;
  FaultText reason;
  const auto read = [&](bool stepping) {
    return robot.read(mailbox, stepping, kNow_ns, commands, last_rad, error_rad, reason);
  };
  // Not stepping: the measurements are the hold's anchor once kAgreeingSamples in a row agree
  // within kAgreement_rad. A robot still moving (by hand, or a driver's default pose before its
  // first reading) does not agree; each jump starts the run again.
  CHECK_FALSE(robot.pose_known());
  mailbox.publish(measured(JointVector::Constant(0.0), 0.0));
  CHECK(read(false) == MeasuredRobot::Reading::none);
  for (int i = 0; i < MeasuredRobot::kAgreeingSamples - 1; ++i) {
    mailbox.publish(measured(JointVector::Constant(0.5 + 0.0002 * i), 0.0));
    CHECK(read(false) == MeasuredRobot::Reading::none);
    CHECK(read(false) == MeasuredRobot::Reading::none);  // no new sample: nothing counted
  }
  CHECK_FALSE(robot.pose_known());
  mailbox.publish(measured(JointVector::Constant(0.5009), 0.0));
  CHECK(read(false) == MeasuredRobot::Reading::anchor);
  CHECK(robot.position_rad()[0] == 0.5009);
  CHECK(robot.pose_known());
  mailbox.publish(measured(JointVector::Constant(0.6), 0.0));
  CHECK(read(false) == MeasuredRobot::Reading::none);
  // A fresh measurement at START: measured, and its following error drives the step.
  robot.start(kNow_ns, false);
  commands.record(7, JointVector::Constant(0.58));
  mailbox.publish(measured(JointVector::Constant(0.6), 0.01, 7));
  CHECK(read(true) == MeasuredRobot::Reading::following);
  CHECK(error_rad[0] == Approx(0.02));
  // Stale while stepping: a FAULT with the reason.
  mailbox.publish(measured(JointVector::Constant(0.6), 0.5, 7));
  CHECK(read(true) == MeasuredRobot::Reading::fault);
  CHECK_THAT(std::string(reason.c_str()), Catch::Matchers::Contains("0.500 s old"));
  // No driver at the next start (the last measurement is old): virtual, nothing to check.
  robot.start(kNow_ns + 1'000'000'000, false);
  CHECK(read(true) == MeasuredRobot::Reading::none);
  robot.start(kNow_ns, true);  // a driver matched, whatever its last sample: measured
  CHECK(read(true) == MeasuredRobot::Reading::fault);
}

TEST_CASE("EndCheck: DONE only within the tolerance, and a tip that settled off is a FAULT",
          "[daemon]") {
  EndCheck end(0.005, 40.0);
  needlesteer::runtime::CycleResult result;
  FaultText reason;
  result.objective.e = Eigen::Vector3d(0.0, 0.003, 0.0);
  CHECK(end.judge(result, reason) == EndCheck::Verdict::inserting);  // not at the end yet
  result.reached_end = true;
  CHECK(end.judge(result, reason) == EndCheck::Verdict::done);
  result.objective.e = Eigen::Vector3d(0.0, 0.006, 0.0);
  const int wait_cycles = static_cast<int>(EndCheck::kEndWait_s * 40.0);
  for (int k = 1; k < wait_cycles; ++k) {
    REQUIRE(end.judge(result, reason) == EndCheck::Verdict::inserting);
  }
  CHECK(end.judge(result, reason) == EndCheck::Verdict::off_target);
  CHECK_THAT(std::string(reason.c_str()),
             Equals("the tip settled 6.00 mm from the path's end, over daemon.done_tolerance_m = "
                    "5.00 mm, 10.5 s after c = 1: not DONE"));
}

TEST_CASE("write_hold_reasons: every reason in order, cut at the field's end", "[daemon]") {
  char field[64];  // NOLINT(modernize-avoid-c-arrays): the IDL's fixed-size string fields
  needlesteer::daemon::write_hold_reasons(
      HoldReasons{.paused = "paused", .measurement_stale = "no tip"}, field);
  CHECK_THAT(std::string(field), Equals("paused; no tip"));
  needlesteer::daemon::write_hold_reasons(HoldReasons{}, field);
  CHECK_THAT(std::string(field), Equals(""));
  const std::string long_reason(100, 'x');
  needlesteer::daemon::write_hold_reasons(
      HoldReasons{.setpoint_stale = "stale", .worker_behind = long_reason.c_str()}, field);
  CHECK(std::string(field) == "stale; " + std::string(63 - 7, 'x'));
}
