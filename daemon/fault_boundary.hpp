#pragma once
// A DDS thread's fault boundary (ARCHITECTURE.md section 5c, "Fault boundaries"): one round of its
// work; what the round throws is logged and handed to the control loop, which goes to FAULT with
// the reason, and the thread goes on.
#include <chrono>
#include <exception>
#include <thread>

#include <spdlog/spdlog.h>

#include "fem/sim/fault_text.hpp"
#include "runtime/latest_value.hpp"

namespace needlesteer::daemon {

/// Runs one round of the thread's work; what it throws is logged and written to `faults`.
template <class Round>
void guarded(const char* thread, runtime::LatestValue<fem::FaultText>& faults, const Round& round) {
  try {
    round();
  } catch (const std::exception& error) {
    spdlog::error("{} thread: {}", thread, error.what());
    fem::FaultText& reason = faults.write_slot();
    reason.format("the %s thread failed: %s", thread, error.what());
    faults.publish_written();
    std::this_thread::sleep_for(std::chrono::milliseconds(100));  // no flood of a lasting failure
  }
}

}  // namespace needlesteer::daemon
