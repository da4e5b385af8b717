#pragma once
// Benchmark helpers: medians of repeated timed batches, and a note of the machine they ran on.
#include <chrono>
#include <string>
#include <vector>

#include "app/machine_description.hpp"
#include "runtime/percentiles.hpp"

namespace needlesteer::bench {

/// Median over `repeats` batches of the time per call of fn (each batch calls it `batch` times),
/// ns.
template <class F>
double median_ns_per_call(F&& fn, int repeats = 21, int batch = 1000) {
  std::vector<double> samples;
  for (int r = 0; r < repeats; ++r) {
    const auto start = std::chrono::steady_clock::now();
    for (int i = 0; i < batch; ++i) {
      fn();
    }
    const auto stop = std::chrono::steady_clock::now();
    samples.push_back(std::chrono::duration<double, std::nano>(stop - start).count() / batch);
  }
  return runtime::quantile_in_place(samples, 0.5);
}

using app::machine_description;

}  // namespace needlesteer::bench
