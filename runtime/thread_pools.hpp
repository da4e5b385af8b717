#pragma once
// The compliance worker's thread pools: CHOLMOD's OpenMP and the BLAS under it (OpenBLAS's own
// threads). Their threads spin while they wait for each other, so a pool as wide as the machine
// stalls whenever one of its threads is descheduled: by the control thread, which needs a core
// of its own every period, or by any other program. Measured at 600 nodes on 2 cores with two
// other busy processes: a refresh of 517 ms with pools of 2 threads against 69 ms with 1
// (docs/PERFORMANCE.md, "The worker's threads").
namespace needlesteer::runtime {

/// The pools' width for compliance.worker_threads: that value, or for 0 the hardware threads
/// less the control thread's one (at least 1).
int worker_pool_threads(int configured);

/// Limits the pools this thread enters (OpenMP's, for this thread only) and the BLAS's (for the
/// process: the control thread calls none, ARCHITECTURE.md section 3) to `threads` each. Either
/// library absent from the process (another BLAS chosen by the system's alternatives) is left as
/// it is.
void limit_thread_pools(int threads);

}  // namespace needlesteer::runtime
