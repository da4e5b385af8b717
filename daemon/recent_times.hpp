#pragma once
// The last N durations of something the control loop measures every cycle (step times, wake-up
// latencies), and their percentiles for the status (runtime/percentiles.hpp's rule). A fixed
// ring: adding and the percentiles never allocate (the percentiles select in a copy on the stack).
// Real-time safe.
#include <algorithm>
#include <array>
#include <cstddef>
#include <span>

#include "runtime/percentiles.hpp"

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
    std::array<double, N> recent = ring_;
    const runtime::Percentiles p =
        runtime::percentiles_in_place(std::span(recent).first(std::min(count_, N)));
    return {p.p50, p.p99, p.max};
  }

 private:
  std::array<double, N> ring_{};
  std::size_t count_ = 0;
};

}  // namespace needlesteer::daemon
