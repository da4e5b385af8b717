#pragma once
// The edges of a mesh's boundary surface where it folds (a box's twelve edges, an organ's
// creases): what draws a gel's outline without its surface's triangles (docs/DAEMON.md
// "From ROS 2": the live view's gel).
#include <array>
#include <vector>

#include <Eigen/Core>

#include "fem/mesh/boundary.hpp"

namespace needlesteer::fem {

using Edge = std::array<NodeIndex, 2>;

/// The surface's edges whose two triangles' normals (at positions x) differ by more than
/// `min_fold_rad`, and those with one triangle or more than two (an open or a non-manifold
/// surface), each once, its smaller node first, in node order.
std::vector<Edge> feature_edges(const BoundarySurface& surface, const Eigen::Matrix3Xd& x,
                                double min_fold_rad);

}  // namespace needlesteer::fem
