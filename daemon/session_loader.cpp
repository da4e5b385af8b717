#include "daemon/session_loader.hpp"

#include <chrono>
#include <stdexcept>
#include <thread>

#include <spdlog/fmt/fmt.h>
#include <spdlog/spdlog.h>

#include "config/config_error.hpp"
#include "ipc/sample_checks.hpp"
#include "runtime/compliance_source.hpp"
#include "runtime/thread_pools.hpp"
#include "runtime/thread_scheduling.hpp"

namespace needlesteer::daemon {

namespace {

// daemon.worker_realtime_priority, when the worker may have it: below a control thread that gets
// its own (were the control thread's refused, the busy worker would run above it), and on a
// machine with a core beside the worker's (on one, the worker would leave the daemon's ordinary
// threads, the publisher's and DDS's, only the kernel's real-time throttling margin).
int worker_priority(const config::DaemonConfig& daemon) {
  if (daemon.worker_realtime_priority <= 0) {
    return 0;
  }
  if (std::thread::hardware_concurrency() < 2) {
    spdlog::warn("compliance worker: ordinary scheduling, not SCHED_FIFO {}: one CPU only",
                 daemon.worker_realtime_priority);
    return 0;
  }
  if (const std::string refused = runtime::realtime_refused(daemon.realtime_priority);
      !refused.empty()) {
    spdlog::warn(
        "compliance worker: ordinary scheduling, not SCHED_FIFO {}: the control "
        "thread's priority {} is refused ({})",
        daemon.worker_realtime_priority, daemon.realtime_priority, refused);
    return 0;
  }
  return daemon.worker_realtime_priority;
}

// The BLAS's width (OpenBLAS's is the process's). In the sync and lock-step modes the control
// thread factorises the gel itself, and does it single-threaded: it then waits on no pool thread
// of lower priority, and its commands are a function of its inputs bit for bit however loaded the
// machine. With the pool (2 threads on 2 cores), a lock-step 300-node step took 62 ms (median)
// instead of 10 beside stress-ng, and the commands' last bits changed from run to run. A
// free-running worker sets its own width (compliance.worker_threads) when it starts.
void limit_control_thread_blas(const config::ComplianceConfig& compliance) {
  if (runtime::linearises_in_stepping_thread(compliance)) {
    runtime::limit_blas_threads(1);
  }
}

}  // namespace

std::unique_ptr<InsertionSession> daemon_session(const config::Scenario& scenario,
                                                 runtime::SessionSeam* seam) {
  limit_control_thread_blas(scenario.compliance);
  auto session = std::make_unique<InsertionSession>(scenario, runtime::Controller::inverse, nullptr,
                                                    seam, worker_priority(scenario.daemon));
  for (const std::string& refused : session->worker_scheduling_refused()) {
    spdlog::warn("compliance worker: {}", refused);
  }
  return session;
}

std::string trajectory_layer(const ipc::Trajectory& sample) {
  if (fem::FaultText reason; !ipc::accept_trajectory(sample, reason)) {
    throw std::invalid_argument(reason.c_str());
  }
  const auto count = static_cast<int>(sample.point_count);
  std::string layer = "[trajectory]\npoints_m = [\n";
  for (int i = 0; i < count; ++i) {
    const double* p = &sample.points_g_m[3 * i];
    layer += fmt::format("  [{:.17g}, {:.17g}, {:.17g}],\n", p[0], p[1], p[2]);
  }
  return layer + "]\n";
}

SessionLoader::SessionLoader(ScenarioWithLayer scenario_with, SessionExchange& exchange,
                             config::Scenario first, runtime::SessionSeam* seam)
    : scenario_with_(std::move(scenario_with)),
      exchange_(exchange),
      newest_(std::move(first)),
      seam_(seam) {}

void SessionLoader::submit(const ipc::Trajectory& sample) { samples_.publish(sample); }

void SessionLoader::run(const std::atomic<bool>& stop) {
  while (!stop.load(std::memory_order_relaxed)) {
    bool worked = false;
    try {
      worked = work();
    } catch (const std::exception& error) {  // the fault boundary of the loader thread
      spdlog::error("session loader: {}", error.what());
    }
    if (!worked) {
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
  }
  exchange_.free_retired();
}

bool SessionLoader::work() {
  exchange_.free_retired();
  ipc::Trajectory sample{};
  if (samples_.read_new(sample)) {
    load(sample);
    return true;
  }
  if (exchange_.take_fresh_session_request()) {
    // A session offered and not taken yet is as fresh as a new one: the reset takes it.
    if (!exchange_.has_offer()) {
      build_fresh();
    }
    return true;
  }
  return false;
}

// A build that fails answers the reset with the reason (the status's, needlectl's), and the
// daemon stays in FAULT.
void SessionLoader::build_fresh() {
  try {
    const auto start = std::chrono::steady_clock::now();
    auto session = daemon_session(newest_, seam_);
    session->set_trajectory_sequence_number(newest_sequence_);
    spdlog::info("reset: a fresh session built in {:.2f} s",
                 std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    exchange_.offer(std::move(session));
  } catch (const std::exception& error) {
    spdlog::error("reset: the fresh session could not be built: {}", error.what());
    exchange_.fail_fresh_session(error.what());
  }
}

void SessionLoader::load(const ipc::Trajectory& sample) {
  const std::string source = fmt::format("trajectory sample {}", sample.sequence_number);
  try {
    const auto start = std::chrono::steady_clock::now();
    config::Scenario scenario = scenario_with_(trajectory_layer(sample), source);
    auto session = daemon_session(scenario, seam_);
    session->set_trajectory_sequence_number(sample.sequence_number);
    spdlog::info("{}: {} points, path {:.1f} mm, session built in {:.1f} s", source,
                 sample.point_count, session->path_length_m() * 1e3,
                 std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    exchange_.offer(std::move(session));
    newest_ = std::move(scenario);
    newest_sequence_ = sample.sequence_number;
  } catch (const config::ConfigError& error) {  // names the sample, the key and the value
    spdlog::warn("refused: {}", error.what());
    exchange_.reject(sample.sequence_number, error.what());
  } catch (const std::exception& error) {
    spdlog::warn("{} refused: {}", source, error.what());
    exchange_.reject(sample.sequence_number, fmt::format("{}: {}", source, error.what()));
  }
}

}  // namespace needlesteer::daemon
