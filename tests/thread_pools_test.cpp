// The compliance worker's thread pools (runtime/thread_pools.hpp): their width by
// compliance.worker_threads, and the limit reaching CHOLMOD's OpenMP for the calling thread only
// and OpenBLAS's, read back through each library's own query.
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

TEST_CASE("Worker threads: the limit reaches OpenMP for that thread only, and the BLAS",
          "[runtime]") {
  const int omp_here = query("omp_get_max_threads");
  const int blas_before = query("openblas_get_num_threads");
  int omp_in_worker = 0;
  int blas_in_worker = 0;
  std::thread worker([&] {
    runtime::limit_thread_pools(omp_here + 2);
    omp_in_worker = query("omp_get_max_threads");
    runtime::limit_thread_pools(1);
    blas_in_worker = query("openblas_get_num_threads");
  });
  worker.join();
  CHECK(omp_in_worker == omp_here + 2);
  CHECK(query("omp_get_max_threads") == omp_here);  // this thread's pool is its own
  CHECK(blas_in_worker == 1);
  runtime::limit_thread_pools(blas_before);
  CHECK(query("openblas_get_num_threads") == blas_before);
}
