#include "config/scenario_geometry.hpp"

#include <algorithm>
#include <limits>

namespace needlesteer::config {

bool box_contains(const Eigen::Vector3d& size_G_m, const Eigen::Vector3d& p_G_m) {
  return (p_G_m.array() >= -kGeometryTolerance_m).all() &&
         (p_G_m.array() <= size_G_m.array() + kGeometryTolerance_m).all();
}

Eigen::Vector3d first_tangent_G(const TrajectoryConfig& trajectory) {
  return (trajectory.path_G_m[1] - trajectory.path_G_m[0]).normalized();
}

Eigen::Vector3d entry_point_G(const GelConfig& gel, const TrajectoryConfig& trajectory) {
  const Eigen::Vector3d& first = trajectory.points_G_m.front();
  if (!gel.is_box()) {
    return first;
  }
  // Walk back along -u until the first box face: the smallest positive distance over the axes.
  const Eigen::Vector3d back = -first_tangent_G(trajectory);
  double distance = std::numeric_limits<double>::infinity();
  for (int axis = 0; axis < 3; ++axis) {
    if (back[axis] > 0.0) {
      distance = std::min(distance, (gel.size_m[axis] - first[axis]) / back[axis]);
    } else if (back[axis] < 0.0) {
      distance = std::min(distance, -first[axis] / back[axis]);
    }
  }
  return first + std::max(distance, 0.0) * back;
}

double path_clearance(const Eigen::Vector3d& p_G, const TrajectoryConfig& trajectory) {
  double clearance = std::numeric_limits<double>::infinity();
  const std::vector<Eigen::Vector3d>& points = trajectory.path_G_m;
  for (std::size_t i = 1; i < points.size(); ++i) {
    clearance = std::min(clearance, distance_to_segment(p_G, points[i - 1], points[i]));
  }
  return clearance;
}

}  // namespace needlesteer::config
