#pragma once
// How hard a path is to follow, from its polyline at rest: the curvature at each vertex and the
// total turning. A needle bends along a path without yielding only while the path's curvature
// stays below sigma_y / (E r) (the needle's yield curvature, pursuit_weight in objective.hpp).
#include <vector>

#include <Eigen/Core>

namespace needlesteer::fem {

/// The curvature at each vertex (1/m; 0 at both ends): the turning angle there over the mean
/// length of its two segments.
std::vector<double> vertex_curvatures_per_m(const std::vector<Eigen::Vector3d>& points);

struct PathShape {
  double max_curvature_per_m = 0.0;  ///< the largest vertex curvature
  double turning_rad = 0.0;          ///< the turning angles of all vertices, summed
};

PathShape path_shape(const std::vector<Eigen::Vector3d>& points);

}  // namespace needlesteer::fem
