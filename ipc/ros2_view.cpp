#include "ipc/ros2_view.hpp"

#include <algorithm>
#include <utility>

namespace needlesteer::ipc::ros2 {

namespace {

using Point = geometry_msgs_msg_dds__Point_;
using Color = std_msgs_msg_dds__ColorRGBA_;

// Colours as RViz shows them over its dark grey background.
constexpr Color kNeedleColor{0.85F, 0.85F, 0.9F, 1.0F};
constexpr Color kPathColor{0.2F, 0.9F, 0.3F, 1.0F};
constexpr Color kTargetColor{1.0F, 0.2F, 0.2F, 1.0F};
constexpr Color kObstacleColor{1.0F, 0.6F, 0.1F, 0.6F};
constexpr Color kGelColor{0.4F, 0.7F, 1.0F, 1.0F};
constexpr double kPathWidth_m = 0.0005;
constexpr double kOutlineWidth_m = 0.0003;
constexpr double kTargetDiameter_m = 0.002;

Point point(const Eigen::Vector3d& p) { return {p.x(), p.y(), p.z()}; }

// The sequence's first n elements of `storage` (ours, not Cyclone's to free).
template <class Sequence, class Element>
void point_at(Sequence& sequence, std::vector<Element>& storage, std::size_t n) {
  sequence._buffer = storage.data();
  sequence._length = static_cast<std::uint32_t>(std::min(n, storage.size()));
  sequence._maximum = sequence._length;
  sequence._release = false;
}

// The first of `points` (no more than `to` holds) into `to`: how many.
std::size_t fill(std::span<const Eigen::Vector3d> points, std::vector<Point>& to) {
  const std::size_t n = std::min(points.size(), to.size());
  std::transform(points.begin(), points.begin() + static_cast<std::ptrdiff_t>(n), to.begin(),
                 point);
  return n;
}

// The unit quaternion that turns x onto `direction` (the identity for a zero one).
geometry_msgs_msg_dds__Quaternion_ heading(const Eigen::Vector3d& direction) {
  const Eigen::Quaterniond q =
      direction.squaredNorm() > 0.0
          ? Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitX(), direction)
          : Eigen::Quaterniond::Identity();
  return {q.x(), q.y(), q.z(), q.w()};
}

}  // namespace

SceneMarkers::SceneMarkers(SceneParts parts)
    : parts_(std::move(parts)),
      needle_points_(parts_.max_needle_nodes),
      path_points_(parts_.max_path_points),
      outline_points_(parts_.gel_outline_G_m.size()),
      markers_(4 + parts_.obstacles.size()),
      path_poses_(parts_.max_path_points) {
  std::transform(parts_.gel_outline_G_m.begin(), parts_.gel_outline_G_m.end(),
                 outline_points_.begin(), point);
  constexpr std::int32_t kLineStrip = visualization_msgs_msg_dds__Marker_Constants_LINE_STRIP_;
  constexpr std::int32_t kSphere = visualization_msgs_msg_dds__Marker_Constants_SPHERE_;
  Marker& needle = marker(0, namespaces_[0], 0, kLineStrip, parts_.world_frame);
  needle.scale_.x_ = parts_.needle_diameter_m;
  needle.color_ = kNeedleColor;
  Marker& path = marker(1, namespaces_[1], 0, kLineStrip, parts_.world_frame);
  path.scale_.x_ = kPathWidth_m;
  path.color_ = kPathColor;
  Marker& target = marker(2, namespaces_[2], 0, kSphere, parts_.world_frame);
  target.scale_ = {kTargetDiameter_m, kTargetDiameter_m, kTargetDiameter_m};
  target.color_ = kTargetColor;
  Marker& gel = marker(3, namespaces_[4], 0,
                       visualization_msgs_msg_dds__Marker_Constants_LINE_LIST_, parts_.gel_frame);
  gel.scale_.x_ = kOutlineWidth_m;
  gel.color_ = kGelColor;
  point_at(gel.points_, outline_points_, outline_points_.size());
  for (std::size_t i = 0; i < parts_.obstacles.size(); ++i) {
    const Sphere& sphere = parts_.obstacles[i];
    Marker& obstacle =
        marker(4 + i, namespaces_[3], static_cast<std::int32_t>(i), kSphere, parts_.gel_frame);
    const double d = 2.0 * sphere.radius_m;
    obstacle.scale_ = {d, d, d};
    obstacle.color_ = kObstacleColor;
    obstacle.pose_.position_ = point(sphere.center_G_m);
  }
  array_.markers_ = {static_cast<std::uint32_t>(markers_.size()),
                     static_cast<std::uint32_t>(markers_.size()), markers_.data(), false};
  path_.header_.frame_id_ = parts_.world_frame.data();
  for (geometry_msgs_msg_dds__PoseStamped_& pose : path_poses_) {
    pose.header_.frame_id_ = parts_.world_frame.data();
  }
}

// Marker `index` of the array, an ADD that lasts until replaced; every string it has but its
// namespace and frame empty (Cyclone writes none from a null pointer).
Marker& SceneMarkers::marker(std::size_t index, std::string& ns, std::int32_t id, std::int32_t type,
                             std::string& frame) {
  Marker& m = markers_[index];
  m.header_.frame_id_ = frame.data();
  m.ns_ = ns.data();
  m.id_ = id;
  m.type_ = type;
  m.action_ = visualization_msgs_msg_dds__Marker_Constants_ADD_;
  m.pose_.orientation_.w_ = 1.0;
  char* empty = empty_.data();
  m.texture_resource_ = empty;
  m.texture_.format_ = empty;
  m.texture_.header_.frame_id_ = empty;
  m.text_ = empty;
  m.mesh_resource_ = empty;
  m.mesh_file_.filename_ = empty;
  return m;
}

void SceneMarkers::stamp_all(const Time& stamp) {
  for (Marker& m : markers_) {
    m.header_.stamp_ = stamp;
  }
}

const MarkerArray& SceneMarkers::markers(const SceneNow& now) {
  stamp_all(now.stamp);
  point_at(markers_[0].points_, needle_points_, fill(now.p_WNeedle, needle_points_));
  point_at(markers_[1].points_, path_points_, fill(now.p_WPath, path_points_));
  markers_[2].pose_.position_ = point(now.p_WTarget);
  return array_;
}

const Path& SceneMarkers::path(const SceneNow& now) {
  path_.header_.stamp_ = now.stamp;
  const std::size_t n = std::min(now.p_WPath.size(), path_poses_.size());
  for (std::size_t i = 0; i < n; ++i) {
    geometry_msgs_msg_dds__PoseStamped_& pose = path_poses_[i];
    pose.header_.stamp_ = now.stamp;
    pose.pose_.position_ = point(now.p_WPath[i]);
    // Along the segment that starts at the pose; the last pose along the one that ends there.
    const std::size_t from = (i + 1 < n || i == 0) ? i : i - 1;
    const std::size_t to = std::min(from + 1, n - 1);
    pose.pose_.orientation_ = heading(now.p_WPath[to] - now.p_WPath[from]);
  }
  point_at(path_.poses_, path_poses_, n);
  return path_;
}

}  // namespace needlesteer::ipc::ros2
