#pragma once
// The last N durations of something the control loop measures every cycle (step times, wake-up
// latencies), and their percentiles for the status. A fixed ring: adding and the percentiles
// never allocate (the percentiles sort a copy on the stack). Real-time safe.
#include <algorithm>
#include <array>
#include <cstddef>

namespace needlesteer::daemon {

template <std::size_t N>
class RecentTimes {
 public:
  void add(double seconds) { ring_[count_++ % N] = seconds; }
  [[nodiscard]] bool empty() const { return count_ == 0; }

  struct Summary {
    double p50_s = 0.0;
    double p99_s = 0.0;
    double max_s = 0.0;
  };

  /// Over the last min(N, added) values; zeros when none.
  [[nodiscard]] Summary summary() const {
    const std::size_t n = std::min(count_, N);
    if (n == 0) {
      return {};
    }
    std::array<double, N> sorted = ring_;
    const auto end = sorted.begin() + static_cast<std::ptrdiff_t>(n);
    std::sort(sorted.begin(), end);
    const auto at = [&](double fraction) {
      return sorted[static_cast<std::size_t>(fraction * static_cast<double>(n - 1))];
    };
    return {at(0.5), at(0.99), sorted[n - 1]};
  }

 private:
  std::array<double, N> ring_{};
  std::size_t count_ = 0;
};

}  // namespace needlesteer::daemon
