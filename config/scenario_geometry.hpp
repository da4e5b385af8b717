#pragma once
// Geometry of a scenario before any mesh exists: the gel box, the path and its entry point.
#include <Eigen/Core>

#include "config/scenario.hpp"
#include "fem/mesh/spatial_queries.hpp"

namespace needlesteer::config {

/// Points closer than this to the box count as on it (rounding in hand-written coordinates).
inline constexpr double kGeometryTolerance_m = 1e-9;

/// True when p_G lies in the closed box [0, size_G].
bool box_contains(const Eigen::Vector3d& size_G_m, const Eigen::Vector3d& p_G_m);

using fem::distance_to_segment;  // fem/mesh/spatial_queries.hpp

/// Unit direction of the path's first segment, in G.
Eigen::Vector3d first_tangent_G(const TrajectoryConfig& trajectory);

/// Where the path enters the gel, in G: the first point pushed back along the first tangent to
/// the box surface. For a mesh gel the first point itself (it must lie on the mesh surface).
Eigen::Vector3d entry_point_G(const GelConfig& gel, const TrajectoryConfig& trajectory);

/// Distance from p_G to the path's polyline at rest (trajectory.path_G_m), in G.
double path_clearance(const Eigen::Vector3d& p_G, const TrajectoryConfig& trajectory);

}  // namespace needlesteer::config
