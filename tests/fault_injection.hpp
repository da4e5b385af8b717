#pragma once
// The faults the tests inject into a session through its seam (runtime/session_seam.hpp), to see
// the fault boundaries at work: a step that throws (as a CHOLMOD wrapper or bad_alloc would), a
// slow step (overruns; a stalled loop for the watchdog), an inverse step whose Jacobian
// perturbation is NaN from the third step (J not finite), a compliance worker that throws, waits
// (as a blocked one would: no CPU time) or works on (as a starved or slow one does: its CPU time
// advances). Set the fields before the session is built: the control and worker threads read
// them.
#include <chrono>
#include <limits>
#include <stdexcept>
#include <thread>

#include "runtime/session_seam.hpp"

namespace needlesteer::testing {

struct FaultInjection final : runtime::SessionSeam {
  bool step_throws = false;
  double step_delay_s = 0.0;
  bool jacobian_nan = false;
  bool worker_throws = false;
  double worker_delay_s = 0.0;  ///< asleep before each refresh
  double worker_busy_s = 0.0;   ///< busy (spinning) before each refresh

  void before_step(int steps, fem::InverseOptions& options) override {
    if (step_throws) {
      throw std::runtime_error("injected fault (step_throws)");
    }
    if (jacobian_nan && steps >= 2) {
      options.dq_rad = std::numeric_limits<double>::quiet_NaN();
    }
    std::this_thread::sleep_for(std::chrono::duration<double>(step_delay_s));
  }

  void before_refresh() override {
    if (worker_throws) {
      throw std::runtime_error("injected fault (worker_throws)");
    }
    std::this_thread::sleep_for(std::chrono::duration<double>(worker_delay_s));
    const auto busy_until =
        std::chrono::steady_clock::now() + std::chrono::duration<double>(worker_busy_s);
    while (std::chrono::steady_clock::now() < busy_until) {
    }
  }
};

}  // namespace needlesteer::testing
