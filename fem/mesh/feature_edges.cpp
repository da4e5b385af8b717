#include "fem/mesh/feature_edges.hpp"

#include <algorithm>
#include <cmath>
#include <map>

namespace needlesteer::fem {

namespace {

Eigen::Vector3d unit_normal(const Triangle& t, const Eigen::Matrix3Xd& x) {
  return (x.col(t[1]) - x.col(t[0])).cross(x.col(t[2]) - x.col(t[0])).normalized();
}

}  // namespace

std::vector<Edge> feature_edges(const BoundarySurface& surface, const Eigen::Matrix3Xd& x,
                                double min_fold_rad) {
  std::map<Edge, std::vector<std::size_t>> triangles_of;  // ordered: the result in node order
  for (std::size_t k = 0; k < surface.triangles.size(); ++k) {
    const Triangle& t = surface.triangles[k];
    for (std::size_t i = 0; i < 3; ++i) {
      const NodeIndex a = t[i];
      const NodeIndex b = t[(i + 1) % 3];
      triangles_of[{std::min(a, b), std::max(a, b)}].push_back(k);
    }
  }
  const double min_cos = std::cos(min_fold_rad);
  std::vector<Edge> edges;
  for (const auto& [edge, triangles] : triangles_of) {
    const bool manifold = triangles.size() == 2;
    if (!manifold || unit_normal(surface.triangles[triangles[0]], x)
                             .dot(unit_normal(surface.triangles[triangles[1]], x)) < min_cos) {
      edges.push_back(edge);
    }
  }
  return edges;
}

}  // namespace needlesteer::fem
