// needlectl: the DDS client of needlesteerd (ARCHITECTURE.md section 5, docs/DAEMON.md). Exit
// status 0 on success; 1 with a message when the daemon does not answer or the insertion ends in
// FAULT; 2 on a bad command line.
#include <unistd.h>

#include <cmath>
#include <iostream>
#include <string_view>
#include <thread>

#include <spdlog/fmt/fmt.h>
#include <CLI/CLI.hpp>

#include "config/ros_name.hpp"
#include "tools/needlectl/insert.hpp"
#include "tools/needlectl/security_options.hpp"
#include "tools/needlectl/trajectory.hpp"

namespace {

using namespace needlesteer;
using namespace std::chrono_literals;

struct Options {
  int domain = 0;
  std::string dds_config;
  std::string robot_namespace;
  double timeout_s = 2.0;
  needlectl::SecurityOptions security;
};

ipc::DdsSettings settings_of(const Options& options) {
  ipc::DdsSettings settings;
  settings.domain_id = static_cast<std::uint32_t>(options.domain);
  settings.config = options.dds_config.empty() ? ipc::loopback_config()
                                               : ipc::config_file_uri(options.dds_config);
  settings.robot_namespace = options.robot_namespace;
  settings.identity = fmt::format("needlectl pid {}", getpid());
  settings.config =
      ipc::with_security(settings.config, needlectl::security_files(options.security));
  return settings;
}

std::chrono::milliseconds max_silence(const Options& options) {
  return std::chrono::milliseconds(static_cast<std::int64_t>(options.timeout_s * 1e3));
}

// The daemon's status, or an error naming where no daemon answered.
ipc::Status daemon_status(needlectl::Client& client, const Options& options) {
  const auto status =
      client.status(std::chrono::milliseconds(static_cast<std::int64_t>(options.timeout_s * 1e3)));
  if (!status) {
    throw std::runtime_error(fmt::format("no needlesteerd answered on DDS domain {} within {} s",
                                         options.domain, options.timeout_s));
  }
  return *status;
}

void print_status(const ipc::Status& s) {
  std::cout << fmt::format(
      "state {}\ncycles {}, overruns {}, skipped {}\nstep time p50 {:.1f} ms, p99 {:.1f} ms, "
      "max {:.1f} ms\nconstraints {}, path length {:.1f} mm, progress {:.3f} ({} cycles "
      "rate-limited)\nrefused samples {}{}\n{}",
      needlectl::state_line(s), s.cycles, s.overruns, s.skipped_cycles, s.step_time_p50_s * 1e3,
      s.step_time_p99_s * 1e3, s.step_time_max_s * 1e3, s.constraint_count, s.path_length_m * 1e3,
      s.progress, s.progress_limited_cycles, s.rejected_sample_count,
      s.rejected_sample_count > 0 ? std::string(" (last: ") + s.rejected_sample_reason + ")"
                                  : std::string(),
      needlectl::feedback_line(s));
}

void watch(needlectl::Client& client, int count) {
  int printed = 0;
  while (count <= 0 || printed < count) {
    client.poll_tips([&](const ipc::TipError& tip) {
      if (count <= 0 || printed < count) {
        std::cout << fmt::format("{:6d}  c {:.3f}  depth {:5.1f} mm  error {:.3f} mm\n",
                                 tip.sequence_number, tip.progress, tip.insertion_depth_m * 1e3,
                                 tip.error_norm_m * 1e3)
                  << std::flush;
        ++printed;
      }
    });
    std::this_thread::sleep_for(20ms);
  }
}

// The state an action leads to, when it leads to one state (empty: delivered is enough; a start
// goes to APPROACH or, without a setpoint, HOLD; a resume to HOLD while the setpoint is stale).
std::string state_after(ipc::Action action) {
  switch (action) {
    case ipc::Action::pause:
      return "HOLD";
    case ipc::Action::abort:
      return "FAULT";
    case ipc::Action::reset:
      return "READY";
    default:
      return "";
  }
}

// The daemon reports a reset that failed (its fresh session could not be built) in its fault
// reason; one the status showed before the reset was sent is an earlier reset's.
bool reset_failed(const ipc::Status& now, const ipc::Status& before) {
  constexpr std::string_view kFailed = "the reset failed";
  const std::string_view reason(now.fault_reason);
  return reason.starts_with(kFailed) && reason != std::string_view(before.fault_reason);
}

// Sends the action and waits until the daemon's status shows the state it leads to, so that the
// next command of a script finds the daemon there.
void add_action(CLI::App& app, const char* name, const char* description, ipc::Action action,
                const Options& options) {
  app.add_subcommand(name, description)->callback([&options, action, name] {
    needlectl::Client client(settings_of(options), max_silence(options));
    const ipc::Status before_status = daemon_status(client, options);
    const std::string before = needlectl::state_name(before_status.state);
    client.wait_for_daemon(2s);
    client.send(action);
    std::this_thread::sleep_for(100ms);  // let reliable delivery finish before leaving
    const std::string expected = state_after(action);
    // A reset waits for the fresh session the daemon builds (seconds on large meshes).
    const auto until = std::chrono::steady_clock::now() +
                       std::chrono::seconds(action == ipc::Action::reset ? 120 : 10);
    std::string state = before;
    while (!expected.empty() && state != expected) {
      if (std::chrono::steady_clock::now() > until) {
        throw std::runtime_error(
            fmt::format("{} was not taken: the daemon stayed {} (from {})", name, state, before));
      }
      client.status(200ms);
      const ipc::Status& now = client.alive_status();
      state = needlectl::state_name(now.state);
      // A reset whose fresh session cannot be built answers at once, with the reason.
      if (action == ipc::Action::reset && reset_failed(now, before_status)) {
        throw std::runtime_error(fmt::format("reset was not taken: {}", now.fault_reason));
      }
    }
  });
}

// The values the subcommands' options fill (they outlive parsing, which runs the callbacks).
struct Arguments {
  Options options;
  std::string trajectory_file;
  double verdict_timeout_s = 120.0;
  double progress = 0.0;
  double speed_mm_s = 4.0;
  int count = 0;
  std::string out_dir;
};

void add_setpoint_and_actions(CLI::App& app, Arguments& a) {
  app.add_subcommand("setpoint", "Send one setpoint c")
      ->callback([&a] {
        needlectl::Client client(settings_of(a.options), max_silence(a.options));
        daemon_status(client, a.options);
        client.wait_for_daemon(2s);
        client.send_setpoint(a.progress);
        std::this_thread::sleep_for(100ms);
      })
      ->add_option("c", a.progress, "progress along the path")
      ->required()
      ->check(CLI::Range(0.0, 1.0));
  add_action(app, "start", "Start the insertion (READY -> APPROACH)", ipc::Action::start,
             a.options);
  add_action(app, "pause", "Hold the robot where it is", ipc::Action::pause, a.options);
  add_action(app, "resume", "Continue after pause", ipc::Action::resume, a.options);
  add_action(app, "abort", "Stop: FAULT until reset", ipc::Action::abort, a.options);
  add_action(app, "reset", "Back to READY at the start pose", ipc::Action::reset, a.options);
}

// A trajectory is taken while the daemon is not inserting (IDLE or READY, or after a reset).
void add_trajectory(CLI::App& app, Arguments& a) {
  CLI::App* command = app.add_subcommand(
      "trajectory",
      "Send the path to follow (CSV x_m,y_m,z_m in the gel frame, or a TOML file's "
      "trajectory.points_m) and wait for the daemon to accept or refuse it");
  command->callback([&a] {
    const auto points = needlectl::read_trajectory_file(a.trajectory_file);
    needlectl::Client client(settings_of(a.options), max_silence(a.options));
    const ipc::Status before = daemon_status(client, a.options);
    const std::string state = needlectl::state_name(before.state);
    if (state != "IDLE" && state != "READY") {
      throw std::runtime_error("the daemon is " + state +
                               ": it takes a trajectory in IDLE or READY (abort and reset first)");
    }
    client.wait_for_daemon(2s);
    const ipc::Status accepted = needlectl::send_trajectory(
        client, points,
        std::chrono::milliseconds(static_cast<std::int64_t>(a.verdict_timeout_s * 1e3)));
    std::cout << fmt::format("trajectory {} accepted: {} points, path length {:.1f} mm; {}\n",
                             accepted.trajectory_sequence_number, points.size(),
                             accepted.path_length_m * 1e3, needlectl::state_name(accepted.state));
  });
  command->add_option("file", a.trajectory_file, "Waypoints file (.csv or .toml)")
      ->required()
      ->check(CLI::ExistingFile);
  command
      ->add_option("--verdict-timeout", a.verdict_timeout_s,
                   "Seconds to wait for the daemon to build the insertion and answer")
      ->capture_default_str();
}

void add_insert_and_watch(CLI::App& app, Arguments& a) {
  app.add_subcommand("insert", "Start and ramp c to 1, showing the tip error; print a summary")
      ->callback([&a] {
        needlectl::Client client(settings_of(a.options), max_silence(a.options));
        const ipc::Status status = daemon_status(client, a.options);
        const needlectl::InsertSummary summary =
            needlectl::insert(client, status, a.speed_mm_s, isatty(STDERR_FILENO) != 0);
        std::cout << needlectl::describe(summary);
        if (!a.out_dir.empty()) {
          needlectl::write_insert_results(summary, a.speed_mm_s, a.out_dir);
        }
        if (!summary.done) {
          throw std::runtime_error(summary.reason);
        }
      })
      ->add_option("--speed", a.speed_mm_s, "Insertion speed along the path (mm/s)")
      ->capture_default_str()
      ->check(CLI::Range(0.01, 100.0));
  app.get_subcommand("insert")->add_option(
      "--out", a.out_dir, "Write DIR/tip_error.csv (every cycle) and DIR/summary.json");
  app.add_subcommand("watch", "Print the tip error of every cycle")
      ->callback([&a] {
        needlectl::Client client(settings_of(a.options), max_silence(a.options));
        daemon_status(client, a.options);
        watch(client, a.count);
      })
      ->add_option("--count", a.count, "Stop after this many lines (0: until interrupted)");
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"needlectl: drive needlesteerd over DDS", "needlectl"};
  app.require_subcommand(1);
  // The common options before or after the subcommand ("needlectl insert --domain 42").
  app.fallthrough();
  Arguments a;
  app.add_option("--domain", a.options.domain, "DDS domain of the daemon")
      ->capture_default_str()
      ->check(CLI::Range(0, 232));
  app.add_option("--dds-config", a.options.dds_config,
                 "Cyclone DDS configuration file (default: the built-in loopback one)")
      ->check(CLI::ExistingFile);
  app.add_option("--robot-namespace", a.options.robot_namespace,
                 "The robot's namespace in the topic names (daemon.robot_namespace)")
      ->check([](const std::string& name) {
        const std::string error = config::ros_namespace_error(name);
        return error.empty() ? error : "\"" + name + "\": " + error;
      });
  app.add_option("--timeout", a.options.timeout_s,
                 "Seconds to wait for the daemon, and that its status may stay away during a "
                 "wait before needlectl gives up on it")
      ->capture_default_str()
      ->check(CLI::Range(0.1, 3600.0));
  needlectl::add_security_options(app, a.options.security);
  app.add_subcommand("status", "Print the daemon's state and timing")->callback([&a] {
    needlectl::Client client(settings_of(a.options), max_silence(a.options));
    print_status(daemon_status(client, a.options));
    std::cout << "DDS transport: "
              << (client.shared_memory() ? "shared memory (iceoryx)" : "network (UDP)") << '\n';
  });
  add_trajectory(app, a);
  add_setpoint_and_actions(app, a);
  add_insert_and_watch(app, a);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& error) {
    return app.exit(error) == 0 ? 0 : 2;
  } catch (const std::exception& error) {
    std::cerr << "needlectl: error: " << error.what() << '\n';
    return 1;
  }
  return 0;
}
