// The async compliance mode (ARCHITECTURE.md section 2, runtime/compliance_source.hpp): the
// linearisation's point columns rebuild the sync step's compliance exactly, lock-step refreshes
// follow the sync insertion, the free-running worker delivers, a late worker is waited for, and
// only a stopped one's stale linearisation is a fault.
#include <algorithm>
#include <chrono>
#include <cstdint>
#include <thread>
#include <utility>

#include <catch2/catch.hpp>

#include "config/fem_adapter.hpp"
#include "config/scenario_loader.hpp"
#include "config/start_pose.hpp"
#include "config/straight_push.hpp"
#include "fault_injection.hpp"
#include "fem/sim/insertion_step.hpp"
#include "runtime/compliance_source.hpp"

using namespace needlesteer;

namespace {

// The straight push into a coarse gel (600 nodes), 7.5 mm/s: the puncture, then anchors
// every 5 mm.
config::Scenario push_scenario() {
  return config::load_scenario(
      std::filesystem::path(NEEDLESTEER_SOURCE_DIR) / "config/scenarios/straight_insertion.toml",
      {"gel.target_nodes=600", "interaction.anchor_spacing_m=0.005",
       "replay.push=[[0.0, 0.0], [4.0, 0.03]]"});
}

double now_s() { return runtime::compliance_clock_s(); }

struct Push {
  Push(config::Scenario s, const config::ComplianceConfig& compliance, double worker_delay_s = 0.0,
       double worker_busy_s = 0.0)
      : scenario(std::move(s)),
        model(config::make_insertion_model(scenario, config::require_reachable_start(scenario),
                                           config::make_gel_mesh(scenario.gel, ""))),
        data(model),
        push(config::straight_push(scenario, config::require_reachable_start(scenario))),
        source(model, compliance, &faults) {
    faults.worker_delay_s = worker_delay_s;
    faults.worker_busy_s = worker_busy_s;
    source.start(data, now_s());
  }

  // Step k of the push through the compliance source; the tip afterwards.
  fem::StepReport step(int k) {
    REQUIRE(source.prepare(data, now_s()));
    fem::StepReport report = fem::step(model, data, push.at(k / scenario.run.rate_Hz));
    REQUIRE(report.ok);
    source.committed(data, now_s());
    return report;
  }

  config::Scenario scenario;
  fem::InsertionModel model;
  fem::InsertionData data;
  robot::JointTrajectory push;
  testing::FaultInjection faults;  ///< a slow worker, when asked
  runtime::ComplianceSource source;
};

constexpr config::ComplianceConfig kSync{.mode = config::ComplianceMode::sync, .max_age_s = 0.2};

config::ComplianceConfig lockstep(int every) {
  return {.mode = config::ComplianceMode::async, .refresh_every_steps = every, .max_age_s = 0.2};
}

config::ComplianceConfig free_running(double max_age_s, double hold_distance_m = 0.002) {
  return {.mode = config::ComplianceMode::async,
          .hold_distance_m = hold_distance_m,
          .max_age_s = max_age_s};
}

}  // namespace

TEST_CASE("A linearisation's point columns give the sync step's compliance and free motion",
          "[async]") {
  Push run(push_scenario(), kSync);
  int anchors = 0;
  for (int k = 1; k <= 120; ++k) {
    anchors = run.step(k).anchors;
  }
  REQUIRE(anchors >= 3);
  const robot::JointVector q = run.push.at(121 / run.scenario.run.rate_Hz);
  fem::StepReport sync_report;
  REQUIRE(fem::linearize(run.model, run.data, q, sync_report));
  const Eigen::MatrixXd W_sync = run.data.W;
  const Eigen::VectorXd free_sync = run.data.dx_gel_free;

  fem::LinearizationRequest request(run.model);
  fem::fill_request(run.model, run.data, 0.0, request);
  fem::GelLinearization linearization;
  fem::GelLinearizer(run.model).compute(run.model, request, linearization);
  REQUIRE(linearization.ok);
  run.data.gel_linearization = &linearization;
  fem::StepReport async_report;
  REQUIRE(fem::linearize(run.model, run.data, q, async_report));
  REQUIRE(run.data.W.rows() == W_sync.rows());
  // The same solves in another order: equal to rounding.
  CHECK((run.data.W - W_sync).norm() <= 1e-10 * W_sync.norm());
  CHECK((run.data.dx_gel_free - free_sync).lpNorm<Eigen::Infinity>() <= 1e-12);
  CHECK(async_report.compliance_proxy_m < 1e-12);  // every row's point had its own columns
}

TEST_CASE("Lock-step refreshes follow the sync insertion: exactly every step, closely every 8",
          "[async]") {
  const config::Scenario scenario = push_scenario();
  Push sync(scenario, kSync);
  Push every_step(scenario, lockstep(1));
  Push every_8(scenario, lockstep(8));
  double gap_1_m = 0.0;
  double gap_8_m = 0.0;
  double proxy_8_m = 0.0;
  double displacement_m = 0.0;
  for (int k = 1; k <= 160; ++k) {
    const fem::StepReport reference = sync.step(k);
    every_step.step(k);
    proxy_8_m = std::max(proxy_8_m, every_8.step(k).compliance_proxy_m);
    gap_1_m = std::max(gap_1_m, (every_step.data.needle.tip() - sync.data.needle.tip()).norm());
    gap_8_m = std::max(gap_8_m, (every_8.data.needle.tip() - sync.data.needle.tip()).norm());
    displacement_m = std::max(displacement_m, reference.gel_max_displacement_m);
  }
  CHECK(sync.data.anchors.size() >= 4);
  INFO("tip gaps: every step " << gap_1_m << " m, every 8 steps " << gap_8_m << " m; gel moved "
                               << displacement_m << " m");
  CHECK(gap_1_m < 1e-7);
  CHECK(gap_8_m < 0.05 * displacement_m);  // measured 1.9 %
  CHECK(proxy_8_m > 0.0);                  // new anchors borrowed columns between refreshes...
  CHECK(proxy_8_m < 0.5 * scenario.interaction.anchor_spacing_m);  // ...from a point near them
}

TEST_CASE("The free-running compliance worker delivers newer linearisations as the steps run",
          "[async]") {
  const config::Scenario scenario = push_scenario();
  Push sync(scenario, kSync);
  Push async(scenario, free_running(5.0));
  int max_age_steps = 0;
  for (int k = 1; k <= 80; ++k) {
    sync.step(k);
    async.step(k);
    max_age_steps = std::max(max_age_steps, async.source.status(async.data, now_s()).age_steps);
    std::this_thread::sleep_for(std::chrono::milliseconds(25));  // the control period
  }
  const runtime::LinearizationStatus status = async.source.status(async.data, now_s());
  INFO("linearisation " << status.version << ", largest age " << max_age_steps << " steps");
  CHECK(status.version > 10);  // a refresh at least every 8 steps
  CHECK(status.compute_s > 0.0);
  CHECK((async.data.needle.tip() - sync.data.needle.tip()).norm() < 2e-4);
}

TEST_CASE(
    "A linearisation older than compliance.max_age_s, of a worker that stopped, is a fault, not a "
    "silent step",
    "[async]") {
  // The worker held up for 5 s: past its next refresh, nothing new arrives.
  Push run(push_scenario(), free_running(1e-9, 0.002), 5.0);
  REQUIRE(run.source.prepare(run.data, now_s()));  // the start-up linearisation is current
  run.step(1);
  // The bound is 4 of the worker's refresh times when that is longer than max_age_s.
  const double refresh_s = run.source.status(run.data, now_s()).compute_s;
  CHECK(run.source.fault_age_s() == runtime::ComplianceSource::kFaultRefreshes * refresh_s);
  // Asleep, as a worker blocked for good is: its CPU time stands still. Each cycle's prepare
  // reads it, as the control loop's does.
  const double deadline_s = now_s() + run.source.fault_age_s() + 1.0;
  bool prepared = true;
  while (prepared && now_s() < deadline_s) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
    prepared = run.source.prepare(run.data, now_s());
  }
  CHECK_FALSE(prepared);
  CHECK(run.data.gel_linearization == nullptr);
  CHECK_THAT(run.source.fault(), Catch::Matchers::StartsWith("stale linearisation: "));
}

TEST_CASE(
    "A worker that runs but is late (starved by a loaded machine, or slow) is waited for: only a "
    "stopped one is a fault",
    "[async]") {
  // Each refresh costs the worker 1.5 s of work, as a starved worker's would take in wall time:
  // past compliance.max_age_s = 0.3 s and 4 of the start-up refresh (some 10 ms).
  Push run(push_scenario(), free_running(0.3, 0.001), 0.0, 1.5);
  const double fault_age_s = run.source.fault_age_s();
  const std::uint64_t first_version = run.source.status(run.data, now_s()).version;
  double oldest_s = 0.0;
  int k = 0;
  int held = 0;
  for (int cycle = 0; cycle < 100; ++cycle) {        // 2.5 s
    REQUIRE(run.source.prepare(run.data, now_s()));  // a wait, not a fault
    if (run.source.hold_reason(run.data) == nullptr) {
      run.step(++k);
    } else {
      ++held;
    }
    oldest_s = std::max(oldest_s, run.source.status(run.data, now_s()).age_s);
    std::this_thread::sleep_for(std::chrono::milliseconds(25));
  }
  INFO("fault age " << fault_age_s << " s, oldest linearisation " << oldest_s << " s, " << k
                    << " steps, " << held << " held");
  CHECK(oldest_s > fault_age_s);  // past the age alone once made a fault
  CHECK(held > 10);               // the steps waited for the worker
  CHECK(run.source.status(run.data, now_s()).version > first_version);  // which delivered
}

TEST_CASE(
    "A slow worker slows the steps' progress, holds them at compliance.hold_distance_m, "
    "and they resume by themselves once a fresher linearisation arrives",
    "[async]") {
  // Each refresh takes 0.5 s (20 periods); the push moves the tip a few tenths of a millimetre a
  // period, so the tip reaches 1 mm from the linearised state well before the refresh.
  Push run(push_scenario(), free_running(2.0, 0.001), 0.5);
  int k = 0;
  double least_factor = 1.0;
  for (int cycle = 0; cycle < 40 && run.source.hold_reason(run.data) == nullptr; ++cycle) {
    least_factor = std::min(least_factor, run.source.progress_factor(run.data));
    REQUIRE(run.source.prepare(run.data, now_s()));
    run.step(++k);
    std::this_thread::sleep_for(std::chrono::milliseconds(25));
  }
  INFO("held after " << k << " steps");
  CHECK(k < 20);              // before the refresh
  CHECK(least_factor < 1.0);  // the progress slowed first
  CHECK(least_factor > 0.0);
  CHECK(run.source.progress_factor(run.data) == 0.0);
  CHECK_THAT(run.source.hold_reason(run.data),
             Catch::Matchers::StartsWith("waiting for the compliance worker"));
  // Held, the state stands still; the worker's next linearisation or the one after (the held
  // state's) brings the tip back within the bound.
  int held_cycles = 0;
  while (run.source.hold_reason(run.data) != nullptr && held_cycles < 80) {
    REQUIRE(run.source.prepare(run.data, now_s()));  // a wait, not a fault
    std::this_thread::sleep_for(std::chrono::milliseconds(25));
    ++held_cycles;
  }
  const runtime::LinearizationStatus status = run.source.status(run.data, now_s());
  INFO("held " << held_cycles << " cycles; refresh " << status.compute_s << " s");
  CHECK(run.source.hold_reason(run.data) == nullptr);  // resumed
  CHECK(held_cycles >= 2);
  CHECK(held_cycles <= 45);        // at most two refreshes: the one in flight, the held state's
  CHECK(status.compute_s >= 0.5);  // the throttle counts in the refresh time
  CHECK(run.source.fault_age_s() >= 2.0);  // 4 refreshes, or max_age_s
  REQUIRE(run.source.prepare(run.data, now_s()));
  run.step(++k);  // and steps again
}

TEST_CASE("After a reset the compliance worker linearises the new state, not the old one",
          "[async]") {
  const config::Scenario scenario = push_scenario();
  Push async(scenario, free_running(5.0));
  for (int k = 1; k <= 80; ++k) {
    async.step(k);  // no pause: the last requests are still waiting for the worker
  }
  async.data = fem::InsertionData(async.model);  // back to rest
  async.source.start(async.data, now_s());
  Push sync(scenario, kSync);
  double tip_gap_m = 0.0;
  double gel_gap_m = 0.0;
  int least_age_steps = 0;  // negative: a linearisation of a state from before the reset
  for (int k = 1; k <= 60; ++k) {
    sync.step(k);
    REQUIRE(async.source.prepare(async.data, now_s()));
    least_age_steps = std::min(least_age_steps, async.source.status(async.data, now_s()).age_steps);
    async.step(k);
    tip_gap_m = std::max(tip_gap_m, (async.data.needle.tip() - sync.data.needle.tip()).norm());
    gel_gap_m =
        std::max(gel_gap_m, (async.data.x_gel - sync.data.x_gel).colwise().norm().maxCoeff());
    std::this_thread::sleep_for(std::chrono::milliseconds(25));
  }
  CHECK(least_age_steps == 0);
  CHECK(tip_gap_m < 2e-4);  // measured 1e-12 (the worker keeps up), 7e-5 with the old state
  CHECK(gel_gap_m < 2e-4);
}
