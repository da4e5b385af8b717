#pragma once
// Percentiles of measured values (step times, latencies, intervals), by the one rule every program
// reports them with: the q-quantile of n values is the value at rank floor(q (n - 1)) of them
// sorted, with no interpolation, so that every figure reported is one that was measured (of an
// even count, the median is the lower middle value). The values are the caller's, reordered in
// place: nothing is allocated, and the daemon's control thread takes them of a copy on its stack.
// Real-time safe (the vector overload aside).
#include <algorithm>
#include <cstddef>
#include <span>
#include <vector>

namespace needlesteer::runtime {

/// The rank of the q-quantile (q in [0, 1]) among n > 0 sorted values.
inline std::size_t quantile_rank(std::size_t n, double q) {
  return static_cast<std::size_t>(q * static_cast<double>(n - 1));
}

/// The q-quantile of values, which it reorders (std::nth_element); 0 when there are none.
inline double quantile_in_place(std::span<double> values, double q) {
  if (values.empty()) {
    return 0.0;
  }
  const auto at = values.begin() + static_cast<std::ptrdiff_t>(quantile_rank(values.size(), q));
  std::nth_element(values.begin(), at, values.end());
  return *at;
}

/// The q-quantile of a copy of values (the copy allocates: not for the control thread).
inline double quantile(std::vector<double> values, double q) {
  return quantile_in_place(values, q);
}

/// What the daemon's status and the benches give of a set of durations.
struct Percentiles {
  double p50 = 0.0;
  double p99 = 0.0;
  double max = 0.0;
};

/// The median, the 99th percentile and the largest of values, which it reorders: two selections
/// and a scan, O(n) (the status makes them of 2 x 512 values every few cycles: no full sort);
/// zeros when none.
inline Percentiles percentiles_in_place(std::span<double> values) {
  if (values.empty()) {
    return {};
  }
  const auto p99 = values.begin() + static_cast<std::ptrdiff_t>(quantile_rank(values.size(), 0.99));
  std::nth_element(values.begin(), p99, values.end());  // what precedes p99 is no larger
  const auto p50 = values.begin() + static_cast<std::ptrdiff_t>(quantile_rank(values.size(), 0.5));
  std::nth_element(values.begin(), p50, p99);
  return {*p50, *p99, *std::max_element(p99, values.end())};
}

}  // namespace needlesteer::runtime
