#include "daemon/daemon.hpp"

#include <algorithm>
#include <csignal>
#include <ctime>
#include <thread>

#include <spdlog/fmt/fmt.h>
#include <spdlog/spdlog.h>

#include "app/stop_signals.hpp"
#include "daemon/secure_participant.hpp"
#include "daemon/service_notify.hpp"
#include "ipc/dds_settings.hpp"
#include "runtime/thread_scheduling.hpp"

namespace needlesteer::daemon {

ipc::DdsSettings dds_settings(const config::DaemonConfig& daemon) {
  ipc::DdsSettings settings = ipc::dds_settings(daemon, "needlesteerd");
  settings.config = ipc::with_security(settings.config, daemon.security);
  return settings;
}

namespace {

sigset_t stop_signals() {
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGTERM);
  sigaddset(&set, SIGINT);
  return set;
}

}  // namespace

// Handled as well as blocked: a thread that started before main with them unblocked would
// otherwise take one with the default action. OpenBLAS's pool was such a thread
// (/proc/PID/task/*/status); needlesteerd_main starts it again once they are blocked.
void block_stop_signals() {
  app::flag_stop_signals();
  const sigset_t set = stop_signals();
  pthread_sigmask(SIG_BLOCK, &set, nullptr);
}

namespace {

// Waits up to `timeout` for SIGTERM or SIGINT (blocked here, so they queue; or taken by a thread
// that did not block them, and flagged): true when one came.
bool stop_signal_within(std::chrono::milliseconds timeout) {
  const sigset_t set = stop_signals();
  const timespec wait{static_cast<time_t>(timeout.count() / 1000),
                      static_cast<long>(timeout.count() % 1000) * 1'000'000};
  return app::stop_signalled() || sigtimedwait(&set, nullptr, &wait) > 0 || app::stop_signalled();
}

}  // namespace

Daemon::Daemon(const config::Scenario& scenario, ScenarioWithLayer scenario_with,
               runtime::SessionSeam* seam)
    : sessions_(daemon_session(scenario, seam)),
      scenario_(scenario),
      loader_(std::move(scenario_with), sessions_, scenario, seam),
      participant_(create_participant(scenario, dds_settings(scenario.daemon))),
      dds_inputs_(participant_, inputs_, loader_, scenario),
      publisher_(participant_, outputs_, scenario, sessions_.first().mesh(),
                 inputs_.publisher_thread_fault),
      loop_(sessions_.first(), loop_settings(scenario), inputs_, outputs_, &sessions_) {
  if (scenario.ros2.enabled) {
    const std::string& name_space = scenario.daemon.robot_namespace;
    node_info_.emplace(participant_, "/" + name_space, ipc::ros2::kNodeName);
  }
}

// Alive: a cycle ended within the last four periods, or half a second when a period is shorter
// (a sync step at the paper's mesh sizes takes longer than the 25 ms period: it overruns, which
// the status counts, but the loop still cycles).
bool Daemon::healthy() const {
  const double allowed_s = std::max(4.0 / scenario_.run.rate_Hz, 0.5);
  const std::int64_t age_ns =
      monotonic_ns() - outputs_.heartbeat_ns.load(std::memory_order_acquire);
  return static_cast<double>(age_ns) * 1e-9 <= allowed_s && outputs_.state.load() != State::fault;
}

void Daemon::supervise() {
  const auto interval = watchdog_interval();
  const auto tick = interval ? std::chrono::duration_cast<std::chrono::milliseconds>(*interval / 4)
                             : std::chrono::milliseconds(250);
  int ticks = 0;
  bool ready = false;
  while (!stop_signal_within(std::max(tick, std::chrono::milliseconds(10)))) {
    if (healthy()) {
      notify_watchdog();
    }
    // READY once the control loop takes actions (after daemon.discovery_wait_s): a client that
    // waits for it finds its START taken at once.
    if (!ready && outputs_.taking_actions.load(std::memory_order_relaxed)) {
      ready = true;
      notify_ready("READY, waiting for a start command");
    }
    if (++ticks % 4 == 0) {
      notify_status(fmt::format("{}, {} cycles, {} overruns", to_string(outputs_.state.load()),
                                outputs_.cycle_count.load(std::memory_order_relaxed),
                                outputs_.overrun_count.load(std::memory_order_relaxed)));
    }
  }
}

namespace {

// Whose datagrams the participant takes (daemon.dds_interface, ipc/interface_filter.hpp).
std::string interfaces_taken(const std::string& dds_interface) {
  if (dds_interface.empty()) {
    return "every interface";
  }
  return dds_interface == "lo" ? "lo only" : dds_interface + " and lo only";
}

}  // namespace

int Daemon::run() {
  if (scenario_.daemon.lock_memory) {
    if (const std::string refused = runtime::lock_memory(); !refused.empty()) {
      spdlog::warn("{}", refused);
    }
  }
  outputs_.heartbeat_ns.store(monotonic_ns());
  const runtime::RealtimeRequest request{scenario_.daemon.realtime_priority, scenario_.daemon.cpu};
  std::thread control([&] {
    runtime::name_this_thread("ns-control");
    for (const std::string& refused : runtime::make_thread_realtime(request)) {
      spdlog::warn("control thread: {}", refused);  // before the loop: logging is allowed
    }
    loop_.run(stop_);
  });
  std::thread inputs([&] {
    runtime::name_this_thread("ns-dds-input");
    dds_inputs_.run(stop_);
  });
  std::thread loader([&] {
    runtime::name_this_thread("ns-loader");
    loader_.run(stop_);
  });
  std::thread publisher([&] {
    runtime::name_this_thread("ns-publisher");
    publisher_.run(stop_);
  });
  spdlog::info("needlesteerd ready: {} Hz, {} nodes, DDS domain {} over {} from {}{}",
               scenario_.run.rate_Hz, sessions_.first().model().gel.mesh.node_count(),
               scenario_.daemon.dds_domain,
               publisher_.shared_memory() ? "shared memory (iceoryx)" : "the network (UDP)",
               interfaces_taken(scenario_.daemon.dds_interface),
               scenario_.daemon.security.enabled() ? ", DDS Security on" : "");
  supervise();
  notify_stopping();
  spdlog::info("stopping");
  stop_ = true;
  control.join();
  inputs.join();
  loader.join();
  publisher.join();
  spdlog::info("stopped after {} cycles, {} overruns, {} skipped", loop_.counts().cycles,
               loop_.counts().overruns, loop_.counts().skipped);
  return 0;
}

}  // namespace needlesteer::daemon
