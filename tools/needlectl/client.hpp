#pragma once
// needlectl's side of the DDS interface: one participant with the daemon's inputs as writers and
// its outputs as readers (docs/DAEMON.md).
#include <array>
#include <chrono>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "ipc/endpoint.hpp"

namespace needlesteer::needlectl {

class Client {
 public:
  /// max_silence: how long the daemon's status may stay away before a wait gives up on it.
  explicit Client(const ipc::DdsSettings& settings,
                  std::chrono::milliseconds max_silence = std::chrono::seconds(2));

  /// Waits up to `timeout` for the daemon's status (transient-local: its last one at once).
  std::optional<ipc::Status> status(std::chrono::milliseconds timeout);
  /// The newest status, taken now; throws std::runtime_error when the daemon went away: its
  /// status writer is gone (a clean stop), or no status came for max_silence (a crash, a hang).
  ipc::Status alive_status();
  void send(ipc::Action action);
  void send_setpoint(double progress);
  /// Publishes the path (points in the gel rest frame G, m; 2 to kMaxTrajectoryPoints) under a
  /// sequence number of its own (from the clock, so that runs of needlectl differ); returns it.
  std::uint32_t send_trajectory(const std::vector<std::array<double, 3>>& points_G_m);
  /// Every tip error received since the last call, in order; their number.
  int poll_tips(const std::function<void(const ipc::TipError&)>& each);
  /// Whether this client's readers receive through shared memory (iceoryx).
  [[nodiscard]] bool shared_memory() const;
  /// Waits until the daemon's input readers have matched ours (so a first sample is not lost).
  bool wait_for_daemon(std::chrono::milliseconds timeout);

 private:
  ipc::Participant participant_;
  ipc::Writer<ipc::Setpoint> setpoint_;
  ipc::Writer<ipc::Command> command_;
  ipc::Writer<ipc::Trajectory> trajectory_;
  ipc::Reader<ipc::Status> status_;
  ipc::Reader<ipc::TipError> tip_;
  std::uint32_t setpoints_sent_ = 0;
  std::uint32_t commands_sent_ = 0;
  std::optional<ipc::Status> last_status_;
  std::chrono::steady_clock::time_point last_status_time_;
  std::chrono::milliseconds max_silence_;
};

/// The state's name (Status::state, JointCommand::state).
std::string state_name(std::uint8_t state);
/// The state with why it is so: "FAULT: <reason>", "HOLD: <reason>", "INSERTING".
std::string state_line(const ipc::Status& status);
/// The closed loop's line ("feedback tip: measurement 12.5 ms old, ..."); "" when the daemon
/// runs open loop (feedback.mode = "none").
std::string feedback_line(const ipc::Status& status);

}  // namespace needlesteer::needlectl
