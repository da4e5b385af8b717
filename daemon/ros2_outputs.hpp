#pragma once
// What the publisher thread writes on the standard ROS 2 topics (docs/DAEMON.md "From ROS 2"):
// the joint command to a ros2_control controller every cycle, /tf (the needle's base and tip and
// the target, every cycle), /tf_static (the gel) and /robot_description (the URDF) once, and the
// status on /diagnostics once a second. Only what the scenario's [ros2] names is made.
#include <chrono>
#include <optional>
#include <vector>

#include <Eigen/Geometry>

#include "config/scenario.hpp"
#include "daemon/loop_mailboxes.hpp"
#include "ipc/endpoint.hpp"
#include "ipc/ros2_diagnostics.hpp"
#include "ipc/ros2_samples.hpp"
#include "ipc/ros2_transforms.hpp"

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

class Ros2Outputs {
 public:
  /// Writes the once-only ones (the URDF, the gel's static transform) at once.
  Ros2Outputs(const ipc::Participant& participant, const config::Scenario& scenario);
  /// A control cycle's samples; send_command false: no joint command (another controller).
  void cycle(const CycleSamples& samples);
  /// The newest status, as it is published: /diagnostics once a second.
  void status(const ipc::Status& status, std::chrono::steady_clock::time_point now);

 private:
  std::optional<Ros2Commands> commands_;
  std::optional<Ros2Transforms> transforms_;
  std::optional<ipc::Writer<ipc::ros2::String>> robot_description_;
  std::optional<ipc::Writer<ipc::ros2::TFMessage>> static_transforms_;
  std::optional<ipc::Writer<ipc::ros2::DiagnosticArray>> diagnostics_;
  ipc::ros2::DiagnosticsSample diagnostics_sample_;
  std::chrono::steady_clock::time_point next_diagnostics_;
};

}  // namespace needlesteer::daemon
