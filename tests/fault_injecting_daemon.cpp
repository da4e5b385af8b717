// needlesteerd with faults injected through its sessions' seam (tests/fault_injection.hpp), for
// the end-to-end tests of its fault boundaries, deadlines and watchdog: the same program as
// needlesteerd (daemon/needlesteerd_main.hpp) with the --inject-* options added. Never installed.
#include "daemon/needlesteerd_main.hpp"
#include "fault_injection.hpp"

int main(int argc, char** argv) {
  needlesteer::testing::FaultInjection faults;
  const auto add_options = [&faults](CLI::App& app) {
    app.add_option("--inject-step-delay", faults.step_delay_s,
                   "every control step made this much slower (s)");
    app.add_flag("--inject-step-throws", faults.step_throws, "every control step throws");
    app.add_flag("--inject-worker-throws", faults.worker_throws,
                 "the compliance worker throws at its first refresh");
  };
  return needlesteer::daemon::needlesteerd_main(argc, argv, add_options, &faults);
}
