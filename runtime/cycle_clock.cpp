#include "runtime/cycle_clock.hpp"

#include <ctime>

#include <cerrno>

namespace needlesteer::runtime {

namespace {
constexpr std::int64_t kSecond_ns = 1'000'000'000;
}  // namespace

std::int64_t monotonic_ns() {
  timespec now{};
  clock_gettime(CLOCK_MONOTONIC, &now);
  return static_cast<std::int64_t>(now.tv_sec) * kSecond_ns + now.tv_nsec;
}

void sleep_until(std::int64_t deadline_ns) {
  const timespec deadline{static_cast<time_t>(deadline_ns / kSecond_ns),
                          static_cast<long>(deadline_ns % kSecond_ns)};
  while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &deadline, nullptr) == EINTR) {
  }
}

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

}  // namespace needlesteer::runtime
