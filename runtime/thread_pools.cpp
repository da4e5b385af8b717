#include "runtime/thread_pools.hpp"

#include <algorithm>
#include <mutex>
#include <thread>

#include "fem/solve/loaded_function.hpp"

namespace needlesteer::runtime {

namespace {

// OpenBLAS is one of the BLAS the system may select (Debian's alternatives), so it is looked up,
// not linked.
int blas_threads() {
  auto* get_threads = fem::loaded_function<int()>("openblas_get_num_threads");
  return get_threads != nullptr ? get_threads() : 0;
}

}  // namespace

int worker_pool_threads(int configured) {
  if (configured > 0) {
    return configured;
  }
  const int hardware = static_cast<int>(std::thread::hardware_concurrency());
  return std::max(1, hardware - 1);
}

void limit_blas_threads(int threads) {
  auto* set_threads = fem::loaded_function<void(int)>("openblas_set_num_threads");
  if (set_threads != nullptr) {
    set_threads(threads);
  }
}

// The limits alive now, and the width before the first of them (0: no OpenBLAS): runs that
// overlap (two threads of a Python program) restore the caller's width once, after the last.
struct BlasLimits {
  std::mutex mutex;
  int alive = 0;
  int width_before = 0;
};

BlasLimits& blas_limits() {
  static BlasLimits limits;
  return limits;
}

BlasThreadLimit::BlasThreadLimit(int threads) {
  BlasLimits& limits = blas_limits();
  const std::lock_guard<std::mutex> lock(limits.mutex);
  if (limits.alive++ == 0) {
    limits.width_before = blas_threads();
  }
  limit_blas_threads(threads);
}

BlasThreadLimit::~BlasThreadLimit() {
  BlasLimits& limits = blas_limits();
  const std::lock_guard<std::mutex> lock(limits.mutex);
  if (--limits.alive == 0 && limits.width_before > 0) {
    limit_blas_threads(limits.width_before);
  }
}

}  // namespace needlesteer::runtime
