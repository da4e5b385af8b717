#pragma once
// Real-time set-up of the calling thread and the process (ARCHITECTURE.md section 3): SCHED_FIFO,
// CPU affinity, mlockall. Each may be refused (an unprivileged user, a container): the caller
// gets the refusals as text, warns once and runs anyway.
#include <string>
#include <vector>

namespace needlesteer::daemon {

struct RealtimeRequest {
  int priority = 0;  ///< SCHED_FIFO priority; 0: leave the scheduling alone
  int cpu = -1;      ///< pin to this CPU; -1: any
};

/// Applies the request to the calling thread; what was refused, one line each (empty: all done).
std::vector<std::string> make_thread_realtime(const RealtimeRequest& request);

/// mlockall(MCL_CURRENT | MCL_FUTURE); the refusal's reason, or empty.
std::string lock_memory();

}  // namespace needlesteer::daemon
