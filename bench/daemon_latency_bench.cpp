// The daemon's latencies (docs/DAEMON.md), against a needlesteerd already running in READY:
// starts an insertion, sends setpoints at 200 Hz for a while, and times each setpoint from its
// write to the first joint command that used it (it waits for the next cycle, the step, the
// publisher and DDS) and samples the linearisation age of the status; then reads the control
// loop's wake-up latency and step time from the status, prints the table, and aborts and resets
// the daemon back to READY.
//   build/bench/daemon_latency_bench [--domain N] [--dds-config FILE] [--seconds S]
#include <chrono>
#include <cstdio>
#include <map>
#include <string>
#include <thread>
#include <vector>

#include <spdlog/fmt/fmt.h>
#include <CLI/CLI.hpp>

#include "ipc/endpoint.hpp"
#include "runtime/percentiles.hpp"

namespace {

using namespace needlesteer;
using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

template <class Writer>
void wait_matched(const Writer& writer) {
  const auto until = Clock::now() + 10s;
  while (writer.matched_readers() == 0) {
    if (Clock::now() > until) {
      throw std::runtime_error("no needlesteerd matched within 10 s");
    }
    std::this_thread::sleep_for(5ms);
  }
}

void send(ipc::Writer<ipc::Command>& writer, ipc::Action action) {
  ipc::Command command{};
  command.action = static_cast<std::uint8_t>(action);
  writer.write(command);
}

struct Measured {
  std::vector<double> latencies_ms;  ///< per used setpoint, write to first joint command
  std::vector<double> ages_ms;       ///< the linearisation age of each status while inserting
};

// Setpoints at 200 Hz, c rising at the scenario's 0.05 per second (3.84 mm/s: through the
// puncture and 30 mm into the gel in 10 s).
Measured measure(const ipc::Participant& participant, ipc::Reader<ipc::Status>& statuses,
                 double seconds) {
  ipc::Writer<ipc::Setpoint> setpoints(participant);
  ipc::Writer<ipc::Command> commands(participant);
  ipc::Reader<ipc::JointCommand> joint_commands(participant);
  wait_matched(setpoints);
  wait_matched(commands);
  std::map<std::uint32_t, Clock::time_point> sent;
  Measured measured;
  std::uint32_t newest_used = 0;
  ipc::Setpoint setpoint{};
  send(commands, ipc::Action::start);
  const auto start = Clock::now();
  for (std::uint32_t k = 1; Clock::now() - start < std::chrono::duration<double>(seconds); ++k) {
    setpoint.sequence_number = k;
    setpoint.progress = 0.05 * std::chrono::duration<double>(Clock::now() - start).count();
    sent[k] = Clock::now();
    setpoints.write(setpoint);
    joint_commands.take_each([&](const ipc::JointCommand& command) {
      const std::uint32_t used = command.setpoint_sequence_number;
      if (used > newest_used && sent.contains(used)) {
        measured.latencies_ms.push_back(
            std::chrono::duration<double, std::milli>(Clock::now() - sent[used]).count());
        newest_used = used;
      }
    });
    statuses.take_each([&](const ipc::Status& status) {
      if (status.state == 2 || status.state == 3) {  // APPROACH, INSERTING
        measured.ages_ms.push_back(status.linearization_age_s * 1e3);
      }
    });
    std::this_thread::sleep_for(5ms);
  }
  send(commands, ipc::Action::abort);
  std::this_thread::sleep_for(200ms);
  send(commands, ipc::Action::reset);
  std::this_thread::sleep_for(200ms);
  return measured;
}

void print_row(const char* what, const runtime::Percentiles& p, const std::string& n) {
  std::printf("| %-44s | %8.3f | %8.3f | %8.3f | %6s |\n", what, p.p50, p.p99, p.max, n.c_str());
}

// The daemon's own statistics (of its last 512 cycles), not counted here.
void print_daemon_row(const char* what, const runtime::Percentiles& p) {
  print_row(what, p, "daemon");
}

// Values measured here: their percentiles and count.
void print_measured_row(const char* what, std::vector<double> values) {
  print_row(what, runtime::percentiles_in_place(values), std::to_string(values.size()));
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"daemon_latency_bench: needlesteerd's latencies over DDS"};
  int domain = 0;
  std::string dds_config;
  double seconds = 10.0;
  app.add_option("--domain", domain, "DDS domain of the daemon")->capture_default_str();
  app.add_option("--dds-config", dds_config, "Cyclone DDS configuration (default: loopback)");
  app.add_option("--seconds", seconds, "How long to measure")->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  ipc::DdsSettings settings;
  settings.domain_id = static_cast<std::uint32_t>(domain);
  settings.config = dds_config.empty() ? ipc::loopback_config() : ipc::config_file_uri(dds_config);
  const ipc::Participant participant(settings);
  ipc::Reader<ipc::Status> status_reader(participant);
  ipc::Status status{};
  if (status_reader.wait_newest(status, 10s) == 0 || status.state != 1) {
    std::fprintf(stderr, "daemon_latency_bench: needs a needlesteerd in READY on domain %d\n",
                 domain);
    return 1;
  }
  const Measured measured = measure(participant, status_reader, seconds);
  status_reader.wait_newest(status, 2s);
  std::printf(
      "needlesteerd latencies, %.0f s of insertion (%u cycles, %u overruns, %u skipped)\n\n",
      seconds, status.cycles, status.overruns, status.skipped_cycles);
  std::printf("| %-44s | %8s | %8s | %8s | %6s |\n", "quantity (ms)", "p50", "p99", "max", "n");
  std::printf("|---|---|---|---|---|\n");
  print_daemon_row("control loop wake-up latency (after deadline)",
                   {status.wakeup_latency_p50_s * 1e3, status.wakeup_latency_p99_s * 1e3,
                    status.wakeup_latency_max_s * 1e3});
  print_measured_row("setpoint to joint command, over DDS", measured.latencies_ms);
  print_daemon_row("inverse step time", {status.step_time_p50_s * 1e3, status.step_time_p99_s * 1e3,
                                         status.step_time_max_s * 1e3});
  print_measured_row("linearisation age (status samples)", measured.ages_ms);
  return 0;
}
