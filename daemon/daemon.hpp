#pragma once
// needlesteerd's threads and their life (ARCHITECTURE.md section 3). The main thread builds the
// model and the DDS entities (so Cyclone's threads are ordinary ones), starts the control, input
// and publisher threads, tells systemd it is ready, then waits for SIGTERM or SIGINT, sending
// WATCHDOG while the control loop is healthy; on the signal it stops the threads and returns.
#include <atomic>
#include <optional>

#include "config/scenario.hpp"
#include "daemon/control_loop.hpp"
#include "daemon/dds_inputs.hpp"
#include "daemon/dds_publisher.hpp"
#include "daemon/session_exchange.hpp"
#include "daemon/session_loader.hpp"
#include "ipc/participant.hpp"
#include "ipc/ros2_node_info.hpp"
#include "runtime/insertion_session.hpp"

namespace needlesteer::daemon {

/// The DDS settings of [daemon]: its domain and configuration (the built-in loopback one when
/// none is named).
ipc::DdsSettings dds_settings(const config::DaemonConfig& daemon);

// In the order of construction (the DDS endpoints need the participant, the loop the sessions),
// not the tightest packing: one object per process.
// NOLINTNEXTLINE(clang-analyzer-optin.performance.Padding)
class Daemon {
 public:
  /// Builds everything the threads use; throws on a bad configuration or DDS set-up.
  /// scenario_with makes the scenario of a trajectory received over DDS (session_loader.hpp).
  /// seam: a test's, in every session (runtime/session_seam.hpp); null in production.
  Daemon(const config::Scenario& scenario, ScenarioWithLayer scenario_with,
         runtime::SessionSeam* seam = nullptr);
  /// Runs until SIGTERM or SIGINT (block them in every thread first: block_stop_signals).
  /// The exit status: 0 after a clean stop.
  int run();

 private:
  [[nodiscard]] bool healthy() const;
  void supervise();

  // The cache-line aligned mailboxes first (no padding), then in the order of construction.
  ControlInputs inputs_;
  ControlOutputs outputs_;
  SessionExchange sessions_;
  const config::Scenario& scenario_;
  SessionLoader loader_;
  ipc::Participant participant_;
  DdsInputs dds_inputs_;
  DdsPublisher publisher_;
  /// needlesteerd as a ROS 2 node, once every endpoint exists (ros2.enabled).
  std::optional<ipc::ros2::NodeInfo> node_info_;
  ControlLoop loop_;
  std::atomic<bool> stop_{false};
};

/// Blocks SIGTERM and SIGINT in the calling thread and the threads it starts later, so that the
/// main thread takes them (sigtimedwait); and handles them in any thread that started before main
/// with them unblocked: a flag the main thread reads, not the default action that would end the
/// process without a clean stop. (OpenBLAS's pool was such a thread: needlesteerd_main starts it
/// again after this, runtime::restart_blas_pool.)
void block_stop_signals();

}  // namespace needlesteer::daemon
