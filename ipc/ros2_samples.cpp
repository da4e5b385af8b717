#include "ipc/ros2_samples.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "ipc/sample_checks.hpp"

namespace needlesteer::ipc::ros2 {

namespace {

const char* text_of(const char* text) { return text == nullptr ? "" : text; }

// A sequence's length agrees with the names': equal, or empty when `may_be_empty` (a
// JointState's velocity and effort).
bool length_agrees(std::uint32_t length, std::uint32_t names, bool may_be_empty) {
  return length == names || (may_be_empty && length == 0);
}

bool lengths_agree(const JointState& sample, fem::FaultText& reason) {
  const std::uint32_t names = sample.name_._length;
  if (length_agrees(sample.position_._length, names, false) &&
      length_agrees(sample.velocity_._length, names, true) &&
      length_agrees(sample.effort_._length, names, true)) {
    return true;
  }
  reason.format(
      "joint_states refused: %u names, %u positions, %u velocities, %u efforts; allowed as many "
      "positions as names, and as many velocities and efforts or none",
      names, sample.position_._length, sample.velocity_._length, sample.effort_._length);
  return false;
}

// The index in the sample of the joint named `name`, or -1 (with the reason) when it is not
// there exactly once.
int index_of(const JointState& sample, const std::string& name, fem::FaultText& reason) {
  int found = -1;
  for (std::uint32_t k = 0; k < sample.name_._length; ++k) {
    if (name != text_of(sample.name_._buffer[k])) {
      continue;
    }
    if (found >= 0) {
      reason.format("joint_states refused: joint '%s' is named twice (names %d and %u)",
                    name.c_str(), found + 1, k + 1);
      return -1;
    }
    found = static_cast<int>(k);
  }
  if (found < 0) {
    reason.format("joint_states refused: no joint '%s' among its %u names (ros2.joint_names)",
                  name.c_str(), sample.name_._length);
  }
  return found;
}

// The transform from the sample's frame to W, or null (with the reason) for a frame not known.
const Eigen::Isometry3d* to_world(const char* frame_id, const Frames& frames, const char* topic,
                                  std::uint32_t sequence_number, fem::FaultText& reason) {
  static const Eigen::Isometry3d kIdentity = Eigen::Isometry3d::Identity();
  const std::string frame = text_of(frame_id);
  if (frame == frames.world) {
    return &kIdentity;
  }
  if (frame == frames.gel) {
    return &frames.X_WG;
  }
  reason.format("%s %u refused: frame_id '%.64s', allowed '%s' (the world) or '%s' (the gel)",
                topic, sequence_number, frame.c_str(), frames.world.c_str(), frames.gel.c_str());
  return nullptr;
}

Eigen::Vector3d point_of(const geometry_msgs_msg_dds__Point_& p) { return {p.x_, p.y_, p.z_}; }

// A measurement begun from the header: its frame's pose in W (null, with the reason, for a frame
// not known), `out` cleared and stamped.
template <class Measurement>
const Eigen::Isometry3d* begin_measurement(const std_msgs_msg_dds__Header_& header,
                                           const Frames& frames, const char* topic,
                                           std::uint32_t sequence_number, Measurement& out,
                                           fem::FaultText& reason) {
  const Eigen::Isometry3d* X_WF =
      to_world(header.frame_id_, frames, topic, sequence_number, reason);
  out = Measurement{};
  out.stamp = header.stamp_;
  out.sequence_number = sequence_number;
  return X_WF;
}

}  // namespace

bool joint_state_from(const JointState& sample, const JointNames& names, ipc::JointState& out,
                      fem::FaultText& reason) {
  if (!lengths_agree(sample, reason)) {
    return false;
  }
  out = ipc::JointState{};
  out.stamp = sample.header_.stamp_;
  for (int i = 0; i < robot::kJointCount; ++i) {
    const int k = index_of(sample, names[static_cast<std::size_t>(i)], reason);
    if (k < 0) {
      return false;
    }
    out.position_rad[i] = sample.position_._buffer[k];
  }
  return true;
}

bool tip_measurement_from(const PoseStamped& sample, const Frames& frames, const char* topic,
                          std::uint32_t sequence_number, ipc::TipMeasurement& out,
                          fem::FaultText& reason) {
  const Eigen::Isometry3d* X_WF =
      begin_measurement(sample.header_, frames, topic, sequence_number, out, reason);
  if (X_WF == nullptr) {
    return false;
  }
  const geometry_msgs_msg_dds__Quaternion_& q = sample.pose_.orientation_;
  const Eigen::Quaterniond q_FTip(q.w_, q.x_, q.y_, q.z_);
  const double norm = q_FTip.norm();
  if (!(std::abs(norm - 1.0) <= kUnitTolerance)) {  // a NaN too
    reason.format(
        "%s %u refused: orientation = [%g, %g, %g, %g] (x, y, z, w), norm %g, allowed a unit "
        "quaternion (within %g)",
        topic, sequence_number, q.x_, q.y_, q.z_, q.w_, norm, kUnitTolerance);
    return false;
  }
  Eigen::Map<Eigen::Vector3d>(out.position_w_m) = *X_WF * point_of(sample.pose_.position_);
  Eigen::Map<Eigen::Vector3d>(out.direction_w) =
      X_WF->linear() * (q_FTip.normalized() * Eigen::Vector3d::UnitZ());
  return true;
}

bool marker_measurement_from(const PoseArray& sample, const Frames& frames, const char* topic,
                             std::uint32_t sequence_number, ipc::MarkerMeasurement& out,
                             fem::FaultText& reason) {
  const Eigen::Isometry3d* X_WF =
      begin_measurement(sample.header_, frames, topic, sequence_number, out, reason);
  if (X_WF == nullptr) {
    return false;
  }
  if (sample.poses_._length > static_cast<std::uint32_t>(kMaxMarkers)) {
    reason.format("%s %u refused: %u poses, allowed at most %d markers", topic, sequence_number,
                  sample.poses_._length, kMaxMarkers);
    return false;
  }
  out.count = sample.poses_._length;
  for (std::uint32_t i = 0; i < out.count; ++i) {
    Eigen::Map<Eigen::Vector3d>(&out.positions_w_m[3 * i]) =
        *X_WF * point_of(sample.poses_._buffer[i].position_);
  }
  return true;
}

bool trajectory_from(const Path& sample, const Frames& frames, const char* topic,
                     std::uint32_t sequence_number, ipc::Trajectory& out, fem::FaultText& reason) {
  const Eigen::Isometry3d* X_WF =
      begin_measurement(sample.header_, frames, topic, sequence_number, out, reason);
  if (X_WF == nullptr) {
    return false;
  }
  const std::uint32_t count = sample.poses_._length;
  if (count < 2 || count > static_cast<std::uint32_t>(kMaxTrajectoryPoints)) {
    reason.format("%s %u refused: %u poses, allowed 2 to %d", topic, sequence_number, count,
                  kMaxTrajectoryPoints);
    return false;
  }
  const Eigen::Isometry3d X_GF = frames.X_WG.inverse() * *X_WF;
  out.point_count = count;
  for (std::uint32_t i = 0; i < count; ++i) {
    const Eigen::Vector3d p_F = point_of(sample.poses_._buffer[i].pose_.position_);
    if (!p_F.allFinite()) {
      reason.format("%s %u refused: pose %u's position = [%g, %g, %g], allowed finite numbers",
                    topic, sequence_number, i + 1, p_F.x(), p_F.y(), p_F.z());
      return false;
    }
    Eigen::Map<Eigen::Vector3d>(&out.points_g_m[3 * i]) = X_GF * p_F;
  }
  return true;
}

namespace {

template <class Sequence, class Element>
void point_at(Sequence& sequence, Element* storage, std::uint32_t length) {
  sequence._buffer = storage;
  sequence._length = length;
  sequence._maximum = length;
  sequence._release = false;  // ours, not Cyclone's to free
}

}  // namespace

CommandSamples::CommandSamples(JointNames names, double period_s) : names_text_(std::move(names)) {
  for (std::size_t i = 0; i < names_text_.size(); ++i) {
    names_[i] = names_text_[i].data();
  }
  point_at(forward_position_.data_, positions_rad_.data(), robot::kJointCount);
  point_at(point_.positions_, positions_rad_.data(), robot::kJointCount);
  point_at(point_.velocities_, velocities_rad_s_.data(), robot::kJointCount);
  const double whole_s = std::floor(period_s);
  point_.time_from_start_.sec_ = static_cast<std::int32_t>(whole_s);
  point_.time_from_start_.nanosec_ =
      static_cast<std::uint32_t>(std::lround((period_s - whole_s) * 1e9));
  trajectory_.header_.frame_id_ = empty_.data();
  point_at(trajectory_.joint_names_, names_.data(), robot::kJointCount);
  point_at(trajectory_.points_, &point_, 1);
}

const Float64MultiArray& CommandSamples::forward_position(const ipc::JointCommand& command) {
  std::copy_n(command.position_rad, robot::kJointCount, positions_rad_.begin());
  return forward_position_;
}

const JointTrajectory& CommandSamples::joint_trajectory(const ipc::JointCommand& command) {
  std::copy_n(command.position_rad, robot::kJointCount, positions_rad_.begin());
  std::copy_n(command.velocity_rad_s, robot::kJointCount, velocities_rad_s_.begin());
  return trajectory_;
}

}  // namespace needlesteer::ipc::ros2
