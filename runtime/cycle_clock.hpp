#pragma once
// A fixed-rate loop's schedule (ARCHITECTURE.md section 3: the daemon's control thread, and the
// plant process's loop): cycles on absolute deadlines start + k period, so that the rate does not
// drift with the work's duration. A cycle whose work ends after the next deadline is an overrun;
// the deadlines it missed are skipped, never caught up in a burst: the next cycle starts at the
// first deadline still ahead. Pure arithmetic on nanoseconds of CLOCK_MONOTONIC, so that it is
// tested without waiting.
#include <cstdint>

namespace needlesteer::runtime {

/// CLOCK_MONOTONIC now, in nanoseconds. Real-time safe.
std::int64_t monotonic_ns();
/// Sleeps until the absolute CLOCK_MONOTONIC time deadline_ns (clock_nanosleep TIMER_ABSTIME,
/// resumed after a signal). Real-time safe.
void sleep_until(std::int64_t deadline_ns);

struct CycleCounts {
  std::uint64_t cycles = 0;    ///< cycles run
  std::uint64_t overruns = 0;  ///< cycles whose work ended after the next deadline
  std::uint64_t skipped = 0;   ///< deadlines passed without a cycle
};

class CycleClock {
 public:
  CycleClock(std::int64_t start_ns, std::int64_t period_ns)
      : start_ns_(start_ns), period_ns_(period_ns), deadline_ns_(start_ns) {}

  /// The deadline of the cycle about to run.
  [[nodiscard]] std::int64_t deadline_ns() const { return deadline_ns_; }
  [[nodiscard]] std::int64_t period_ns() const { return period_ns_; }
  [[nodiscard]] const CycleCounts& counts() const { return counts_; }

  /// The cycle's work ended at now_ns: counts it, and returns the deadline to sleep until (the
  /// next one, or after an overrun the first one later than now_ns). Real-time safe.
  std::int64_t finish_cycle(std::int64_t now_ns);

 private:
  std::int64_t start_ns_;
  std::int64_t period_ns_;
  std::int64_t deadline_ns_;
  CycleCounts counts_;
};

}  // namespace needlesteer::runtime
