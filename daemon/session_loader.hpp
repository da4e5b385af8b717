#pragma once
// The trajectory topic's consumer (ARCHITECTURE.md section 4): each trajectory sample becomes the
// scenario with that path, validated as the scenario's own [trajectory] would be (inside the gel,
// clear of the obstacles, a reachable start pose: the same messages), and a new insertion session
// built for it, all in the loader thread (it allocates and takes seconds), then offered to the
// control thread, which swaps it in when it is not inserting. A refused trajectory is reported in
// the status with its reason; the session in use stays.
#include <atomic>
#include <functional>
#include <string>

#include "config/scenario.hpp"
#include "daemon/session_exchange.hpp"
#include "ipc/latest_value.hpp"
#include "ipc/topics.hpp"

namespace needlesteer::daemon {

/// The daemon's scenario with one more layer on top (TOML text, and its name for messages).
using ScenarioWithLayer =
    std::function<config::Scenario(const std::string& layer, const std::string& source_name)>;

/// The [trajectory] layer of a sample: its points as trajectory.points_m (G frame, m). Throws
/// std::invalid_argument when the sample holds fewer than 2 or more than kMaxTrajectoryPoints.
std::string trajectory_layer(const ipc::Trajectory& sample);

class SessionLoader {
 public:
  SessionLoader(ScenarioWithLayer scenario_with, SessionExchange& exchange);

  /// The DDS input thread: a new sample (wait-free; the newest wins).
  void submit(const ipc::Trajectory& sample);
  /// The thread's body: builds a session for each new sample, frees retired ones, until `stop`.
  void run(const std::atomic<bool>& stop);

 private:
  void load(const ipc::Trajectory& sample);

  ScenarioWithLayer scenario_with_;
  SessionExchange& exchange_;
  ipc::LatestValue<ipc::Trajectory> samples_;
};

}  // namespace needlesteer::daemon
