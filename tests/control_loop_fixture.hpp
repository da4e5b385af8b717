#pragma once
// A daemon's control loop in the test's process, on its own session (and session exchange), fed
// through its mailboxes as the DDS input thread would, on a clock of the test's: each cycle is
// one period after the last, so that runs are repeatable however loaded the machine.
#include <memory>
#include <string>
#include <vector>

#include "config/scenario_loader.hpp"
#include "daemon/control_loop.hpp"
#include "daemon/session_exchange.hpp"

namespace needlesteer::testing {

/// The built-in scenario on a coarse gel (a model built in a fraction of a second), overridden.
inline config::Scenario small_scenario(std::vector<std::string> overrides = {}) {
  // No DDS here, so no discovery to wait for (tests/restart_safety_test.cpp waits).
  overrides.insert(overrides.begin(), {"gel.target_nodes=600", "daemon.discovery_wait_s=0"});
  return config::load_scenario(std::nullopt, overrides);
}

/// The scenario's loop settings (daemon::loop_settings) with a status and a view every cycle, so
/// that a test sees each cycle's and every cycle runs the status's encoding and the view's taking.
inline daemon::LoopSettings every_cycle_status(const config::Scenario& scenario) {
  daemon::LoopSettings settings = daemon::loop_settings(scenario);
  settings.status_every_cycles = 1;
  settings.view_every_cycles = 1;
  return settings;
}

// In the order of construction (the loop runs the exchange's session), not the tightest packing.
struct LoopFixture {
  daemon::SessionExchange exchange;
  daemon::ControlInputs inputs;
  daemon::ControlOutputs outputs;
  daemon::ControlLoop loop;
  daemon::CycleSamples samples{};  ///< the newest cycle's
  ipc::Status status{};            ///< the newest
  double period_s;
  std::int64_t now_ns = 1'000'000'000;
  std::uint32_t setpoints = 0;
  double setpoint = 0.0;
  double setpoint_per_cycle = 0.0;
  bool has_setpoint = false;

  /// The loop's settings are the scenario's, with a status every cycle (every_cycle_status);
  /// seam: faults injected into the session (tests/fault_injection.hpp), which must outlive the
  /// fixture.
  explicit LoopFixture(const config::Scenario& scenario, runtime::SessionSeam* seam = nullptr)
      : exchange(std::make_unique<runtime::InsertionSession>(scenario, runtime::Controller::inverse,
                                                             nullptr, seam)),
        loop(exchange.first(), every_cycle_status(scenario), inputs, outputs, &exchange),
        period_s(1.0 / scenario.run.rate_Hz) {}

  /// From now on, c is published before every cycle (a client that publishes every period).
  void send_setpoint(double c) {
    setpoint = c;
    setpoint_per_cycle = 0.0;
    has_setpoint = true;
  }

  /// From now on, before every cycle a setpoint per_cycle further than the last one sent (from
  /// 0): a client that ramps c along the path.
  void ramp_setpoint(double per_cycle) {
    setpoint_per_cycle = per_cycle;
    has_setpoint = true;
  }

  /// One cycle, a period after the last; its samples and the newest status kept.
  void cycle() {
    now_ns += static_cast<std::int64_t>(period_s * 1e9);
    if (has_setpoint) {
      setpoint += setpoint_per_cycle;
      inputs.setpoint.publish({setpoint, ++setpoints, now_ns});
    }
    loop.cycle(now_ns);
    while (outputs.cycles.pop(samples)) {
    }
    outputs.status.read_new(status);
  }

  [[nodiscard]] robot::JointVector commanded() const {
    return Eigen::Map<const robot::JointVector>(samples.command.position_rad);
  }
  [[nodiscard]] daemon::State state() const { return loop.machine().state(); }
};

}  // namespace needlesteer::testing
