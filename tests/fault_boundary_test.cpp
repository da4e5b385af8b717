// The fault boundaries of ARCHITECTURE.md section 5d, on whole control cycles of the daemon: a
// step that throws, a compliance worker that throws and a NaN in the Jacobian each become FAULT
// with its reason in the status, and the command holds where it was; the NaN's fault path
// allocates nothing on the control thread. And a reset off the control thread: the session loader
// builds the fresh session while the control thread cycles on, allocating nothing and never near
// its period.
#include <chrono>
#include <string>
#include <thread>

#include <catch2/catch.hpp>

#include "allocation_counter.hpp"
#include "config/scenario_loader.hpp"
#include "config/start_pose.hpp"
#include "control_loop_fixture.hpp"
#include "daemon/control_loop.hpp"
#include "daemon/session_loader.hpp"
#include "fault_injection.hpp"

using namespace needlesteer;
using Catch::Matchers::Contains;

namespace {

using testing::LoopFixture;

// The setpoint advances 0.0025 a cycle: 6 mm/s along the path.
constexpr double kSetpointPerCycle = 0.0025;

}  // namespace

TEST_CASE("A step that throws is a FAULT with its reason, and the command holds", "[fault]") {
  testing::FaultInjection faults;
  faults.step_throws = true;
  LoopFixture run(testing::small_scenario(), &faults);
  run.ramp_setpoint(kSetpointPerCycle);
  run.inputs.actions.push(ipc::Action::start);
  run.cycle();
  CHECK(run.state() == daemon::State::fault);
  CHECK(run.status.state == static_cast<std::uint8_t>(ipc::State::fault));
  CHECK_THAT(std::string(run.status.fault_reason),
             Contains("the control step failed: injected fault (step_throws)"));
  const robot::JointVector start = run.exchange.first().start().ik.q_rad;
  CHECK(run.commanded() == start);
  for (int i = 0; i < 5; ++i) {  // and holds there, at zero speed
    run.cycle();
    CHECK(run.commanded() == start);
    CHECK(Eigen::Map<const robot::JointVector>(run.samples.command.velocity_rad_s).isZero());
  }
}

TEST_CASE("A compliance worker that throws is a FAULT with its reason, the command held",
          "[fault]") {
  testing::FaultInjection faults;
  faults.worker_throws = true;
  LoopFixture run(
      testing::small_scenario(
          {"compliance.mode=async", "compliance.refresh_every_steps=0", "compliance.max_age_s=5"}),
      &faults);
  const runtime::InsertionSession& session = run.exchange.first();
  run.ramp_setpoint(kSetpointPerCycle);
  run.inputs.actions.push(ipc::Action::start);
  robot::JointVector last_stepped = session.q_rad();
  for (int i = 0; i < 40 && run.state() != daemon::State::fault; ++i) {
    last_stepped = session.q_rad();
    run.cycle();
    std::this_thread::sleep_for(std::chrono::milliseconds(20));  // the worker's time to fail
  }
  REQUIRE(run.state() == daemon::State::fault);
  CHECK_THAT(std::string(run.status.fault_reason),
             Contains("the compliance worker failed: injected fault (worker_throws)"));
  CHECK(session.data().steps >= 1);  // it failed on a committed step's request
  const robot::JointVector held = run.commanded();
  CHECK(held == last_stepped);
  run.cycle();
  CHECK(run.commanded() == held);
}

TEST_CASE(
    "A compliance worker that stops while the insertion waits for it is a FAULT with the reason, "
    "the command held",
    "[fault]") {
  // Asleep before its first refresh (no CPU time: a stopped worker), and a hold distance
  // the steps reach at once: HOLD for the worker, then FAULT once its linearisation is older than
  // compliance.max_age_s and the worker has not run for as long.
  testing::FaultInjection faults;
  faults.worker_delay_s = 4.0;  // the FAULT comes within a second; the teardown waits the rest
  LoopFixture run(
      testing::small_scenario({"compliance.mode=async", "compliance.refresh_every_steps=0",
                               "compliance.max_age_s=0.3", "compliance.hold_distance_m=1e-5"}),
      &faults);
  run.ramp_setpoint(kSetpointPerCycle);
  run.inputs.actions.push(ipc::Action::start);
  bool held = false;
  for (int i = 0; i < 200 && run.state() != daemon::State::fault; ++i) {
    run.cycle();
    held = held || run.state() == daemon::State::hold;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  CHECK(held);
  REQUIRE(run.state() == daemon::State::fault);
  CHECK_THAT(std::string(run.status.fault_reason),
             Contains("stale linearisation: ") && Contains("the compliance worker stopped"));
  const robot::JointVector commanded = run.commanded();
  run.cycle();
  CHECK(run.commanded() == commanded);
}

TEST_CASE("A NaN in the Jacobian is a FAULT with its reason, and its fault path allocates nothing",
          "[fault][realtime]") {
  testing::FaultInjection faults;
  faults.jacobian_nan = true;
  LoopFixture run(
      testing::small_scenario({"compliance.mode=async", "compliance.refresh_every_steps=1"}),
      &faults);
  run.ramp_setpoint(kSetpointPerCycle);
  run.inputs.actions.push(ipc::Action::start);
  run.cycle();  // two steps as usual (the first allocates), then the NaN
  run.cycle();
  REQUIRE(run.loop.machine().stepping());
  const robot::JointVector last = run.commanded();
  std::size_t allocations = 0;
  {
    const testing::ThreadAllocationScope scope;
    run.cycle();
    allocations = scope.allocations();
  }
  run.cycle();
  CHECK(run.state() == daemon::State::fault);
  CHECK_THAT(std::string(run.status.fault_reason), Contains("Jacobian") && Contains("not finite"));
  CHECK(run.commanded() == last);
  CHECK(run.commanded().allFinite());
  CHECK(allocations == 0);
}

TEST_CASE("A reset at 1500 nodes is built off the control thread: no allocation, no overrun",
          "[fault][realtime]") {
  const config::Scenario scenario = config::load_scenario(
      std::nullopt,
      {"daemon.discovery_wait_s=0", "compliance.mode=async", "compliance.refresh_every_steps=0",
       "compliance.max_age_s=5"});  // no DDS here: no discovery to wait for
  LoopFixture run(scenario);
  daemon::SessionLoader loader(
      [](const std::string&, const std::string&) -> config::Scenario {
        throw std::logic_error("no trajectory in this test");
      },
      run.exchange, scenario);
  std::atomic<bool> stop{false};
  std::thread loader_thread([&] { loader.run(stop); });
  // One cycle, and how long it took on the machine's clock (the loop's own is the test's).
  const auto timed_cycle = [&run] {
    const std::int64_t start_ns = daemon::monotonic_ns();
    run.cycle();
    return static_cast<double>(daemon::monotonic_ns() - start_ns) * 1e-9;
  };
  run.ramp_setpoint(kSetpointPerCycle);
  run.inputs.actions.push(ipc::Action::start);
  int cycles = 0;
  for (; cycles < 40; ++cycles) {  // into the gel
    run.cycle();
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  run.inputs.actions.push(ipc::Action::abort);
  run.cycle();
  REQUIRE(run.state() == daemon::State::fault);
  const robot::JointVector aborted_at = run.commanded();
  run.inputs.actions.push(ipc::Action::reset);
  std::size_t allocations = 0;
  double longest_s = 0.0;
  const auto reset_start = std::chrono::steady_clock::now();
  for (; run.state() == daemon::State::fault && cycles < 40 + 400; ++cycles) {
    const testing::ThreadAllocationScope scope;
    longest_s = std::max(longest_s, timed_cycle());
    allocations += scope.allocations();
    std::this_thread::sleep_for(std::chrono::duration<double>(run.period_s));
  }
  const double reset_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - reset_start).count();
  stop = true;
  loader_thread.join();
  REQUIRE(run.state() == daemon::State::ready);
  CAPTURE(reset_s, longest_s);
  CHECK(allocations == 0);
  CHECK(longest_s < run.period_s);    // the cycles went on as usual meanwhile
  CHECK(reset_s > 4 * run.period_s);  // the fresh session: far longer than a period, elsewhere
  run.cycle();
  // READY holds the robot where the abort left it: the next start approaches the start pose.
  CHECK(run.commanded() == aborted_at);
  CHECK(aborted_at != config::require_reachable_start(scenario).ik.q_rad);
}
