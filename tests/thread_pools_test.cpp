// The BLAS's pool under the factorisations (runtime/thread_pools.hpp): its width by
// compliance.worker_threads, and the limit reaching OpenBLAS, read back through its own query;
// CHOLMOD's OpenMP regions are tests/solve_test.cpp's.
#include <dlfcn.h>

#include <algorithm>
#include <thread>

#include <catch2/catch.hpp>

#include "runtime/thread_pools.hpp"

using namespace needlesteer;

namespace {

int query(const char* symbol) {
  using GetThreads = int (*)();
  // NOLINTNEXTLINE(cppcoreguidelines-pro-type-reinterpret-cast)
  const auto get_threads = reinterpret_cast<GetThreads>(dlsym(RTLD_DEFAULT, symbol));
  REQUIRE(get_threads != nullptr);  // both libraries are in the process, under CHOLMOD
  return get_threads();
}

}  // namespace

TEST_CASE("Worker threads: the setting, else the hardware threads less the control thread's",
          "[runtime]") {
  CHECK(runtime::worker_pool_threads(3) == 3);
  const int hardware = static_cast<int>(std::thread::hardware_concurrency());
  CHECK(runtime::worker_pool_threads(0) == std::max(1, hardware - 1));
}

TEST_CASE("Worker threads: the limit reaches the BLAS, and a scoped one is undone after",
          "[runtime]") {
  const int blas_before = query("openblas_get_num_threads");
  {
    const runtime::BlasThreadLimit limit(blas_before + 2);
    CHECK(query("openblas_get_num_threads") == blas_before + 2);
  }
  CHECK(query("openblas_get_num_threads") == blas_before);
  std::thread worker([] { runtime::limit_blas_threads(1); });
  worker.join();
  CHECK(query("openblas_get_num_threads") == 1);  // one pool for the process, not the thread's
  runtime::limit_blas_threads(blas_before);
  CHECK(query("openblas_get_num_threads") == blas_before);
}
