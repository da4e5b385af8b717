#include "runtime/thread_pools.hpp"

#include <dlfcn.h>

#include <algorithm>
#include <thread>

namespace needlesteer::runtime {

namespace {

// Looked up at run time rather than linked: libgomp comes with CHOLMOD and OpenBLAS is one of the
// BLAS the system may select (Debian's alternatives), so neither is this library's to name.
using SetThreads = void (*)(int);

void call_if_present(const char* symbol, int threads) {
  // The C interface's only way from a symbol to a function pointer.
  // NOLINTNEXTLINE(cppcoreguidelines-pro-type-reinterpret-cast)
  const auto set_threads = reinterpret_cast<SetThreads>(dlsym(RTLD_DEFAULT, symbol));
  if (set_threads != nullptr) {
    set_threads(threads);
  }
}

}  // namespace

int worker_pool_threads(int configured) {
  if (configured > 0) {
    return configured;
  }
  const int hardware = static_cast<int>(std::thread::hardware_concurrency());
  return std::max(1, hardware - 1);
}

void limit_thread_pools(int threads) {
  call_if_present("omp_set_num_threads", threads);
  call_if_present("openblas_set_num_threads", threads);
}

}  // namespace needlesteer::runtime
