#include "runtime/thread_pools.hpp"

#include <algorithm>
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

BlasThreadLimit::BlasThreadLimit(int threads) : previous_(blas_threads()) {
  limit_blas_threads(threads);
}

BlasThreadLimit::~BlasThreadLimit() {
  if (previous_ > 0) {
    limit_blas_threads(previous_);
  }
}

}  // namespace needlesteer::runtime
