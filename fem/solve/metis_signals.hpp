#pragma once
// METIS, which CHOLMOD's analysis calls for its nested-dissection ordering, catches its own errors
// by trapping SIGABRT and SIGTERM for the length of each call (GKlib's gk_sigtrap, in METIS 5.1),
// through signal(), whose System V meaning it is built with: one-shot handlers. It then puts the
// program's handlers back the same way, so that a SIGTERM handler installed with sigaction came
// back one-shot: the first SIGTERM after any analysis was handled and reset the action to the
// default, and a second one during a clean stop ended the process (exit status 143, not 0).
// It also saves and restores them per thread, while the actions are the process's: two analyses at
// once could leave METIS's handler installed for good.
#include <csignal>
#include <mutex>

namespace needlesteer::fem {

/// Held around a call that may run METIS: one such call at a time in the process, and SIGABRT's
/// and SIGTERM's actions restored exactly (handler, mask and flags) when it ends.
class MetisSignalGuard {
 public:
  MetisSignalGuard();
  ~MetisSignalGuard();
  MetisSignalGuard(const MetisSignalGuard&) = delete;
  MetisSignalGuard& operator=(const MetisSignalGuard&) = delete;
  MetisSignalGuard(MetisSignalGuard&&) = delete;
  MetisSignalGuard& operator=(MetisSignalGuard&&) = delete;

 private:
  std::lock_guard<std::mutex> one_at_a_time_;
  struct sigaction abort_ {};
  struct sigaction terminate_ {};
};

}  // namespace needlesteer::fem
