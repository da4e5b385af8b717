#include "daemon/realtime.hpp"

#include <pthread.h>
#include <sched.h>
#include <sys/mman.h>

#include <cerrno>
#include <cstring>

namespace needlesteer::daemon {

std::vector<std::string> make_thread_realtime(const RealtimeRequest& request) {
  std::vector<std::string> refused;
  if (request.priority > 0) {
    sched_param param{};
    param.sched_priority = request.priority;
    const int error = pthread_setschedparam(pthread_self(), SCHED_FIFO, &param);
    if (error != 0) {
      refused.push_back("SCHED_FIFO priority " + std::to_string(request.priority) + " refused (" +
                        std::strerror(error) + "): running with ordinary scheduling");
    }
  }
  if (request.cpu >= 0) {
    cpu_set_t set;
    CPU_ZERO(&set);
    CPU_SET(static_cast<std::size_t>(request.cpu), &set);
    const int error = pthread_setaffinity_np(pthread_self(), sizeof set, &set);
    if (error != 0) {
      refused.push_back("pinning to CPU " + std::to_string(request.cpu) + " refused (" +
                        std::strerror(error) + "): running on any CPU");
    }
  }
  return refused;
}

std::string lock_memory() {
  if (mlockall(MCL_CURRENT | MCL_FUTURE) != 0) {
    return std::string("mlockall refused (") + std::strerror(errno) +
           "): pages may be swapped out or faulted in during the control loop";
  }
  return {};
}

}  // namespace needlesteer::daemon
