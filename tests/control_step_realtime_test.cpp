// The control thread allocates nothing after warm-up (ARCHITECTURE.md section 3): whole control
// cycles of the daemon (actions, setpoint, state machine, the inverse step in the async compliance
// mode, the samples for the publisher, the status) through the approach, the puncture and new
// anchors, counted by the malloc hook on the calling thread only: the compliance worker allocates
// freely, in its own thread.
#include <chrono>
#include <thread>

#include <catch2/catch.hpp>

#include "allocation_counter.hpp"
#include "config/scenario_loader.hpp"
#include "daemon/control_loop.hpp"

using namespace needlesteer;

TEST_CASE("A control cycle allocates nothing after the first, through puncture and new anchors",
          "[realtime]") {
  const config::Scenario scenario = config::load_scenario(
      std::nullopt, {"gel.target_nodes=600", "compliance.mode=async",
                     "compliance.refresh_every_steps=0", "compliance.max_age_s=5"});
  daemon::InsertionSession session(scenario);
  daemon::ControlInputs inputs;
  daemon::ControlOutputs outputs;
  daemon::ControlLoop loop(session, {.rate_Hz = 40.0, .setpoint_max_age_s = 5.0}, inputs, outputs);
  inputs.actions.push(ipc::Action::start);
  std::size_t after_first = 0;
  std::uint32_t most_rows = 0;
  for (std::uint32_t k = 1; k <= 240; ++k) {
    // 6 mm/s along the path: the tip enters the gel, then an anchor every 10 mm.
    inputs.setpoint.publish({0.0025 * k, k, daemon::monotonic_ns()});
    const testing::ThreadAllocationScope scope;
    loop.cycle(daemon::monotonic_ns());
    after_first += k > 1 ? scope.allocations() : 0;
    daemon::CycleSamples samples;
    while (outputs.cycles.pop(samples)) {
    }
    ipc::Status status{};
    if (outputs.status.read_new(status)) {
      most_rows = std::max(most_rows, status.constraint_count);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));  // the worker's time
  }
  CHECK(loop.machine().state() == daemon::State::inserting);
  CHECK(most_rows >= 6 + 3 * 4);  // chi and at least 4 anchors: new constraints were made
  CHECK(after_first == 0);
}
