#pragma once
// The standard ROS 2 messages as needlesteer's own samples and back (docs/DAEMON.md "From ROS 2"):
// what a ROS 2 cell sends in (a joint_state_broadcaster's JointState, a tracker's PoseStamped and
// PoseArray) becomes the native sample the same checks then judge (ipc/sample_checks.hpp); the
// joint command goes out as a ros2_controllers controller takes it. Functions of the sample's
// bytes: a refused one says why in `reason`, as the native checks do.
#include <array>
#include <cstdint>
#include <string>

#include <Eigen/Geometry>

#include "fem/sim/fault_text.hpp"
#include "ipc/ros2_topics.hpp"
#include "ipc/topics.hpp"
#include "robot/joint_vector.hpp"

namespace needlesteer::ipc::ros2 {

/// The robot's six joints' names, in the robot's order (the scenario's ros2.joint_names).
using JointNames = std::array<std::string, robot::kJointCount>;

/// Our six joints picked out by name, in any order, other joints ignored: refused when one of ours
/// is missing or named twice, or when name and position (and velocity or effort, unless empty)
/// differ in length. The positions are not judged here (accept_joint_state judges them).
bool joint_state_from(const JointState& sample, const JointNames& names, ipc::JointState& out,
                      fem::FaultText& reason);

/// The frames a measurement may be stamped with (its header.frame_id), and where they are.
struct Frames {
  std::string world;  ///< W
  std::string gel;    ///< G, the gel as registered
  Eigen::Isometry3d X_WG = Eigen::Isometry3d::Identity();
};

/// A tip tracker's pose: the tip's position, and the needle's axis (from the base to the tip) as
/// the pose's z axis, in W. Refused for a frame id that is neither of `frames` or an orientation
/// that is not a unit quaternion (within kUnitTolerance). `topic` names it in the reason.
bool tip_measurement_from(const PoseStamped& sample, const Frames& frames, const char* topic,
                          std::uint32_t sequence_number, ipc::TipMeasurement& out,
                          fem::FaultText& reason);
/// The gel markers' positions (in gel.markers_m's order; the orientations are not used), in W.
/// Refused for an unknown frame id or more than kMaxMarkers poses.
bool marker_measurement_from(const PoseArray& sample, const Frames& frames, const char* topic,
                             std::uint32_t sequence_number, ipc::MarkerMeasurement& out,
                             fem::FaultText& reason);

/// A path's positions as a new trajectory's waypoints in the gel frame G at rest (a nav_msgs/Path
/// on needlesteer/planned_path; the orientations are not used). Refused for a frame id that is
/// neither of `frames`, fewer than 2 or more than kMaxTrajectoryPoints poses, or a position that
/// is not finite; the loader then judges the path as it does the native trajectory's.
bool trajectory_from(const Path& sample, const Frames& frames, const char* topic,
                     std::uint32_t sequence_number, ipc::Trajectory& out, fem::FaultText& reason);

/// The joint command as a ros2_controllers controller takes it. The samples point into this
/// object's own storage: made once, filled each cycle without allocating, valid until the next
/// fill.
class CommandSamples {
 public:
  /// period_s: the control period, the trajectory point's time from start.
  CommandSamples(JointNames names, double period_s);
  CommandSamples(const CommandSamples&) = delete;  // the samples point into the object
  CommandSamples& operator=(const CommandSamples&) = delete;

  /// A forward_position_controller's: the six positions, in the joint names' order.
  const Float64MultiArray& forward_position(const ipc::JointCommand& command);
  /// A joint_trajectory_controller's: one point, the positions and velocities, reached a period
  /// from now (stamp zero: "start at once", whatever the cell's clock).
  const JointTrajectory& joint_trajectory(const ipc::JointCommand& command);

 private:
  std::array<double, robot::kJointCount> positions_rad_{};
  std::array<double, robot::kJointCount> velocities_rad_s_{};
  JointNames names_text_;
  std::array<char*, robot::kJointCount> names_{};
  std::array<char, 1> empty_{};  ///< the header's frame id
  Float64MultiArray forward_position_{};
  JointTrajectoryPoint point_{};
  JointTrajectory trajectory_{};
};

}  // namespace needlesteer::ipc::ros2
