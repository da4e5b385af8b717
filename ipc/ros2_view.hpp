#pragma once
// The controller's view as RViz draws it (docs/DAEMON.md "From ROS 2"): a MarkerArray of the
// needle (a line strip through the model's nodes), the path as the gel carries it (a line strip),
// the target (a sphere), the obstacles (spheres) and the gel's outline (a line list), and the
// path as a nav_msgs/Path. Made once with the scene's fixed parts, filled without allocating
// (the capacities are given), valid until the next fill.
#include <array>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "ipc/ros2_topics.hpp"

namespace needlesteer::ipc::ros2 {

/// A sphere of the scene (an obstacle), in the gel frame.
struct Sphere {
  Eigen::Vector3d center_G_m = Eigen::Vector3d::Zero();
  double radius_m = 0.0;
};

/// What does not change while the daemon runs, and how much the rest may hold.
struct SceneParts {
  std::string world_frame;
  std::string gel_frame;
  double needle_diameter_m = 0.0;
  std::vector<Sphere> obstacles;
  std::vector<Eigen::Vector3d> gel_outline_G_m;  ///< a line list: pairs of points, in G
  std::size_t max_needle_nodes = 0;
  std::size_t max_path_points = 0;
};

/// The view's moving parts, in the world frame.
struct SceneNow {
  Time stamp{};
  std::span<const Eigen::Vector3d> p_WNeedle;  ///< base to tip
  std::span<const Eigen::Vector3d> p_WPath;    ///< start to end
  Eigen::Vector3d p_WTarget = Eigen::Vector3d::Zero();
};

/// The marker namespaces, in the array's order (each marker id 0, the obstacles' 0 to n - 1).
inline constexpr const char* kNeedleMarkers = "needle";
inline constexpr const char* kPathMarkers = "path";
inline constexpr const char* kTargetMarkers = "target";
inline constexpr const char* kObstacleMarkers = "obstacles";
inline constexpr const char* kGelMarkers = "gel";

class SceneMarkers {
 public:
  explicit SceneMarkers(SceneParts parts);
  SceneMarkers(const SceneMarkers&) = delete;  // the samples point into the object
  SceneMarkers& operator=(const SceneMarkers&) = delete;

  /// The markers now (more needle nodes or path points than the capacities: the first ones).
  const MarkerArray& markers(const SceneNow& now);
  /// The path now, each pose's x axis along the path (RViz's arrows), in the world frame.
  const Path& path(const SceneNow& now);

 private:
  Marker& marker(std::size_t index, std::string& ns, std::int32_t id, std::int32_t type,
                 std::string& frame);
  void stamp_all(const Time& stamp);

  SceneParts parts_;
  std::array<std::string, 5> namespaces_{kNeedleMarkers, kPathMarkers, kTargetMarkers,
                                         kObstacleMarkers, kGelMarkers};
  std::vector<geometry_msgs_msg_dds__Point_> needle_points_;
  std::vector<geometry_msgs_msg_dds__Point_> path_points_;
  std::vector<geometry_msgs_msg_dds__Point_> outline_points_;
  std::vector<Marker> markers_;
  MarkerArray array_{};
  std::vector<geometry_msgs_msg_dds__PoseStamped_> path_poses_;
  Path path_{};
  std::array<char, 1> empty_{};  ///< the markers' unused strings
};

}  // namespace needlesteer::ipc::ros2
