#pragma once
// Real-time set-up of threads and of the process (ARCHITECTURE.md section 3): SCHED_FIFO, CPU
// affinity, mlockall, and the threads' names (what ps -L and top -H show). Each may be refused (an
// unprivileged user, a container): the caller gets the refusals as text, warns once and runs
// anyway.
#include <pthread.h>

#include <string>
#include <vector>

namespace needlesteer::runtime {

struct RealtimeRequest {
  int priority = 0;  ///< SCHED_FIFO priority; 0: leave the scheduling alone
  int cpu = -1;      ///< pin to this CPU; -1: any
};

/// Applies the request to the calling thread; what was refused, one line each (empty: all done).
std::vector<std::string> make_thread_realtime(const RealtimeRequest& request);

/// SCHED_FIFO at `priority` for `thread` (another thread of this process); the refusal, or empty.
/// priority 0 leaves it alone.
std::string make_realtime(pthread_t thread, int priority);

/// What a refused SCHED_FIFO at `priority` means, for the log (error: an errno value).
std::string fifo_refusal(int priority, int error);

/// Whether SCHED_FIFO at `priority` would be granted: tried on the calling thread, whose scheduling
/// is then put back. The refusal's reason (strerror), or empty (also for priority 0).
std::string realtime_refused(int priority);

/// mlockall(MCL_CURRENT | MCL_FUTURE); the refusal's reason, or empty.
std::string lock_memory();

/// Names the calling thread (at most 15 characters, "ns-" and what it does).
void name_this_thread(const char* name);

}  // namespace needlesteer::runtime
