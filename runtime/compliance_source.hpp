#pragma once
// Where a step's gel linearisation comes from, by compliance.mode (ARCHITECTURE.md section 2):
//  - sync: nowhere; every step linearises the gel itself (the paper's step, the reference).
//  - async, refresh_every_steps = N > 0 (lock-step): recomputed in the caller's thread after every
//    N-th committed step, from that state. No timing dependence: tests and evaluations reproduce,
//    and N = 1 is the sync step exactly (the linearisation of the state the step starts from). Bit
//    for bit on one BLAS thread, as needlesteerd runs these modes: OpenBLAS's pool of several may
//    change the last bits with the machine's load.
//  - async, refresh_every_steps = 0: the compliance worker thread linearises the newest committed
//    state as fast as it can; each step takes the newest linearisation (a triple buffer, no locks,
//    no copies on the step's side). A slow worker slows the insertion: progress_factor() falls
//    from 1 to 0 as the tip moves from half hold_distance_m to hold_distance_m away from where it
//    was in the linearised state, the callers scale the insertion's progress by it, and at 0
//    hold_reason() says so and the session holds (the state stands still) until a fresher one
//    arrives. A starved worker (a loaded machine) slows the insertion the same way. Only a worker
//    that stopped is a fault: its linearisation older than max_age_s, or than kFaultRefreshes of
//    its own last refresh time when that is longer (a large mesh), and the worker not run for
//    max_age_s. Its heartbeat is its CPU time (the kernel's count): a starved or slow worker's
//    advances, one blocked for good, or ended, does not.
//    The worker, and the BLAS pool it factorises with, may run SCHED_FIFO (below the control
//    thread: daemon.worker_realtime_priority).
// The step's side (prepare, committed) allocates nothing and never blocks. The worker is the
// compliance worker thread of ARCHITECTURE.md section 3: runtime/ owns the thread, fem/ computes.
// The worker's body is a fault boundary: what it throws ends its work, and the next prepare()
// is a fault with that reason.
#include <ctime>

#include <array>
#include <atomic>
#include <cstdint>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "config/scenario.hpp"
#include "fem/sim/fault_text.hpp"
#include "fem/sim/gel_linearization.hpp"
#include "runtime/latest_value.hpp"
#include "runtime/session_seam.hpp"

namespace needlesteer::runtime {

struct LinearizationStatus {
  std::uint64_t version = 0;  ///< 0 in sync mode
  int age_steps = 0;          ///< steps committed since the linearised state
  /// How long the steps have run on an older state's linearisation: since the first step after
  /// the linearised state was committed (0 while that state is the current one, e.g. in HOLD).
  double age_s = 0.0;
  double compute_s = 0.0;  ///< how long the worker took for it
};

/// The clock of every time ComplianceSource takes (steady, seconds).
double compliance_clock_s();

/// True when the stepping thread linearises the gel itself (sync, lock-step): no worker.
[[nodiscard]] bool linearises_in_stepping_thread(const config::ComplianceConfig& config);

class ComplianceSource {
 public:
  /// seam: a test's, called by the worker before each refresh (session_seam.hpp); null in
  /// production.
  /// worker_priority: SCHED_FIFO for the free-running worker and the BLAS pool (0: ordinary).
  ComplianceSource(const fem::InsertionModel& model, const config::ComplianceConfig& config,
                   SessionSeam* seam = nullptr, int worker_priority = 0);
  ~ComplianceSource();
  ComplianceSource(const ComplianceSource&) = delete;
  ComplianceSource& operator=(const ComplianceSource&) = delete;

  /// Start-up (allocates, may wait for the worker; a reset is a new session): the first
  /// linearisation, of data's state, computed here; then the worker runs (free-running mode).
  void start(const fem::InsertionData& data, double now_s);
  /// How fast the insertion may progress, from 1 (the linearisation is of a state near this one)
  /// to 0 (the tip has moved hold_distance_m since): 1 but with a free-running worker. Takes the
  /// newest linearisation first.
  double progress_factor(const fem::InsertionData& data);
  /// Why a step should wait for the worker (static text), or nullptr: progress_factor() is 0.
  const char* hold_reason(const fem::InsertionData& data);
  /// What start() could not get of the worker's scheduling (worker_priority), one line each.
  [[nodiscard]] const std::vector<std::string>& scheduling_refused() const {
    return scheduling_refused_;
  }
  /// Whether the free-running worker works: false, with the reason in fault() (valid until the
  /// next call), when it threw, or stopped (its linearisation older than fault_age_s() and its
  /// CPU time standing still for max_age_s). Takes the newest linearisation. True in the other
  /// modes.
  bool worker_working(const fem::InsertionData& data, double now_s);
  /// Before a step: data.gel_linearization at the newest linearisation (null in sync). False, with
  /// the reason in fault(), when the worker does not work (worker_working).
  bool prepare(fem::InsertionData& data, double now_s);
  /// The age (s) past which prepare() is a fault if the worker does not run either: max_age_s, or
  /// kFaultRefreshes of the newest linearisation's compute time when that is longer.
  [[nodiscard]] double fault_age_s() const;
  /// How many of the worker's refresh times a linearisation may be old before it is a fault: the
  /// one in flight when the session held, the held state's, and a margin for a loaded machine.
  static constexpr double kFaultRefreshes = 4.0;
  /// After a committed step: the state for the next linearisation.
  void committed(const fem::InsertionData& data, double now_s);

  [[nodiscard]] LinearizationStatus status(const fem::InsertionData& data, double now_s) const;
  [[nodiscard]] const char* fault() const { return fault_.c_str(); }
  [[nodiscard]] bool sync() const { return config_.mode == config::ComplianceMode::sync; }

 private:
  void stop_worker();
  void run_worker();
  void schedule_worker();
  /// Since when (compliance clock) the worker has not run: its CPU time read now.
  double worker_silent_s(double now_s);
  void remember_commit(const fem::InsertionData& data, double now_s);
  [[nodiscard]] double lead_m(const fem::InsertionData& data) const;
  [[nodiscard]] const fem::GelLinearization& newest() const;

  const fem::InsertionModel& model_;
  config::ComplianceConfig config_;
  SessionSeam* seam_;
  fem::LinearizationRequest request_;  ///< lock-step: the state to linearise
  fem::GelLinearization lockstep_;     ///< lock-step: the linearisation in use
  fem::GelLinearizer linearizer_;      ///< lock-step's, and the worker's
  int steps_since_refresh_ = 0;
  /// When the last steps were committed, and the tip then, by step number modulo the size.
  std::array<double, 64> commit_times_s_{};
  std::array<Eigen::Vector3d, 64> commit_tips_m_{};
  // Free-running: requests to the worker, linearisations back, each the newest only.
  std::unique_ptr<runtime::LatestValue<fem::LinearizationRequest>> requests_;
  std::unique_ptr<runtime::LatestValue<fem::GelLinearization>> results_;
  std::atomic<bool> stop_{false};
  /// The worker's fault boundary: what it threw (written before worker_failed_ is set).
  fem::FaultText worker_fault_;
  std::atomic<bool> worker_failed_{false};
  std::atomic<bool> worker_scheduled_{false};  ///< the worker applied its scheduling
  std::thread worker_;
  int worker_priority_;
  std::vector<std::string> scheduling_refused_;
  clockid_t worker_clock_{};      ///< the worker's CPU-time clock
  double worker_cpu_s_ = -1.0;    ///< its value when last read while stale; -1: not read since
  double worker_ran_at_s_ = 0.0;  ///< when it last changed (compliance clock)
  fem::FaultText fault_;
};

}  // namespace needlesteer::runtime
