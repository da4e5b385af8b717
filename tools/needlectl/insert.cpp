#include "tools/needlectl/insert.hpp"

#include <algorithm>
#include <iostream>
#include <thread>

#include <spdlog/fmt/fmt.h>

#include "daemon/daemon_state.hpp"

namespace needlesteer::needlectl {

namespace {

using namespace std::chrono_literals;
using daemon::State;
using Clock = std::chrono::steady_clock;

// How long the daemon may take to settle at c = 1 before the client gives up.
constexpr auto kSettleTimeout = 60s;

struct ErrorStatistics {
  int samples = 0;
  double sum_m = 0.0;
  double max_m = 0.0;
  double last_m = 0.0;
  double last_c = 0.0;
  double last_depth_m = 0.0;
  int punctured = 0;

  void add(const ipc::TipError& tip) {
    last_m = tip.error_norm_m;
    last_c = tip.progress;
    last_depth_m = tip.insertion_depth_m;
    // Counted from the first cycle after the puncture, as `needlesteer run` counts them: the
    // puncture cycle's state is still the indented one (docs/controller.md).
    if (tip.insertion_depth_m > 0.0 && punctured++ > 0) {
      ++samples;
      sum_m += tip.error_norm_m;
      max_m = std::max(max_m, tip.error_norm_m);
    }
  }
};

void draw(double c, const ErrorStatistics& errors, State state) {
  constexpr int kWidth = 30;
  const int filled = static_cast<int>(c * kWidth);
  std::cerr << fmt::format("\r[{}{}] {:3.0f}%  {:9}  depth {:5.1f} mm  error {:.3f} mm",
                           std::string(static_cast<std::size_t>(filled), '#'),
                           std::string(static_cast<std::size_t>(kWidth - filled), ' '), 100.0 * c,
                           daemon::to_string(state), errors.last_depth_m * 1e3, errors.last_m * 1e3)
            << std::flush;
}

}  // namespace

InsertSummary insert(Client& client, const ipc::Status& initial, double speed_mm_s,
                     bool progress_bar) {
  InsertSummary summary;
  const auto state_of = [](const ipc::Status& s) { return static_cast<State>(s.state); };
  if (state_of(initial) != State::ready) {
    summary.reason =
        fmt::format("the daemon is {}{}: it inserts from READY (needlectl reset)",
                    daemon::to_string(state_of(initial)),
                    initial.fault_reason[0] != '\0' ? std::string(" (") + initial.fault_reason + ")"
                                                    : std::string());
    return summary;
  }
  if (!client.wait_for_daemon(5s)) {
    summary.reason = "the daemon's setpoint and command readers did not match within 5 s";
    return summary;
  }
  const double rate_per_s = speed_mm_s * 1e-3 / initial.path_length_m;
  ErrorStatistics errors;
  summary.status = initial;
  client.send_setpoint(0.0);
  client.send(ipc::Action::start);
  const auto start = Clock::now();
  auto end_of_ramp = Clock::time_point::max();
  for (;;) {
    const double elapsed_s = std::chrono::duration<double>(Clock::now() - start).count();
    const double c = std::min(1.0, rate_per_s * elapsed_s);
    client.send_setpoint(c);  // every period: a setpoint older than its allowed age holds
    if (c >= 1.0 && end_of_ramp == Clock::time_point::max()) {
      end_of_ramp = Clock::now();
    }
    client.poll_tips([&](const ipc::TipError& tip) { errors.add(tip); });
    if (const auto status = client.status(0ms)) {
      summary.status = *status;
    }
    const State state = state_of(summary.status);
    if (progress_bar) {
      draw(c, errors, state);
    }
    if (state == State::done || state == State::fault) {
      summary.done = state == State::done;
      summary.reason = summary.done ? "" : std::string("FAULT: ") + summary.status.fault_reason;
      break;
    }
    if (Clock::now() - end_of_ramp > kSettleTimeout) {
      summary.reason = "the daemon did not reach DONE within 60 s of c = 1";
      break;
    }
    // Faster than the daemon's cycle, so that every cycle sees c advance evenly.
    std::this_thread::sleep_for(5ms);
  }
  if (progress_bar) {
    std::cerr << '\n';
  }
  std::this_thread::sleep_for(100ms);  // the last cycles' samples
  client.poll_tips([&](const ipc::TipError& tip) { errors.add(tip); });
  summary.samples = errors.samples;
  summary.error_mean_m = errors.samples > 0 ? errors.sum_m / errors.samples : 0.0;
  summary.error_max_m = errors.max_m;
  summary.final_error_m = errors.last_m;
  summary.duration_s = std::chrono::duration<double>(Clock::now() - start).count();
  return summary;
}

std::string describe(const InsertSummary& summary) {
  const ipc::Status& s = summary.status;
  return fmt::format(
      "{} in {:.1f} s: tip error mean {:.3f} mm, max {:.3f} mm, final {:.3f} mm ({} cycles in "
      "the gel)\ndaemon: {} cycles, {} overruns, {} skipped; step time p50 {:.1f} ms, p99 {:.1f} "
      "ms, max {:.1f} ms\n",
      summary.done ? "DONE" : "stopped", summary.duration_s, summary.error_mean_m * 1e3,
      summary.error_max_m * 1e3, summary.final_error_m * 1e3, summary.samples, s.cycles, s.overruns,
      s.skipped_cycles, s.step_time_p50_s * 1e3, s.step_time_p99_s * 1e3, s.step_time_max_s * 1e3);
}

}  // namespace needlesteer::needlectl
