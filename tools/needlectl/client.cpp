#include "tools/needlectl/client.hpp"

#include <dds/ddsc/dds_loan_api.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <thread>

#include <spdlog/fmt/fmt.h>

#include "ipc/stamp.hpp"
#include "ipc/state.hpp"

namespace needlesteer::needlectl {

std::string state_name(std::uint8_t state) {
  return state <= 6 ? std::string(ipc::to_string(static_cast<ipc::State>(state)))
                    : "state " + std::to_string(state);
}

std::string state_line(const ipc::Status& status) {
  std::string line = state_name(status.state);
  for (const char* reason : {status.fault_reason, status.hold_reason}) {
    if (reason[0] != '\0') {
      line += std::string(": ") + reason;
    }
  }
  return line;
}

std::string feedback_line(const ipc::Status& s) {
  const auto mode = static_cast<ipc::FeedbackMode>(s.feedback_mode);
  if (mode == ipc::FeedbackMode::none) {
    return "";
  }
  const std::string age = std::isfinite(s.measurement_age_s)
                              ? fmt::format("measurement {:.1f} ms old", s.measurement_age_s * 1e3)
                              : std::string("no measurement yet");
  return fmt::format(
      "feedback {}: {}, {} accepted, {} refused{}; registration innovation {:.3f} mm\n",
      ipc::to_string(mode), age, s.measurements_accepted, s.measurements_refused,
      s.measurements_refused > 0 ? std::string(" (last: ") + s.measurement_refusal_reason + ")"
                                 : std::string(),
      s.registration_innovation_m * 1e3);
}

Client::Client(const ipc::DdsSettings& settings, std::chrono::milliseconds max_silence)
    : participant_(settings),
      setpoint_(participant_),
      command_(participant_),
      trajectory_(participant_),
      status_(participant_),
      tip_(participant_),
      max_silence_(max_silence) {}

std::optional<ipc::Status> Client::status(std::chrono::milliseconds timeout) {
  ipc::Status status{};
  if (status_.wait_newest(status, timeout) > 0) {
    last_status_ = status;
    last_status_time_ = std::chrono::steady_clock::now();
  }
  return last_status_;
}

ipc::Status Client::alive_status() {
  const std::optional<ipc::Status> newest = status(std::chrono::milliseconds(0));
  const double silence_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - last_status_time_).count();
  if (!newest || status_.matched_writers() == 0) {
    throw std::runtime_error(fmt::format(
        "the daemon went away: its status writer is gone ({}, last status {:.1f} s ago)",
        newest ? state_name(newest->state) : "never seen", silence_s));
  }
  if (silence_s > std::chrono::duration<double>(max_silence_).count()) {
    throw std::runtime_error(fmt::format(
        "the daemon went away: no status for {:.1f} s (it was {}; needlectl --timeout {:.1f})",
        silence_s, state_name(newest->state), std::chrono::duration<double>(max_silence_).count()));
  }
  return *newest;
}

bool Client::wait_for_daemon(std::chrono::milliseconds timeout) {
  const auto until = std::chrono::steady_clock::now() + timeout;
  while (setpoint_.matched_readers() < 1 || command_.matched_readers() < 1 ||
         trajectory_.matched_readers() < 1) {
    if (std::chrono::steady_clock::now() > until) {
      return false;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return true;
}

void Client::send(ipc::Action action) {
  ipc::Command command{};
  command.stamp = ipc::wall_stamp();
  command.sequence_number = commands_sent_++;
  command.action = static_cast<std::uint8_t>(action);
  command_.write(command);
}

void Client::send_setpoint(double progress) {
  ipc::Setpoint setpoint{};
  setpoint.stamp = ipc::wall_stamp();
  setpoint.sequence_number = setpoints_sent_++;
  setpoint.progress = progress;
  setpoint_.write(setpoint);
}

std::uint32_t Client::send_trajectory(const std::vector<std::array<double, 3>>& points_G_m) {
  if (points_G_m.size() < 2 || points_G_m.size() > ipc::kMaxTrajectoryPoints) {
    throw std::invalid_argument("a trajectory holds 2 to " +
                                std::to_string(ipc::kMaxTrajectoryPoints) + " points, not " +
                                std::to_string(points_G_m.size()));
  }
  ipc::Trajectory trajectory{};
  trajectory.stamp = ipc::wall_stamp();
  const auto ms = std::chrono::duration_cast<std::chrono::milliseconds>(
      std::chrono::system_clock::now().time_since_epoch());
  trajectory.sequence_number = std::max<std::uint32_t>(1, static_cast<std::uint32_t>(ms.count()));
  trajectory.point_count = static_cast<std::uint32_t>(points_G_m.size());
  for (std::size_t i = 0; i < points_G_m.size(); ++i) {
    std::copy(points_G_m[i].begin(), points_G_m[i].end(), &trajectory.points_g_m[3 * i]);
  }
  trajectory_.write(trajectory);
  return trajectory.sequence_number;
}

bool Client::shared_memory() const { return dds_is_shared_memory_available(tip_.get()); }

int Client::poll_tips(const std::function<void(const ipc::TipError&)>& each) {
  return tip_.take_each(each);
}

}  // namespace needlesteer::needlectl
