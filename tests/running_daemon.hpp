#pragma once
// needlesteerd run by an end-to-end test: a child process on loopback DDS in a domain of the
// test's own (tests/dds_test_domain.hpp), on a coarse gel, with a notification socket for what it
// tells systemd, with DDS Security or without; and the settings of a client of it.
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "daemon_process.hpp"
#include "dds_test_domain.hpp"
#include "ipc/endpoint.hpp"
#include "scenario_file.hpp"

namespace needlesteer::testing {

inline const std::string kDaemon = NEEDLESTEERD;
#ifdef FAULT_INJECTING_DAEMON
/// needlesteerd with the --inject-* options (tests/fault_injecting_daemon.cpp).
inline const std::string kFaultInjectingDaemon = FAULT_INJECTING_DAEMON;
#endif
inline const std::string kCtl = NEEDLECTL;
// A coarse gel keeps the tests short: the model builds in a second, and the offline sync run the
// daemon is compared with takes seconds.
inline const std::string kNodes = "gel.target_nodes=300";

inline std::filesystem::path write_file(const TemporaryFolder& folder, const std::string& name,
                                        const std::string& text) {
  std::filesystem::path file = folder.path() / name;
  std::ofstream(file) << text;
  return file;
}

struct RunningDaemon {
  /// needlesteerd on the test's domain and coarse gel, then `sets` (--set KEY=VALUE each); config:
  /// a scenario or layer file read first ("": none), such as the test PKI's daemon.toml for a
  /// daemon with DDS Security. It tells systemd's watchdog every 100 ms (WATCHDOG_USEC 400 ms).
  /// program: needlesteerd, or the fault-injecting one with its options in `options`; env: more
  /// variables set in the daemon's process.
  RunningDaemon(const TemporaryFolder& folder, const std::vector<std::string>& sets,
                const std::filesystem::path& config = {}, const std::string& program = kDaemon,
                const std::vector<std::string>& options = {},
                std::map<std::string, std::string> env = {})
      : domain(testing::test_dds_settings().domain_id),
        notify(folder.path() / "notify.sock"),
        log(folder.path() / "needlesteerd.log"),
        process(arguments(config, sets, domain, program, options),
                with_notify(std::move(env), notify.path()), log) {}

  /// env, with systemd's notification socket and watchdog as the service has them.
  static std::map<std::string, std::string> with_notify(std::map<std::string, std::string> env,
                                                        const std::filesystem::path& socket) {
    env.insert({{"NOTIFY_SOCKET", socket.string()},
                {"WATCHDOG_USEC", "400000"},
                {"WATCHDOG_PID", "self"}});
    return env;
  }

  static std::vector<std::string> arguments(const std::filesystem::path& config,
                                            const std::vector<std::string>& sets,
                                            std::uint32_t domain,
                                            const std::string& program = kDaemon,
                                            const std::vector<std::string>& options = {}) {
    std::vector<std::string> argv{program};
    argv.insert(argv.end(), options.begin(), options.end());
    if (!config.empty()) {
      argv.push_back(config.string());
    }
    argv.insert(argv.end(),
                {"--set", kNodes, "--set", "daemon.dds_domain=" + std::to_string(domain)});
    for (const std::string& set : sets) {
      argv.insert(argv.end(), {"--set", set});
    }
    return argv;
  }

  // A message starting with `prefix` sent from now on, within timeout.
  bool wait_for(const std::string& prefix, std::chrono::milliseconds timeout,
                NotifySocket::Clock::time_point since = NotifySocket::Clock::time_point::min()) {
    return notify.wait_for(prefix, since, timeout);
  }

  // The number of WATCHDOG=1 messages sent over `window` from now.
  int watchdogs_within(std::chrono::milliseconds window) {
    const auto from = NotifySocket::Clock::now();
    std::this_thread::sleep_for(window);
    return notify.count("WATCHDOG=1", from, from + window);
  }

  [[nodiscard]] std::string ctl(const std::string& arguments) const {
    return kCtl + " --domain " + std::to_string(domain) + " " + arguments;
  }

  std::uint32_t domain;
  NotifySocket notify;
  std::filesystem::path log;  ///< its stdout and stderr
  ChildProcess process;
};

inline ipc::DdsSettings client_settings(std::uint32_t domain,
                                        const char* config = "config/dds/loopback.xml") {
  ipc::DdsSettings settings = testing::test_dds_settings(config);
  settings.domain_id = domain;
  return settings;
}

// The first status that satisfies `holds` within `timeout` (the last one seen otherwise).
inline ipc::Status wait_status(ipc::Reader<ipc::Status>& statuses,
                               const std::function<bool(const ipc::Status&)>& holds,
                               std::chrono::milliseconds timeout) {
  ipc::Status status{};
  const auto until = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < until) {
    if (statuses.wait_newest(status, std::chrono::milliseconds(50)) > 0 && holds(status)) {
      return status;
    }
  }
  return status;
}

}  // namespace needlesteer::testing
