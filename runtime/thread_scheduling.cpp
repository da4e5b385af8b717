#include "runtime/thread_scheduling.hpp"

#include <sched.h>
#include <sys/mman.h>

#include <cerrno>
#include <cstring>

namespace needlesteer::runtime {

namespace {

// pthread_setschedparam's error (0: granted).
int set_fifo(pthread_t thread, int priority) {
  sched_param param{};
  param.sched_priority = priority;
  return pthread_setschedparam(thread, SCHED_FIFO, &param);
}

}  // namespace

std::string fifo_refusal(int priority, int error) {
  return "SCHED_FIFO priority " + std::to_string(priority) + " refused (" + std::strerror(error) +
         "): running with ordinary scheduling";
}

std::string make_realtime(pthread_t thread, int priority) {
  if (priority <= 0) {
    return {};
  }
  const int error = set_fifo(thread, priority);
  return error != 0 ? fifo_refusal(priority, error) : std::string();
}

std::string realtime_refused(int priority) {
  if (priority <= 0) {
    return {};
  }
  int policy = 0;
  sched_param before{};
  pthread_getschedparam(pthread_self(), &policy, &before);
  if (const int error = set_fifo(pthread_self(), priority); error != 0) {
    return std::strerror(error);
  }
  pthread_setschedparam(pthread_self(), policy, &before);  // lowering is always allowed
  return {};
}

std::vector<std::string> make_thread_realtime(const RealtimeRequest& request) {
  std::vector<std::string> refused;
  if (std::string error = make_realtime(pthread_self(), request.priority); !error.empty()) {
    refused.push_back(std::move(error));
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

void name_this_thread(const char* name) {
  pthread_setname_np(pthread_self(), name);  // longer than 15 characters: left unnamed
}

}  // namespace needlesteer::runtime
