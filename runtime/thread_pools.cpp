#include "runtime/thread_pools.hpp"

#include <dirent.h>
#include <sched.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <mutex>
#include <thread>

#include "fem/solve/loaded_function.hpp"
#include "runtime/thread_scheduling.hpp"

namespace needlesteer::runtime {

namespace {

// The BLAS pool's threads (their Linux thread ids), as note_blas_pool_threads found them.
std::vector<pid_t>& blas_pool() {
  static std::vector<pid_t> threads;
  return threads;
}

}  // namespace

void restart_blas_pool() {
  auto* shut_down = fem::loaded_function<int()>("blas_thread_shutdown_");
  const int width = blas_threads();
  if (shut_down != nullptr && width > 0) {
    shut_down();
    limit_blas_threads(width);  // the pool made again, its threads started here
  }
}

void note_blas_pool_threads() {
  std::vector<pid_t>& threads = blas_pool();
  threads.clear();
  DIR* tasks = opendir("/proc/self/task");
  if (tasks == nullptr) {
    return;
  }
  while (const dirent* entry = readdir(tasks)) {
    const auto tid = static_cast<pid_t>(std::strtol(entry->d_name, nullptr, 10));
    if (tid > 0 && tid != gettid()) {
      threads.push_back(tid);
    }
  }
  closedir(tasks);
}

std::vector<std::string> make_blas_pool_realtime(int priority) {
  std::vector<std::string> refused;
  if (priority <= 0) {
    return refused;
  }
  sched_param param{};
  param.sched_priority = priority;
  for (const pid_t tid : blas_pool()) {
    if (sched_setscheduler(tid, SCHED_FIFO, &param) != 0) {
      refused.push_back("the BLAS pool's thread " + std::to_string(tid) + ": " +
                        fifo_refusal(priority, errno));
    }
  }
  return refused;
}

int worker_pool_threads(int configured) {
  if (configured > 0) {
    return configured;
  }
  const int hardware = static_cast<int>(std::thread::hardware_concurrency());
  return std::max(1, hardware - 1);
}

// OpenBLAS is one of the BLAS the system may select (Debian's alternatives), so it is looked up,
// not linked.
int blas_threads() {
  auto* get_threads = fem::loaded_function<int()>("openblas_get_num_threads");
  return get_threads != nullptr ? get_threads() : 0;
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
