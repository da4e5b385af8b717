#pragma once
// The BLAS's threads under CHOLMOD's factorisations (OpenBLAS's pool, one for the process). Its
// threads spin while they wait for each other, so a pool as wide as the machine stalls whenever
// one of its threads is descheduled: by the control thread, which needs a core of its own every
// period, or by any other program. Measured at 600 nodes on 2 cores with two other busy
// processes: a refresh of 517 ms with 2 threads against 69 ms with 1 (docs/PERFORMANCE.md, "The
// worker's threads"). CHOLMOD's own OpenMP regions run serially on every thread that factorises
// (fem/solve/sparse_cholesky.cpp), so the BLAS's pool is the only one.
// OpenBLAS starts its pool's threads in its library constructor, before main: the threads a
// program has when main begins, its own aside, are the pool's (note_blas_pool_threads), so that
// the worker's scheduling can be given to them too (make_blas_pool_realtime).
#include <string>
#include <vector>

namespace needlesteer::runtime {

/// The pool's width for compliance.worker_threads: that value, or for 0 the hardware threads
/// less the control thread's one (at least 1).
int worker_pool_threads(int configured);

/// Limits the BLAS's pool (for the process) to `threads`. A BLAS other than OpenBLAS (another
/// chosen by the system's alternatives) is left as it is.
void limit_blas_threads(int threads);
/// The BLAS's pool width now (for the process); 0 for a BLAS other than OpenBLAS.
[[nodiscard]] int blas_threads();

/// Starts the BLAS pool's threads again from this thread, which they take their signal mask from.
/// The pool OpenBLAS's library constructor starts before main blocks no signal, and the kernel
/// hands a process's signal to any thread that does not block it: a SIGTERM could then run in a
/// pool thread whatever handler was current, METIS's too, which jumps to a point of its own
/// thread's (fem/solve/metis_signals.hpp). Call in main once the stop signals are blocked, before
/// any thread of ours. OpenBLAS's own way around a fork: blas_thread_shutdown_, then a new pool
/// when the width is set. Nothing for another BLAS.
void restart_blas_pool();

/// Remembers the BLAS pool's threads: call first in main, before the program starts any thread.
void note_blas_pool_threads();

/// SCHED_FIFO at `priority` for the threads note_blas_pool_threads found (none: nothing to do);
/// the refusals, one line each.
std::vector<std::string> make_blas_pool_realtime(int priority);

/// The BLAS's pool limited to `threads` while this lives, and its width before restored after the
/// last of those alive at once: an offline run in a caller's process (the Python module's) leaves
/// the caller's BLAS as it was.
class BlasThreadLimit {
 public:
  explicit BlasThreadLimit(int threads);
  ~BlasThreadLimit();
  BlasThreadLimit(const BlasThreadLimit&) = delete;
  BlasThreadLimit& operator=(const BlasThreadLimit&) = delete;
  BlasThreadLimit(BlasThreadLimit&&) = delete;
  BlasThreadLimit& operator=(BlasThreadLimit&&) = delete;
};

}  // namespace needlesteer::runtime
