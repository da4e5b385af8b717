#include "runtime/compliance_source.hpp"

#include <pthread.h>

#include <algorithm>
#include <chrono>
#include <stdexcept>

#include "runtime/thread_pools.hpp"
#include "runtime/thread_scheduling.hpp"

namespace needlesteer::runtime {

namespace {

bool lockstep(const config::ComplianceConfig& config) {
  return config.mode == config::ComplianceMode::async && config.refresh_every_steps > 0;
}

bool free_running(const config::ComplianceConfig& config) {
  return config.mode == config::ComplianceMode::async && config.refresh_every_steps == 0;
}

// The steps over which the tip's speed and the commits' period are taken.
constexpr int kSpeedWindowSteps = 8;
// The lead covers this many times the tip's expected travel until a newer linearisation is used.
constexpr double kLeadMargin = 2.0;

}  // namespace

double compliance_clock_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

bool linearises_in_stepping_thread(const config::ComplianceConfig& config) {
  return !free_running(config);
}

ComplianceSource::ComplianceSource(const fem::InsertionModel& model,
                                   const config::ComplianceConfig& config, SessionSeam* seam,
                                   int worker_priority)
    : model_(model),
      config_(config),
      seam_(seam),
      request_(model),
      linearizer_(model),
      worker_priority_(worker_priority) {
  if (free_running(config_)) {
    requests_ = std::make_unique<runtime::LatestValue<fem::LinearizationRequest>>(
        [&model] { return fem::LinearizationRequest(model); });
    results_ = std::make_unique<runtime::LatestValue<fem::GelLinearization>>();
  }
}

ComplianceSource::~ComplianceSource() { stop_worker(); }

void ComplianceSource::start(const fem::InsertionData& data, double now_s) {
  if (sync()) {
    return;
  }
  stop_worker();
  fem::fill_request(model_, data, now_s, request_);
  remember_commit(data, now_s);
  steps_since_refresh_ = 0;
  if (lockstep(config_)) {
    linearizer_.compute(model_, request_, lockstep_);
    return;
  }
  // A request of the state before a reset, not taken yet, must not be linearised now.
  requests_->take_new();
  linearizer_.compute(model_, request_, results_->write_slot());
  results_->publish_written();
  results_->take_new();
  stop_.store(false);
  worker_failed_.store(false);
  worker_scheduled_.store(false);
  worker_ = std::thread([this] {
    schedule_worker();
    worker_scheduled_.store(true, std::memory_order_release);
    worker_scheduled_.notify_one();
    run_worker();
  });
  worker_scheduled_.wait(false, std::memory_order_acquire);  // its scheduling_refused_ written
  if (pthread_getcpuclockid(worker_.native_handle(), &worker_clock_) != 0) {
    worker_clock_ = CLOCK_MONOTONIC;  // no CPU clock: a heartbeat that never stops
  }
  worker_cpu_s_ = -1.0;
}

// The worker's first act, before its BLAS pool may grow (limit_blas_threads): its priority, and
// the pool's.
void ComplianceSource::schedule_worker() {
  name_this_thread("ns-worker");
  scheduling_refused_ = make_blas_pool_realtime(worker_priority_);
  if (std::string refused = make_realtime(pthread_self(), worker_priority_); !refused.empty()) {
    scheduling_refused_.insert(scheduling_refused_.begin(), std::move(refused));
  }
}

// Since the first reading while stale (worker_cpu_s_ < 0), or since the CPU time last changed.
double ComplianceSource::worker_silent_s(double now_s) {
  timespec cpu{};
  if (clock_gettime(worker_clock_, &cpu) == 0) {  // else the thread ended: silent
    const double cpu_s = static_cast<double>(cpu.tv_sec) + 1e-9 * static_cast<double>(cpu.tv_nsec);
    if (cpu_s != worker_cpu_s_) {
      worker_cpu_s_ = cpu_s;
      worker_ran_at_s_ = now_s;
    }
  }
  return now_s - worker_ran_at_s_;
}

void ComplianceSource::stop_worker() {
  if (worker_.joinable()) {
    stop_.store(true);
    worker_.join();
  }
}

void ComplianceSource::run_worker() {
  limit_blas_threads(worker_pool_threads(config_.worker_threads));
  try {
    while (!stop_.load(std::memory_order_relaxed)) {
      if (!requests_->take_new()) {
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
        continue;
      }
      const double taken_s = compliance_clock_s();
      if (seam_ != nullptr) {
        seam_->before_refresh();  // a test's slow or failing worker
      }
      fem::GelLinearization& result = results_->write_slot();
      linearizer_.compute(model_, requests_->current(), result);
      result.compute_s = compliance_clock_s() - taken_s;  // the refresh, a test's delay too
      results_->publish_written();
    }
  } catch (const std::exception& error) {  // the worker thread's fault boundary
    worker_fault_.format("the compliance worker failed: %s", error.what());
    worker_failed_.store(true, std::memory_order_release);
  }
}

const fem::GelLinearization& ComplianceSource::newest() const {
  return lockstep(config_) ? lockstep_ : results_->current();
}

double ComplianceSource::progress_factor(const fem::InsertionData& data) {
  if (!free_running(config_) || worker_failed_.load(std::memory_order_acquire)) {
    return 1.0;  // a failed worker is prepare()'s fault, not a wait
  }
  results_->take_new();
  const double moved_m = (data.needle.tip() - newest().p_WTip).norm();
  const double half_m = 0.5 * config_.hold_distance_m;
  return std::clamp((config_.hold_distance_m - moved_m) / half_m, 0.0, 1.0);
}

const char* ComplianceSource::hold_reason(const fem::InsertionData& data) {
  return progress_factor(data) > 0.0
             ? nullptr
             : "waiting for the compliance worker: the tip is compliance.hold_distance_m from "
               "where the gel's newest linearisation has it";
}

double ComplianceSource::fault_age_s() const {
  return free_running(config_) ? std::max(config_.max_age_s, kFaultRefreshes * newest().compute_s)
                               : config_.max_age_s;
}

bool ComplianceSource::worker_working(const fem::InsertionData& data, double now_s) {
  if (!free_running(config_)) {
    return true;
  }
  if (worker_failed_.load(std::memory_order_acquire)) {
    fault_ = worker_fault_;
    return false;
  }
  results_->take_new();
  const double age_s = status(data, now_s).age_s;
  if (age_s <= fault_age_s()) {
    worker_cpu_s_ = -1.0;  // the worker's CPU time is read (a syscall) only while stale
    return true;
  }
  const double silent_s = worker_silent_s(now_s);
  if (silent_s > config_.max_age_s) {
    fault_.format(
        "stale linearisation: %.3f s old, beyond compliance.max_age_s = %.3f s and %.0f times "
        "the worker's last refresh (%.3f s), and the worker has not run for %.3f s: the "
        "compliance worker stopped",
        age_s, config_.max_age_s, kFaultRefreshes, newest().compute_s, silent_s);
    return false;
  }
  return true;
}

bool ComplianceSource::prepare(fem::InsertionData& data, double now_s) {
  data.gel_linearization = nullptr;
  if (sync()) {
    return true;
  }
  if (!worker_working(data, now_s)) {
    return false;
  }
  data.gel_linearization = &newest();
  return true;
}

void ComplianceSource::committed(const fem::InsertionData& data, double now_s) {
  if (sync()) {
    return;
  }
  remember_commit(data, now_s);
  if (lockstep(config_)) {
    if (++steps_since_refresh_ >= config_.refresh_every_steps) {
      steps_since_refresh_ = 0;
      fem::fill_request(model_, data, now_s, request_);
      request_.lead_m = lead_m(data);
      linearizer_.compute(model_, request_, lockstep_);
    }
    return;
  }
  fem::LinearizationRequest& request = requests_->write_slot();
  fem::fill_request(model_, data, now_s, request);
  request.lead_m = lead_m(data);
  requests_->publish_written();
}

void ComplianceSource::remember_commit(const fem::InsertionData& data, double now_s) {
  const auto slot = static_cast<std::size_t>(data.steps) % commit_times_s_.size();
  commit_times_s_[slot] = now_s;
  commit_tips_m_[slot] = data.needle.tip();
}

// How far the tip may go before a newer linearisation than the one requested now is in use: its
// travel per step over the last steps, times the steps until then (lock-step: the refresh
// interval; free-running: the worker's refresh time over the commits' period, and one more), with
// a margin; at most one anchor spacing, and with a free-running worker at most hold_distance_m
// (the session holds there).
double ComplianceSource::lead_m(const fem::InsertionData& data) const {
  const double spacing_m = model_.interaction.anchor_spacing_m;
  const double most_m =
      free_running(config_) ? std::min(spacing_m, config_.hold_distance_m) : spacing_m;
  const int steps = std::min(data.steps, kSpeedWindowSteps);
  if (steps < 1) {
    return most_m;  // no speed to go by yet
  }
  const int size = static_cast<int>(commit_times_s_.size());
  const auto slot = [size](int step) { return static_cast<std::size_t>(step % size); };
  const double travel_m =
      (commit_tips_m_[slot(data.steps)] - commit_tips_m_[slot(data.steps - steps)]).norm() / steps;
  double steps_ahead = config_.refresh_every_steps;
  if (free_running(config_)) {
    const double period_s =
        (commit_times_s_[slot(data.steps)] - commit_times_s_[slot(data.steps - steps)]) / steps;
    steps_ahead = newest().compute_s / std::max(period_s, 1e-6) + 1.0;
  }
  return std::min(kLeadMargin * travel_m * steps_ahead, most_m);
}

LinearizationStatus ComplianceSource::status(const fem::InsertionData& data, double now_s) const {
  if (sync()) {
    return {};
  }
  const fem::GelLinearization& linearization = newest();
  const int age_steps = data.steps - linearization.source_step;
  const int size = static_cast<int>(commit_times_s_.size());
  // The first step after the linearised state (or the oldest remembered).
  const int first_after = std::max(linearization.source_step + 1, data.steps - size + 1);
  const double age_s =
      age_steps <= 0 ? 0.0 : now_s - commit_times_s_[static_cast<std::size_t>(first_after % size)];
  return {linearization.version, age_steps, age_s, linearization.compute_s};
}

}  // namespace needlesteer::runtime
