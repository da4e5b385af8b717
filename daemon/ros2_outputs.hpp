#pragma once
// What the publisher thread writes on the standard ROS 2 topics (docs/DAEMON.md "From ROS 2"):
// the joint command to a ros2_control controller every cycle, /tf (the needle's base and tip and
// the target, every cycle), /tf_static (the gel, again when the markers register it elsewhere)
// and /robot_description (the URDF) once, the status on /diagnostics once a second, and the
// controller's view (the markers and the path) as the control thread takes it. Only what the
// scenario's [ros2] names is made.
#include <chrono>
#include <optional>
#include <vector>

#include <Eigen/Geometry>

#include "config/scenario.hpp"
#include "daemon/loop_mailboxes.hpp"
#include "fem/mesh/tet_mesh.hpp"
#include "ipc/endpoint.hpp"
#include "ipc/ros2_diagnostics.hpp"
#include "ipc/ros2_samples.hpp"
#include "ipc/ros2_transforms.hpp"
#include "ipc/ros2_view.hpp"

namespace needlesteer::daemon {

/// The joint command as a ros2_control cell's controller takes it (ros2.command_interface).
class Ros2Commands {
 public:
  /// Throws when the interface is "none" (make none of this then).
  Ros2Commands(const ipc::Participant& participant, const config::Scenario& scenario);
  void write(const ipc::JointCommand& command);

 private:
  ipc::ros2::CommandSamples samples_;
  std::optional<ipc::Writer<ipc::ros2::Float64MultiArray>> forward_position_;
  std::optional<ipc::Writer<ipc::ros2::JointTrajectory>> joint_trajectory_;
};

/// /tf every cycle: where the joint command puts the needle's base, the model's tip, the target.
class Ros2Transforms {
 public:
  Ros2Transforms(const ipc::Participant& participant, const config::Scenario& scenario);
  void write(const CycleSamples& samples);

 private:
  robot::SerialChain chain_;
  Eigen::Isometry3d X_WR_;
  Eigen::Isometry3d X_EB_;
  ipc::ros2::TransformSamples samples_;
  std::vector<Eigen::Isometry3d> X_WC_;  ///< the children's poses, sized once
  ipc::Writer<ipc::ros2::TFMessage> writer_;
};

/// The controller's view on /needlesteer/markers and /needlesteer/path, and the gel's pose on
/// /tf_static as the view's registration has it.
class Ros2View {
 public:
  /// gel_mesh: the gel at rest, whose outline is drawn.
  Ros2View(const ipc::Participant& participant, const config::Scenario& scenario,
           const fem::TetMesh& gel_mesh);
  void write(const ControllerView& view);

 private:
  void write_gel_pose(const Eigen::Isometry3d& X_WM, const ipc::Time& stamp);

  ipc::ros2::SceneMarkers scene_;
  std::optional<ipc::Writer<ipc::ros2::MarkerArray>> markers_;
  std::optional<ipc::Writer<ipc::ros2::Path>> path_;
  std::optional<ipc::Writer<ipc::ros2::TFMessage>> static_transforms_;
  ipc::ros2::TransformSamples gel_;
  Eigen::Isometry3d X_WG_;
  Eigen::Isometry3d X_WM_sent_ = Eigen::Isometry3d::Identity();
};

class Ros2Outputs {
 public:
  /// Writes the once-only ones (the URDF, the gel's static transform) at once. gel_mesh: the
  /// gel at rest (its outline is drawn).
  Ros2Outputs(const ipc::Participant& participant, const config::Scenario& scenario,
              const fem::TetMesh& gel_mesh);
  /// A control cycle's samples; send_command false: no joint command (another controller).
  void cycle(const CycleSamples& samples);
  /// The newest status, as it is published: /diagnostics once a second.
  void status(const ipc::Status& status, std::chrono::steady_clock::time_point now);
  /// The controller's newest view.
  void view(const ControllerView& view);

 private:
  std::optional<Ros2Commands> commands_;
  std::optional<Ros2Transforms> transforms_;
  std::optional<ipc::Writer<ipc::ros2::String>> robot_description_;
  std::optional<Ros2View> view_;
  std::optional<ipc::Writer<ipc::ros2::DiagnosticArray>> diagnostics_;
  ipc::ros2::DiagnosticsSample diagnostics_sample_;
  std::chrono::steady_clock::time_point next_diagnostics_;
};

}  // namespace needlesteer::daemon
