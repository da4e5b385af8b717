// The control thread allocates nothing after warm-up (ARCHITECTURE.md section 3): whole control
// cycles of the daemon (actions, setpoint, state machine, the inverse step in the async compliance
// mode, the samples for the publisher, the status) through the approach, the puncture and new
// anchors, counted by the malloc hook on the calling thread only: the compliance worker allocates
// freely, in its own thread. Closed loop too: a plant's tip and marker readings registered each
// cycle. Nor does it enter a thread pool (OpenMP, BLAS): those are the worker's alone.
#include <algorithm>
#include <chrono>
#include <string>
#include <thread>
#include <vector>

#include <catch2/catch.hpp>

#include "allocation_counter.hpp"
#include "config/scenario_loader.hpp"
#include "control_loop_fixture.hpp"
#include "daemon/control_loop.hpp"
#include "ipc/stamp.hpp"
#include "plant/plant.hpp"
#include "thread_pool_counter.hpp"

using namespace needlesteer;

namespace {

// Under load (ctest runs tests side by side) the compliance worker may fall behind; the loop
// then holds until it has caught up (docs/SAFETY.md), as it should. The cycles go on past the
// planned ones until the progress the loop follows has reached the setpoint's last (at most 30 s
// more), so the insertion still reaches its anchors and ends stepping.
class WorkerCatchUp {
 public:
  static constexpr std::uint32_t kPlannedCycles = 240;
  /// Whether to run cycle k, given the loop and its status after cycle k - 1.
  bool more(std::uint32_t k, const daemon::ControlLoop& loop, const ipc::Status& status) {
    held_cycles_ += loop.machine().worker_behind() ? 1 : 0;
    const bool behind = status.progress < progress(kPlannedCycles) - 1e-9;
    return k <= kPlannedCycles || (behind && k <= kMostCycles);
  }
  /// The setpoint's progress at cycle k: 0.0025 a cycle (6 mm/s along the path), then held.
  static double progress(std::uint32_t k) { return 0.0025 * std::min(k, kPlannedCycles); }
  [[nodiscard]] std::uint32_t held_cycles() const { return held_cycles_; }

 private:
  static constexpr std::uint32_t kMostCycles = kPlannedCycles + 1200;
  std::uint32_t held_cycles_ = 0;
};

}  // namespace

TEST_CASE("A control cycle allocates nothing after the first, through puncture and new anchors",
          "[realtime]") {
  const config::Scenario scenario =
      config::load_scenario(std::nullopt,
                            // No DDS here: no discovery to wait for.
                            {"gel.target_nodes=600", "daemon.discovery_wait_s=0",
                             "compliance.mode=async", "compliance.refresh_every_steps=0",
                             "compliance.max_age_s=5", "daemon.setpoint_max_age_s=5"});
  daemon::InsertionSession session(scenario);
  daemon::ControlInputs inputs;
  daemon::ControlOutputs outputs;
  daemon::ControlLoop loop(session, testing::every_cycle_status(scenario), inputs, outputs);
  inputs.actions.push(ipc::Action::start);
  std::size_t after_first = 0;
  std::size_t pool_entries = 0;
  const std::size_t all_pool_entries_before = testing::thread_pool_entries();
  std::uint32_t most_rows = 0;
  ipc::Status status{};
  daemon::CycleSamples last;
  WorkerCatchUp catch_up;
  for (std::uint32_t k = 1; catch_up.more(k, loop, status); ++k) {
    // The tip enters the gel, then an anchor every 10 mm.
    inputs.setpoint.publish({WorkerCatchUp::progress(k), k, daemon::monotonic_ns()});
    const testing::ThreadAllocationScope scope;
    const std::size_t pool_before = testing::thread_pool_entries_of_this_thread();
    loop.cycle(daemon::monotonic_ns());
    after_first += k > 1 ? scope.allocations() : 0;
    pool_entries += testing::thread_pool_entries_of_this_thread() - pool_before;
    while (outputs.cycles.pop(last)) {
    }
    if (outputs.status.read_new(status)) {
      most_rows = std::max(most_rows, status.constraint_count);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));  // the worker's time
  }
  CAPTURE(catch_up.held_cycles());
  // The last cycle's view (taken every cycle here): the model's needle, ending at that cycle's
  // tip error's tip to the bit, and the whole path.
  REQUIRE(outputs.view.take_new());
  const daemon::ControllerView& view = outputs.view.current();
  CHECK(view.sequence_number == last.command.sequence_number);
  CHECK(view.stamp.nanosec_ == last.tip.stamp.nanosec_);
  REQUIRE(view.needle_node_count == scenario.needle.elements + 1);
  const auto tip_index = static_cast<std::size_t>(view.needle_node_count - 1);
  CHECK((view.p_WNeedle[tip_index] - Eigen::Map<const Eigen::Vector3d>(last.tip.tip_w_m)).norm() ==
        0.0);
  CHECK((view.p_WTarget - Eigen::Map<const Eigen::Vector3d>(last.tip.target_w_m)).norm() == 0.0);
  CHECK(static_cast<std::size_t>(view.path_point_count) == session.path().vertex_count());
  CHECK(loop.machine().state() == daemon::State::inserting);
  CHECK(most_rows >= 6 + 3 * 4);  // chi and at least 4 anchors: new constraints were made
  CHECK(after_first == 0);
  // The worker's factorisations are counted (a thread pool entered here would be too); on the
  // lock-step refresh (compliance.refresh_every_steps = 8) this thread enters them 70,000 times.
  CHECK(pool_entries == 0);
  CHECK(testing::thread_pool_entries() - all_pool_entries_before > 100);
}

TEST_CASE("Closed loop: a cycle registering a plant's tip and markers allocates nothing",
          "[realtime]") {
  const std::vector<std::string> overrides{
      "gel.target_nodes=600",   "daemon.discovery_wait_s=0",
      "compliance.mode=async",  "compliance.refresh_every_steps=0",
      "compliance.max_age_s=5", "feedback.mode=tip_and_markers"};
  // The controller registers the gel's pose and estimates its stiffness as well.
  std::vector<std::string> controller_overrides = overrides;
  controller_overrides.insert(
      controller_overrides.end(),
      {"feedback.stiffness_adaptation_rate=0.05", "daemon.setpoint_max_age_s=5"});
  const config::Scenario scenario = config::load_scenario(std::nullopt, controller_overrides);
  daemon::InsertionSession session(scenario);
  // The measurements come from a plant of the same scenario but its gel 1 mm off, on the wall
  // clock (the daemon's), a reading each cycle (their rate above the loop's here).
  std::vector<std::string> plant_overrides = overrides;
  plant_overrides.insert(plant_overrides.end(),
                         {"plant.tip_tracker.rate_Hz=1000", "plant.markers.rate_Hz=1000",
                          "gel.position_m=[0.261, -0.03, 0.0]"});
  plant::Plant plant(config::load_scenario(std::nullopt, plant_overrides), &session.start());
  daemon::ControlInputs inputs;
  daemon::ControlOutputs outputs;
  daemon::ControlLoop loop(session, testing::every_cycle_status(scenario), inputs, outputs);
  inputs.actions.push(ipc::Action::start);
  // The plant reaches each command a period after the cycle that sent it (as the daemon's model
  // has it), and is read then, before the next cycle.
  constexpr double kPeriod_s = 0.025;
  plant.follow(ipc::wall_clock_s(), session.q_rad(), 0.0);
  plant::PlantReadings readings = plant.sense(ipc::wall_clock_s());
  std::size_t after_first = 0;
  ipc::Status status{};
  WorkerCatchUp catch_up;
  for (std::uint32_t k = 1; catch_up.more(k, loop, status); ++k) {
    inputs.setpoint.publish({WorkerCatchUp::progress(k), k, daemon::monotonic_ns()});
    if (readings.tip) {
      inputs.tip_measurement.publish(*readings.tip);
    }
    if (readings.markers) {
      inputs.marker_measurement.publish(*readings.markers);
    }
    const double cycle_s = ipc::wall_clock_s();
    const testing::ThreadAllocationScope scope;
    loop.cycle(daemon::monotonic_ns());
    after_first += k > 1 ? scope.allocations() : 0;
    daemon::CycleSamples samples;
    robot::JointVector q_command_rad = session.q_rad();
    while (outputs.cycles.pop(samples)) {
      q_command_rad = Eigen::Map<const robot::JointVector>(samples.command.position_rad);
    }
    outputs.status.read_new(status);
    plant.follow(cycle_s + kPeriod_s, q_command_rad, WorkerCatchUp::progress(k));
    std::this_thread::sleep_for(
        std::chrono::duration<double>(cycle_s + kPeriod_s - ipc::wall_clock_s()));
    readings = plant.sense(cycle_s + kPeriod_s);
  }
  CAPTURE(status.fault_reason, status.measurement_refusal_reason, catch_up.held_cycles());
  CHECK(loop.machine().state() == daemon::State::inserting);
  CHECK(status.measurements_accepted >= 230);      // the tip's, one a cycle
  CHECK(status.measurements_refused == 0);         // the markers' among them
  CHECK(status.registration_innovation_m < 1e-3);  // the gel's pose registered
  CHECK_THAT(session.feedback_status().gel_shift_m, Catch::Matchers::WithinAbs(1e-3, 1e-9));
  CHECK(after_first == 0);
}
