// The soak (docs/SAFETY.md): needlesteerd run for a long time through repeated insertions
// (`needlectl insert`), bursts of hostile samples (non-finite and out-of-range setpoints, joint
// states and commands, each refused at the reader) and resets, reporting per round the tracking
// error, the overruns, the daemon's resident memory (VmRSS) and heap in use (the status's
// heap_in_use_bytes), and at the end their drift from the first rounds.
//   build/bench/soak_bench [--minutes M] [--domain N] [--set key=value ...] [--out FILE]
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <fstream>
#include <limits>
#include <regex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <spdlog/fmt/fmt.h>
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "ipc/endpoint.hpp"

namespace {

using namespace needlesteer;
using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

struct Options {
  double minutes = 5.0;
  int domain = 77;
  std::string daemon = NEEDLESTEERD;
  std::string ctl = NEEDLECTL;
  std::vector<std::string> sets;
  std::string out;
};

// One round's figures.
struct Round {
  double elapsed_s = 0.0;
  bool done = false;
  double mean_mm = 0.0;
  double max_mm = 0.0;
  double final_mm = 0.0;
  unsigned overruns = 0;
  unsigned rejected = 0;
  double rss_MB = 0.0;
  double heap_MB = 0.0;
};

std::string run(const std::string& command) {
  std::string out;
  FILE* pipe = ::popen((command + " 2>&1").c_str(), "r");
  if (pipe == nullptr) {
    return out;
  }
  std::array<char, 4096> buffer{};
  std::size_t n = 0;
  while ((n = std::fread(buffer.data(), 1, buffer.size(), pipe)) > 0) {
    out.append(buffer.data(), n);
  }
  ::pclose(pipe);
  return out;
}

double number_after(const std::string& text, const std::string& label) {
  std::smatch match;
  if (std::regex_search(text, match, std::regex(label + " ([0-9.]+)"))) {
    return std::stod(match[1]);
  }
  return std::numeric_limits<double>::quiet_NaN();
}

double rss_MB(pid_t pid) {
  std::ifstream status("/proc/" + std::to_string(pid) + "/status");
  for (std::string line; std::getline(status, line);) {
    if (line.rfind("VmRSS:", 0) == 0) {
      return std::stod(line.substr(6)) / 1024.0;  // kB
    }
  }
  return 0.0;
}

pid_t start_daemon(const Options& options, const std::string& log) {
  std::vector<std::string> argv{options.daemon, "--set",
                                "daemon.dds_domain=" + std::to_string(options.domain)};
  for (const std::string& set : options.sets) {
    argv.insert(argv.end(), {"--set", set});
  }
  const pid_t pid = ::fork();
  if (pid == 0) {
    std::FILE* file = std::freopen(log.c_str(), "w", stdout);
    ::dup2(::fileno(file), 2);
    std::vector<char*> args;
    args.reserve(argv.size() + 1);
    for (std::string& a : argv) {
      args.push_back(a.data());
    }
    args.push_back(nullptr);
    ::execv(args[0], args.data());
    ::_exit(127);
  }
  return pid;
}

template <class Writer>
void wait_matched(const Writer& writer) {
  const auto until = Clock::now() + 5s;
  while (writer.matched_readers() == 0 && Clock::now() < until) {
    std::this_thread::sleep_for(5ms);
  }
}

// The refused samples of a hostile client that comes and goes (its participant of its own, so
// that its joint_state writer is gone before the next insertion: a matched silent driver would
// fault it): setpoints, joint states and commands.
void hostile_burst(const ipc::DdsSettings& settings) {
  const ipc::Participant participant(settings);
  ipc::Writer<ipc::Setpoint> setpoints(participant);
  ipc::Writer<ipc::JointState> states(participant);
  ipc::Writer<ipc::Command> commands(participant);
  wait_matched(setpoints);
  wait_matched(states);
  wait_matched(commands);
  const std::array<double, 4> bad = {std::numeric_limits<double>::quiet_NaN(),
                                     std::numeric_limits<double>::infinity(), 2.0, -1.0};
  for (int k = 0; k < 40; ++k) {
    ipc::Setpoint setpoint{};
    setpoint.progress = bad[static_cast<std::size_t>(k) % bad.size()];
    setpoints.write(setpoint);
    ipc::JointState state{};
    state.position_rad[k % 6] = bad[static_cast<std::size_t>(k) % bad.size()] * 10.0;
    states.write(state);
    ipc::Command command{};
    command.action = static_cast<std::uint8_t>(6 + k);
    commands.write(command);
    std::this_thread::sleep_for(5ms);
  }
}

Round one_round(const Options& options, const ipc::DdsSettings& settings, pid_t daemon,
                ipc::Reader<ipc::Status>& statuses) {
  const std::string ctl = options.ctl + " --domain " + std::to_string(options.domain) + " ";
  Round round;
  const std::string inserted = run(ctl + "insert --speed 7.68");
  round.done = inserted.rfind("DONE", 0) == 0;
  round.mean_mm = number_after(inserted, "tip error mean");
  round.max_mm = number_after(inserted, "max");
  round.final_mm = number_after(inserted, "ended");  // "ended X mm from the target"
  hostile_burst(settings);
  std::this_thread::sleep_for(1500ms);  // a status or two after, and the client's writers gone
  ipc::Status status{};
  while (statuses.take_newest(status) == 0) {
    std::this_thread::sleep_for(50ms);
  }
  round.overruns = status.overruns;
  round.rejected = status.rejected_sample_count;
  round.heap_MB = static_cast<double>(status.heap_in_use_bytes) / (1024.0 * 1024.0);
  round.rss_MB = rss_MB(daemon);
  run(ctl + "reset");
  return round;
}

void report(const std::vector<Round>& rounds, const std::string& out) {
  std::printf("%5s %8s %5s %9s %8s %9s %9s %9s %8s %8s\n", "round", "t (s)", "done", "mean mm",
              "max mm", "final mm", "overruns", "refused", "RSS MB", "heap MB");
  nlohmann::json json = nlohmann::json::array();
  for (std::size_t i = 0; i < rounds.size(); ++i) {
    const Round& r = rounds[i];
    std::printf("%5zu %8.0f %5s %9.3f %8.3f %9.3f %9u %9u %8.1f %8.2f\n", i + 1, r.elapsed_s,
                r.done ? "yes" : "NO", r.mean_mm, r.max_mm, r.final_mm, r.overruns, r.rejected,
                r.rss_MB, r.heap_MB);
    json.push_back({{"elapsed_s", r.elapsed_s},
                    {"done", r.done},
                    {"mean_mm", r.mean_mm},
                    {"max_mm", r.max_mm},
                    {"final_mm", r.final_mm},
                    {"overruns", r.overruns},
                    {"refused", r.rejected},
                    {"rss_MB", r.rss_MB},
                    {"heap_MB", r.heap_MB}});
  }
  if (rounds.size() >= 3) {  // from the second round: the first builds caches and pools
    const Round& first = rounds[1];
    const Round& last = rounds.back();
    std::printf(
        "drift from round 2 to %zu over %.0f s: mean error %+.4f mm, RSS %+.2f MB, heap %+.3f MB; "
        "overruns %u in all\n",
        rounds.size(), last.elapsed_s - first.elapsed_s, last.mean_mm - first.mean_mm,
        last.rss_MB - first.rss_MB, last.heap_MB - first.heap_MB, last.overruns);
  }
  if (!out.empty()) {
    std::ofstream(out) << json.dump(2) << '\n';
  }
}

}  // namespace

int main(int argc, char** argv) {
  Options options;
  CLI::App app{"needlesteerd soak: repeated insertions, hostile samples and resets"};
  app.add_option("--minutes", options.minutes, "How long to run")->capture_default_str();
  app.add_option("--domain", options.domain, "DDS domain for the daemon")->capture_default_str();
  app.add_option("--set", options.sets, "An override for the daemon (key=value), repeatable");
  app.add_option("--out", options.out, "Write the rounds as JSON to this file");
  CLI11_PARSE(app, argc, argv);

  const std::string log = "/tmp/needlesteer-soak-" + std::to_string(::getpid()) + ".log";
  const pid_t daemon = start_daemon(options, log);
  ipc::DdsSettings settings;
  settings.domain_id = static_cast<std::uint32_t>(options.domain);
  settings.config = ipc::loopback_config();
  const ipc::Participant participant(settings);
  ipc::Reader<ipc::Status> statuses(participant);
  ipc::Status status{};
  if (statuses.wait_newest(status, 120s) == 0) {
    std::fprintf(stderr, "soak: no needlesteerd status within 120 s (log: %s)\n", log.c_str());
    ::kill(daemon, SIGTERM);
    return 1;
  }
  std::printf("needlesteerd pid %d, log %s, %.1f minutes\n", daemon, log.c_str(), options.minutes);
  std::vector<Round> rounds;
  const auto start = Clock::now();
  const auto end = start + std::chrono::duration<double>(options.minutes * 60.0);
  while (Clock::now() < end) {
    Round round = one_round(options, settings, daemon, statuses);
    round.elapsed_s = std::chrono::duration<double>(Clock::now() - start).count();
    rounds.push_back(round);
    std::printf("round %zu: %s, mean %.3f mm, RSS %.1f MB, heap %.2f MB\n", rounds.size(),
                round.done ? "DONE" : "not DONE", round.mean_mm, round.rss_MB, round.heap_MB);
    std::fflush(stdout);
  }
  ::kill(daemon, SIGTERM);
  int wait_status = 0;
  ::waitpid(daemon, &wait_status, 0);
  report(rounds, options.out);
  std::printf("needlesteerd exit status %d\n",
              WIFEXITED(wait_status) ? WEXITSTATUS(wait_status) : -1);
  return 0;
}
