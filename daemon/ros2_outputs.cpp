#include "daemon/ros2_outputs.hpp"

#include <algorithm>
#include <numbers>
#include <stdexcept>
#include <string>

#include "config/robot_urdf.hpp"
#include "daemon/ros2_topic_names.hpp"
#include "fem/mesh/boundary.hpp"
#include "fem/mesh/feature_edges.hpp"
#include "ipc/stamp.hpp"

namespace needlesteer::daemon {

namespace {

// A writer of a ROS 2 topic the scenario names; none when it is off ("").
template <class Sample>
std::optional<ipc::Writer<Sample>> ros2_writer(const ipc::Participant& participant,
                                               const std::string& name,
                                               const config::Scenario& scenario,
                                               const ipc::TopicQos& qos) {
  if (name.empty()) {
    return std::nullopt;
  }
  return std::optional<ipc::Writer<Sample>>(
      std::in_place, participant, ipc::ros2::topic<Sample>(ros2_topic_name(name, scenario), qos));
}

void write_once(bool written, const char* what) {
  if (!written) {
    throw std::runtime_error(std::string("DDS: the ") + what + " could not be written");
  }
}

// The gel's outline at rest in G, as a line list: its surface's folds (a box's edges).
std::vector<Eigen::Vector3d> gel_outline_G_m(const fem::TetMesh& mesh) {
  constexpr double kMinFold_rad = 30.0 * std::numbers::pi / 180.0;
  std::vector<Eigen::Vector3d> points;
  for (const fem::Edge& edge :
       fem::feature_edges(fem::extract_boundary(mesh), mesh.rest_positions_G_m, kMinFold_rad)) {
    points.push_back(mesh.node(edge[0]));
    points.push_back(mesh.node(edge[1]));
  }
  return points;
}

ipc::ros2::SceneParts scene_parts(const config::Scenario& scenario, const fem::TetMesh& mesh) {
  ipc::ros2::SceneParts parts{.world_frame = scenario.ros2.frames.world,
                              .gel_frame = scenario.ros2.frames.gel,
                              .needle_diameter_m = 2.0 * scenario.needle.outer_radius_m,
                              .obstacles = {},
                              .gel_outline_G_m = gel_outline_G_m(mesh),
                              .max_needle_nodes = ControllerView::kMaxNeedleNodes,
                              .max_path_points = ControllerView::kMaxPathPoints};
  for (const config::Obstacle& obstacle : scenario.obstacles) {
    parts.obstacles.push_back({obstacle.center_G_m, obstacle.radius_m});
  }
  return parts;
}

}  // namespace

Ros2Commands::Ros2Commands(const ipc::Participant& participant, const config::Scenario& scenario)
    : samples_(scenario.ros2.joint_names, 1.0 / scenario.run.rate_Hz) {
  const std::string topic = ros2_command_topic_name(scenario);
  switch (scenario.ros2.command_interface) {
    case config::CommandInterface::forward_position:
      forward_position_.emplace(
          participant, ipc::ros2::topic<ipc::ros2::Float64MultiArray>(topic, ipc::ros2::kStream));
      break;
    case config::CommandInterface::joint_trajectory:
      joint_trajectory_.emplace(
          participant, ipc::ros2::topic<ipc::ros2::JointTrajectory>(topic, ipc::ros2::kStream));
      break;
    case config::CommandInterface::none:
      throw std::logic_error("Ros2Commands for command_interface \"none\"");
  }
}

void Ros2Commands::write(const ipc::JointCommand& command) {
  if (forward_position_) {
    forward_position_->write(samples_.forward_position(command));
  } else {
    joint_trajectory_->write(samples_.joint_trajectory(command));
  }
}

Ros2Transforms::Ros2Transforms(const ipc::Participant& participant,
                               const config::Scenario& scenario)
    : chain_(scenario.robot.chain),
      X_WR_(scenario.robot.X_WR),
      X_EB_(scenario.robot.X_EB),
      samples_(scenario.ros2.frames.world,
               {scenario.ros2.frames.needle_base, scenario.ros2.frames.needle_tip,
                scenario.ros2.frames.target}),
      X_WC_(3, Eigen::Isometry3d::Identity()),
      writer_(participant,
              ipc::ros2::topic<ipc::ros2::TFMessage>(
                  ros2_topic_name(scenario.ros2.topics.tf, scenario), ipc::ros2::kTf)) {}

// The needle's base where the command puts it; the tip and the target where the cycle's tip
// error has them (the tip with the base's orientation: the sample carries no tip axis).
void Ros2Transforms::write(const CycleSamples& samples) {
  const Eigen::Map<const robot::JointVector> q_rad(samples.command.position_rad);
  const Eigen::Isometry3d X_WB = X_WR_ * chain_.flange_pose(q_rad) * X_EB_;
  X_WC_[0] = X_WB;
  X_WC_[1].linear() = X_WB.linear();
  X_WC_[1].translation() = Eigen::Map<const Eigen::Vector3d>(samples.tip.tip_w_m);
  X_WC_[2].translation() = Eigen::Map<const Eigen::Vector3d>(samples.tip.target_w_m);
  writer_.write(samples_.of(X_WC_, samples.command.stamp));
}

Ros2View::Ros2View(const ipc::Participant& participant, const config::Scenario& scenario,
                   const fem::TetMesh& gel_mesh)
    : scene_(scene_parts(scenario, gel_mesh)),
      markers_(ros2_writer<ipc::ros2::MarkerArray>(participant, scenario.ros2.topics.markers,
                                                   scenario, ipc::ros2::kStream)),
      path_(ros2_writer<ipc::ros2::Path>(participant, scenario.ros2.topics.path, scenario,
                                         ipc::ros2::kStream)),
      static_transforms_(ros2_writer<ipc::ros2::TFMessage>(
          participant, scenario.ros2.topics.tf_static, scenario, ipc::ros2::kLatched)),
      gel_(scenario.ros2.frames.world, {scenario.ros2.frames.gel}),
      X_WG_(scenario.gel.X_WG) {
  if (static_transforms_) {
    write_gel_pose(Eigen::Isometry3d::Identity(), ipc::wall_stamp());
  }
}

void Ros2View::write_gel_pose(const Eigen::Isometry3d& X_WM, const ipc::Time& stamp) {
  write_once(static_transforms_->write(gel_.of({X_WM * X_WG_}, stamp)), "gel's static transform");
  X_WM_sent_ = X_WM;
}

void Ros2View::write(const ControllerView& view) {
  const ipc::ros2::SceneNow now{
      .stamp = view.stamp,
      .p_WNeedle = {view.p_WNeedle.data(), static_cast<std::size_t>(view.needle_node_count)},
      .p_WPath = {view.p_WPath.data(), static_cast<std::size_t>(view.path_point_count)},
      .p_WTarget = view.p_WTarget};
  if (markers_) {
    markers_->write(scene_.markers(now));
  }
  if (path_) {
    path_->write(scene_.path(now));
  }
  // The markers registered the gel elsewhere (InsertionData::X_MW): its frame moves with it.
  if (static_transforms_ && !view.X_WM.isApprox(X_WM_sent_, 1e-12)) {
    write_gel_pose(view.X_WM, view.stamp);
  }
}

Ros2Outputs::Ros2Outputs(const ipc::Participant& participant, const config::Scenario& scenario,
                         const fem::TetMesh& gel_mesh)
    : robot_description_(ros2_writer<ipc::ros2::String>(
          participant, scenario.ros2.topics.robot_description, scenario, ipc::ros2::kLatched)),
      diagnostics_(ros2_writer<ipc::ros2::DiagnosticArray>(
          participant, scenario.ros2.topics.diagnostics, scenario, ipc::ros2::kStream)),
      diagnostics_sample_(scenario.daemon.robot_namespace.empty()
                              ? "needlesteer"
                              : scenario.daemon.robot_namespace) {
  const config::Ros2Config& ros2 = scenario.ros2;
  if (ros2.command_interface != config::CommandInterface::none) {
    commands_.emplace(participant, scenario);
  }
  if (!ros2.topics.tf.empty()) {
    transforms_.emplace(participant, scenario);
  }
  if (robot_description_) {
    std::string urdf = config::robot_urdf(scenario);
    write_once(robot_description_->write(ipc::ros2::String{urdf.data()}), "robot description");
  }
  view_.emplace(participant, scenario, gel_mesh);
}

void Ros2Outputs::cycle(const CycleSamples& samples) {
  if (commands_ && samples.send_command) {
    commands_->write(samples.command);
  }
  if (transforms_) {
    transforms_->write(samples);
  }
}

void Ros2Outputs::view(const ControllerView& view) { view_->write(view); }

void Ros2Outputs::status(const ipc::Status& status, std::chrono::steady_clock::time_point now) {
  if (!diagnostics_ || now < next_diagnostics_) {
    return;
  }
  diagnostics_->write(diagnostics_sample_.of(status, ipc::wall_stamp()));
  next_diagnostics_ = std::max(next_diagnostics_ + std::chrono::seconds(1), now);
}

}  // namespace needlesteer::daemon
