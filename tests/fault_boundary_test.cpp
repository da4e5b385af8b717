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

using namespace needlesteer;
using Catch::Matchers::Contains;

namespace {

constexpr double kPeriod_s = 0.025;

// A control loop on its own session, fed a setpoint that advances 6 mm/s along the path. In the
// order of construction (the loop runs the session), not the tightest packing.
// NOLINTNEXTLINE(clang-analyzer-optin.performance.Padding)
struct Loop {
  runtime::InsertionSession session;
  daemon::ControlInputs inputs;
  daemon::ControlOutputs outputs;
  daemon::ControlLoop loop;
  ipc::Status status{};
  ipc::JointCommand command{};
  std::uint32_t k = 0;

  explicit Loop(const config::Scenario& scenario)
      : session(scenario),
        loop(session, {.rate_Hz = 40.0, .setpoint_max_age_s = 5.0}, inputs, outputs) {}

  // One cycle; the newest command and status kept.
  void cycle() {
    ++k;
    inputs.setpoint.publish({0.0025 * k, k, daemon::monotonic_ns()});
    loop.cycle(daemon::monotonic_ns());
    daemon::CycleSamples samples;
    while (outputs.cycles.pop(samples)) {
      command = samples.command;
    }
    outputs.status.read_new(status);
  }

  [[nodiscard]] robot::JointVector commanded() const {
    return Eigen::Map<const robot::JointVector>(command.position_rad);
  }
};

}  // namespace

TEST_CASE("A step that throws is a FAULT with its reason, and the command holds", "[fault]") {
  Loop run(testing::small_scenario({"daemon.test_fault=step_throws"}));
  run.inputs.actions.push(ipc::Action::start);
  run.cycle();
  CHECK(run.loop.machine().state() == daemon::State::fault);
  CHECK(run.status.state == static_cast<std::uint8_t>(ipc::State::fault));
  CHECK_THAT(std::string(run.status.fault_reason),
             Contains("the control step failed: injected fault (daemon.test_fault = step_throws)"));
  CHECK(run.commanded() == run.session.start().ik.q_rad);
  for (int i = 0; i < 5; ++i) {  // and holds there, at zero speed
    run.cycle();
    CHECK(run.commanded() == run.session.start().ik.q_rad);
    CHECK(Eigen::Map<const robot::JointVector>(run.command.velocity_rad_s).isZero());
  }
}

TEST_CASE("A compliance worker that throws is a FAULT with its reason, the command held",
          "[fault]") {
  Loop run(testing::small_scenario({"compliance.mode=async", "compliance.refresh_every_steps=0",
                                    "compliance.max_age_s=5", "daemon.test_fault=worker_throws"}));
  run.inputs.actions.push(ipc::Action::start);
  robot::JointVector last_stepped = run.session.q_rad();
  for (int i = 0; i < 40 && run.loop.machine().state() != daemon::State::fault; ++i) {
    last_stepped = run.session.q_rad();
    run.cycle();
    std::this_thread::sleep_for(std::chrono::milliseconds(20));  // the worker's time to fail
  }
  REQUIRE(run.loop.machine().state() == daemon::State::fault);
  CHECK_THAT(std::string(run.status.fault_reason),
             Contains("the compliance worker failed: injected fault (daemon.test_fault = "
                      "worker_throws)"));
  CHECK(run.session.data().steps >= 1);  // it failed on a committed step's request
  const robot::JointVector held = run.commanded();
  CHECK(held == last_stepped);
  run.cycle();
  CHECK(run.commanded() == held);
}

TEST_CASE("A NaN in the Jacobian is a FAULT with its reason, and its fault path allocates nothing",
          "[fault][realtime]") {
  Loop run(testing::small_scenario({"compliance.mode=async", "compliance.refresh_every_steps=1",
                                    "daemon.test_fault=jacobian_nan"}));
  run.inputs.actions.push(ipc::Action::start);
  run.cycle();  // two steps as usual (the first allocates), then the NaN
  run.cycle();
  REQUIRE(run.loop.machine().stepping());
  const robot::JointVector last = run.commanded();
  std::size_t allocations = 0;
  {
    const testing::ThreadAllocationScope scope;
    run.loop.cycle(daemon::monotonic_ns());
    allocations = scope.allocations();
  }
  run.cycle();
  CHECK(run.loop.machine().state() == daemon::State::fault);
  CHECK_THAT(std::string(run.status.fault_reason), Contains("Jacobian") && Contains("not finite"));
  CHECK(run.commanded() == last);
  CHECK(run.commanded().allFinite());
  CHECK(allocations == 0);
}

TEST_CASE("A reset at 1500 nodes is built off the control thread: no allocation, no overrun",
          "[fault][realtime]") {
  const config::Scenario scenario = config::load_scenario(
      std::nullopt,
      {"compliance.mode=async", "compliance.refresh_every_steps=0", "compliance.max_age_s=5"});
  daemon::SessionExchange exchange(std::make_unique<runtime::InsertionSession>(scenario));
  daemon::SessionLoader loader(
      [](const std::string&, const std::string&) -> config::Scenario {
        throw std::logic_error("no trajectory in this test");
      },
      exchange, scenario);
  std::atomic<bool> stop{false};
  std::thread loader_thread([&] { loader.run(stop); });
  daemon::ControlInputs inputs;
  daemon::ControlOutputs outputs;
  daemon::ControlLoop loop(exchange.first(), {.rate_Hz = 40.0, .setpoint_max_age_s = 5.0}, inputs,
                           outputs, &exchange);
  ipc::JointCommand command{};
  const auto cycle = [&](std::uint32_t k) {
    inputs.setpoint.publish({0.0025 * k, k, daemon::monotonic_ns()});
    const std::int64_t start_ns = daemon::monotonic_ns();
    loop.cycle(start_ns);
    const std::int64_t end_ns = daemon::monotonic_ns();
    daemon::CycleSamples samples;
    while (outputs.cycles.pop(samples)) {
      command = samples.command;
    }
    return static_cast<double>(end_ns - start_ns) * 1e-9;
  };
  inputs.actions.push(ipc::Action::start);
  std::uint32_t k = 0;
  for (; k < 40; ++k) {  // into the gel
    cycle(k + 1);
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  inputs.actions.push(ipc::Action::abort);
  cycle(++k);
  REQUIRE(loop.machine().state() == daemon::State::fault);
  const robot::JointVector aborted_at = Eigen::Map<const robot::JointVector>(command.position_rad);
  inputs.actions.push(ipc::Action::reset);
  std::size_t allocations = 0;
  double longest_s = 0.0;
  const auto reset_start = std::chrono::steady_clock::now();
  while (loop.machine().state() == daemon::State::fault && k < 40 + 400) {
    const testing::ThreadAllocationScope scope;
    longest_s = std::max(longest_s, cycle(++k));
    allocations += scope.allocations();
    std::this_thread::sleep_for(std::chrono::milliseconds(static_cast<int>(kPeriod_s * 1e3)));
  }
  const double reset_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - reset_start).count();
  stop = true;
  loader_thread.join();
  REQUIRE(loop.machine().state() == daemon::State::ready);
  CAPTURE(reset_s, longest_s);
  CHECK(allocations == 0);
  CHECK(longest_s < kPeriod_s);    // the cycles went on as usual meanwhile
  CHECK(reset_s > 4 * kPeriod_s);  // the fresh session: far longer than a period, elsewhere
  cycle(++k);
  // READY holds the robot where the abort left it: the next start approaches the start pose.
  CHECK(Eigen::Map<const robot::JointVector>(command.position_rad) == aborted_at);
  CHECK(aborted_at != config::require_reachable_start(scenario).ik.q_rad);
}
