#pragma once
// What the controller believes, for the live view on ROS 2 (docs/DAEMON.md "From ROS 2": the
// markers and the path): the model's needle and the path as the gel carries it, in the robot's
// world, taken by the control thread every few cycles and drawn by the publisher thread. Of a
// fixed size, so that taking it allocates nothing.
#include <array>
#include <cstdint>

#include <Eigen/Geometry>

#include "config/scenario.hpp"
#include "ipc/topics.hpp"
#include "runtime/insertion_session.hpp"

namespace needlesteer::daemon {

struct ControllerView {
  /// How often it is taken and drawn ("a few hertz": RViz's view, not a control signal).
  static constexpr double kRate_Hz = 10.0;
  /// The most path points drawn: a longer path is drawn through every k-th point (and its last).
  static constexpr int kMaxPathPoints = 1024;
  static constexpr int kMaxNeedleNodes = config::kMaxNeedleElements + 1;

  ipc::Time stamp{};                  ///< the cycle's, as its TipError's
  std::uint32_t sequence_number = 0;  ///< the cycle's
  /// The robot's world in the model's frame (gel.X_WG as registered is X_WM gel.X_WG).
  Eigen::Isometry3d X_WM = Eigen::Isometry3d::Identity();
  int needle_node_count = 0;
  std::array<Eigen::Vector3d, kMaxNeedleNodes> p_WNeedle;  ///< base to tip, the tip as TipError's
  int path_point_count = 0;
  std::array<Eigen::Vector3d, kMaxPathPoints> p_WPath;  ///< the deformed path, start to end
  Eigen::Vector3d p_WTarget = Eigen::Vector3d::Zero();
};

/// Whether the scenario's [ros2] uses the view: its markers or its path topic is on, or
/// /tf_static, whose gel moves where the view's registration (X_WM) puts it.
[[nodiscard]] inline bool draws_view(const config::Ros2Config& ros2) {
  const config::Ros2Topics& topics = ros2.topics;
  return ros2.enabled &&
         (!topics.markers.empty() || !topics.path.empty() || !topics.tf_static.empty());
}

/// The session's needle and path now, for the cycle numbered `sequence_number` stamped `stamp`
/// whose target is p_WTarget. Real-time safe.
void take_view(const runtime::InsertionSession& session, const Eigen::Vector3d& p_WTarget,
               const ipc::Time& stamp, std::uint32_t sequence_number, ControllerView& view);

}  // namespace needlesteer::daemon
