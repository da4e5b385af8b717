#include "daemon/cycle_clock.hpp"

namespace needlesteer::daemon {

std::int64_t CycleClock::finish_cycle(std::int64_t now_ns) {
  ++counts_.cycles;
  const std::int64_t next_ns = deadline_ns_ + period_ns_;
  if (now_ns <= next_ns) {
    deadline_ns_ = next_ns;
    return deadline_ns_;
  }
  ++counts_.overruns;
  // The first deadline of the grid start + k period strictly after now.
  const std::int64_t k = (now_ns - start_ns_) / period_ns_ + 1;
  const std::int64_t first_ahead_ns = start_ns_ + k * period_ns_;
  counts_.skipped += static_cast<std::uint64_t>((first_ahead_ns - next_ns) / period_ns_);
  deadline_ns_ = first_ahead_ns;
  return deadline_ns_;
}

}  // namespace needlesteer::daemon
