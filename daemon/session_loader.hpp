#pragma once
// The trajectory topic's consumer (ARCHITECTURE.md section 4): each trajectory sample becomes the
// scenario with that path, validated as the scenario's own [trajectory] would be (inside the gel,
// clear of the obstacles, a reachable start pose: the same messages), and a new insertion session
// built for it, all in the loader thread (it allocates and takes seconds), then offered to the
// control thread, which swaps it in when it is not inserting. A refused trajectory is reported in
// the status with its reason; the session in use stays. A reset is a fresh session of the newest
// trajectory, built here too, so the control thread never waits for one.
#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>

#include "config/scenario.hpp"
#include "daemon/session_exchange.hpp"
#include "ipc/topics.hpp"
#include "runtime/latest_value.hpp"

namespace needlesteer::daemon {

/// The daemon's scenario with one more layer on top (TOML text, and its name for messages).
using ScenarioWithLayer =
    std::function<config::Scenario(const std::string& layer, const std::string& source_name)>;

/// The [trajectory] layer of a sample: its points as trajectory.points_m (G frame, m). Throws
/// std::invalid_argument when the sample holds fewer than 2 or more than kMaxTrajectoryPoints.
std::string trajectory_layer(const ipc::Trajectory& sample);

/// A session of the daemon's (the inverse controller) for the scenario; what its compliance
/// worker could not get of daemon.worker_realtime_priority is logged, once per session.
std::unique_ptr<InsertionSession> daemon_session(const config::Scenario& scenario,
                                                 runtime::SessionSeam* seam);

class SessionLoader {
 public:
  /// `first` is the scenario of the session the daemon starts with; seam: a test's, handed to
  /// every session built (runtime/session_seam.hpp), null in production.
  SessionLoader(ScenarioWithLayer scenario_with, SessionExchange& exchange, config::Scenario first,
                runtime::SessionSeam* seam = nullptr);

  /// The DDS input thread: a new sample (wait-free; the newest wins).
  void submit(const ipc::Trajectory& sample);
  /// The thread's body: builds a session for each new sample and each reset, frees retired ones,
  /// until `stop`. A fault boundary: what throws is logged and the thread goes on.
  void run(const std::atomic<bool>& stop);

 private:
  /// One round of the thread's work; false when there was nothing to do.
  bool work();
  void load(const ipc::Trajectory& sample);
  void build_fresh();

  ScenarioWithLayer scenario_with_;
  SessionExchange& exchange_;
  runtime::LatestValue<ipc::Trajectory> samples_;
  config::Scenario newest_;  ///< the scenario of the newest session offered (or the first)
  std::uint32_t newest_sequence_ = 0;
  runtime::SessionSeam* seam_;
};

}  // namespace needlesteer::daemon
