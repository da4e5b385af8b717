#include "tools/needlectl/insert.hpp"

#include <algorithm>
#include <fstream>
#include <iostream>
#include <string_view>
#include <thread>

#include <spdlog/fmt/fmt.h>
#include <nlohmann/json.hpp>

#include "ipc/state.hpp"

namespace needlesteer::needlectl {

namespace {

using namespace std::chrono_literals;
using ipc::State;
using Clock = std::chrono::steady_clock;

// How long the daemon may take to settle at c = 1 before the client gives up.
constexpr auto kSettleTimeout = 60s;

// The live figures of the progress bar (the summary's are the daemon's own, from its status).
struct LiveTip {
  double error_m = 0.0;
  double depth_m = 0.0;

  void add(const ipc::TipError& tip) {
    error_m = tip.error_norm_m;
    depth_m = tip.insertion_depth_m;
  }
};

void draw(double c, const LiveTip& errors, State state) {
  constexpr int kWidth = 30;
  const int filled = static_cast<int>(c * kWidth);
  std::cerr << fmt::format("\r[{}{}] {:3.0f}%  {:9}  depth {:5.1f} mm  error {:.3f} mm",
                           std::string(static_cast<std::size_t>(filled), '#'),
                           std::string(static_cast<std::size_t>(kWidth - filled), ' '), 100.0 * c,
                           ipc::to_string(state), errors.depth_m * 1e3, errors.error_m * 1e3)
            << std::flush;
}

State state_of(const ipc::Status& status) { return static_cast<State>(status.state); }

// Why the daemon cannot start an insertion now; empty when it can.
std::string not_ready(const ipc::Status& status) {
  if (state_of(status) == State::ready) {
    // READY but waiting for what a START needs (a robot driver's pose): the daemon says so.
    if (std::string_view(status.hold_reason).find("START refused") != std::string_view::npos) {
      return fmt::format("the daemon cannot start yet: {}", status.hold_reason);
    }
    return {};
  }
  return fmt::format("the daemon is {}{}: it inserts from READY (needlectl reset)",
                     ipc::to_string(state_of(status)),
                     status.fault_reason[0] != '\0' ? std::string(" (") + status.fault_reason + ")"
                                                    : std::string());
}

// The ramp: c from 0 to 1 at rate_per_s, until the daemon reports DONE or FAULT.
void ramp(Client& client, double rate_per_s, bool progress_bar, LiveTip& errors,
          InsertSummary& summary) {
  const auto collect = [&](const ipc::TipError& tip) {
    errors.add(tip);
    summary.tips.push_back(tip);
  };
  const auto start = Clock::now();
  auto end_of_ramp = Clock::time_point::max();
  double last_progress = 0.0;
  for (;;) {
    const double c =
        std::min(1.0, rate_per_s * std::chrono::duration<double>(Clock::now() - start).count());
    client.send_setpoint(c);  // every period: a setpoint older than its allowed age holds
    // The daemon's own progress may lag the ramp (a compliance worker behind slows it): the
    // wait for DONE runs from the ramp's end or from the daemon's last progress, the later.
    if ((c >= 1.0 && end_of_ramp == Clock::time_point::max()) ||
        (c >= 1.0 && summary.status.progress > last_progress)) {
      end_of_ramp = Clock::now();
      last_progress = summary.status.progress;
    }
    client.poll_tips(collect);
    summary.status = client.alive_status();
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
      summary.reason =
          "the daemon did not reach DONE within 60 s of c = 1 and of its last progress";
      break;
    }
    // Faster than the daemon's cycle, so that every cycle sees c advance evenly.
    std::this_thread::sleep_for(5ms);
  }
  std::this_thread::sleep_for(100ms);  // the last cycles' samples
  client.poll_tips(collect);
}

}  // namespace

InsertSummary insert(Client& client, const ipc::Status& initial, double speed_mm_s,
                     bool progress_bar) {
  InsertSummary summary;
  summary.reason = not_ready(initial);
  if (!summary.reason.empty()) {
    return summary;
  }
  if (!client.wait_for_daemon(5s)) {
    summary.reason = "the daemon's setpoint and command readers did not match within 5 s";
    return summary;
  }
  LiveTip errors;
  summary.status = initial;
  client.send_setpoint(0.0);
  client.send(ipc::Action::start);
  const auto start = Clock::now();
  ramp(client, speed_mm_s * 1e-3 / initial.path_length_m, progress_bar, errors, summary);
  if (progress_bar) {
    std::cerr << '\n';
  }
  // The daemon's session counted them, by the rule every program uses
  // (runtime/error_statistics.hpp).
  summary.samples = static_cast<int>(summary.status.tracked_cycles);
  summary.error_mean_m = summary.status.target_error_mean_m;
  summary.error_max_m = summary.status.target_error_max_m;
  summary.final_error_m = summary.status.target_error_final_m;
  summary.duration_s = std::chrono::duration<double>(Clock::now() - start).count();
  summary.shared_memory = client.shared_memory();
  return summary;
}

std::string describe(const InsertSummary& summary) {
  const ipc::Status& s = summary.status;
  return fmt::format(
      "{} in {:.1f} s{}: ended {:.3f} mm from the target (DONE within {:.3f} mm); tip error mean "
      "{:.3f} mm, max {:.3f} mm ({} cycles in the gel)\ndaemon: {} cycles, {} overruns, {} "
      "skipped; step time p50 {:.1f} ms, p99 {:.1f} ms, max {:.1f} ms\n{}",
      summary.done ? "DONE" : "stopped", summary.duration_s,
      summary.shared_memory ? " over shared memory" : "", summary.final_error_m * 1e3,
      s.done_tolerance_m * 1e3, summary.error_mean_m * 1e3, summary.error_max_m * 1e3,
      summary.samples, s.cycles, s.overruns, s.skipped_cycles, s.step_time_p50_s * 1e3,
      s.step_time_p99_s * 1e3, s.step_time_max_s * 1e3, feedback_line(s));
}

void write_insert_results(const InsertSummary& summary, double speed_mm_s,
                          const std::filesystem::path& dir) {
  std::filesystem::create_directories(dir);
  std::ofstream csv(dir / "tip_error.csv");
  csv << "sequence,progress,insertion_depth_mm,error_mm,theta1_rad,theta2_rad,tip_x_m,tip_y_m,"
         "tip_z_m,target_x_m,target_y_m,target_z_m\n";
  for (const ipc::TipError& t : summary.tips) {
    csv << fmt::format(
        "{},{:.6f},{:.4f},{:.6f},{:.6f},{:.6f},{:.7f},{:.7f},{:.7f},{:.7f},{:.7f},{:.7f}\n",
        t.sequence_number, t.progress, t.insertion_depth_m * 1e3, t.error_norm_m * 1e3,
        t.theta1_rad, t.theta2_rad, t.tip_w_m[0], t.tip_w_m[1], t.tip_w_m[2], t.target_w_m[0],
        t.target_w_m[1], t.target_w_m[2]);
  }
  const ipc::Status& s = summary.status;
  const nlohmann::json json = {
      {"done", summary.done},
      {"reason", summary.reason},
      {"speed_mm_s", speed_mm_s},
      {"duration_s", summary.duration_s},
      {"cycles_in_gel", summary.samples},
      {"target_error_mean_mm", summary.error_mean_m * 1e3},
      {"target_error_max_mm", summary.error_max_m * 1e3},
      {"final_target_error_mm", summary.final_error_m * 1e3},
      {"done_tolerance_mm", s.done_tolerance_m * 1e3},
      {"cycles", s.cycles},
      {"overruns", s.overruns},
      {"skipped_cycles", s.skipped_cycles},
      {"step_time_ms_p50", s.step_time_p50_s * 1e3},
      {"step_time_ms_p99", s.step_time_p99_s * 1e3},
      {"step_time_ms_max", s.step_time_max_s * 1e3},
      {"progress_limited_cycles", s.progress_limited_cycles},
      {"refused_samples", s.rejected_sample_count},
      {"feedback_mode", ipc::to_string(static_cast<ipc::FeedbackMode>(s.feedback_mode))},
      {"measurements_accepted", s.measurements_accepted},
      {"measurements_refused", s.measurements_refused},
      {"measurement_refusal_reason", s.measurement_refusal_reason},
  };
  std::ofstream(dir / "summary.json") << json.dump(2) << '\n';
}

}  // namespace needlesteer::needlectl
