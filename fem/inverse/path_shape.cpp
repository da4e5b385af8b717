#include "fem/inverse/path_shape.hpp"

#include <algorithm>

#include "fem/inverse/objective.hpp"

namespace needlesteer::fem {

namespace {

// The turning angle at vertex i (0 < i < last) and the mean length of its two segments.
std::pair<double, double> turning_at(const std::vector<Eigen::Vector3d>& points, std::size_t i) {
  const Eigen::Vector3d before = points[i] - points[i - 1];
  const Eigen::Vector3d after = points[i + 1] - points[i];
  return {angle_between(before, after), 0.5 * (before.norm() + after.norm())};
}

}  // namespace

std::vector<double> vertex_curvatures_per_m(const std::vector<Eigen::Vector3d>& points) {
  std::vector<double> curvature(points.size(), 0.0);
  for (std::size_t i = 1; i + 1 < points.size(); ++i) {
    const auto [angle_rad, length_m] = turning_at(points, i);
    curvature[i] = angle_rad / length_m;
  }
  return curvature;
}

PathShape path_shape(const std::vector<Eigen::Vector3d>& points) {
  PathShape shape;
  for (std::size_t i = 1; i + 1 < points.size(); ++i) {
    const auto [angle_rad, length_m] = turning_at(points, i);
    shape.max_curvature_per_m = std::max(shape.max_curvature_per_m, angle_rad / length_m);
    shape.turning_rad += angle_rad;
  }
  return shape;
}

}  // namespace needlesteer::fem
