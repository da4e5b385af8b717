#include "fem/inverse/embedded_path.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>

#include "fem/inverse/path_shape.hpp"
#include "fem/mesh/spatial_queries.hpp"
#include "fem/mesh/tet_mesh.hpp"

namespace needlesteer::fem {

MaterialPoint embed_point(const TetLocator& rest_locator, const Eigen::Vector3d& p_W) {
  // 1e-7: points on the boundary (the entry point) count as inside.
  const std::optional<TetLocation> location = rest_locator.locate(p_W, 1e-7);
  if (!location) {
    throw std::invalid_argument("the point lies outside the gel");
  }
  MaterialPoint point;
  point.tet = location->tet;
  point.barycentric = location->barycentric;
  return point;
}

MaterialPoint embed_point(const TetMesh& mesh, const Eigen::Matrix3Xd& rest_W,
                          const Eigen::Vector3d& p_W) {
  return embed_point(TetLocator(mesh, rest_W), p_W);
}

EmbeddedPath::EmbeddedPath(const TetMesh& mesh, const Eigen::Matrix3Xd& rest_W,
                           const std::vector<Eigen::Vector3d>& points_W)
    : mesh_(&mesh) {
  if (points_W.size() < 2) {
    throw std::invalid_argument("a path needs at least two points");
  }
  const TetLocator locator(mesh, rest_W);
  arc_m_.push_back(0.0);
  for (std::size_t i = 0; i < points_W.size(); ++i) {
    points_.push_back(embed_point(locator, points_W[i]));
    points_.back().id = static_cast<int>(i);
    if (i > 0) {
      arc_m_.push_back(arc_m_.back() + (points_W[i] - points_W[i - 1]).norm());
    }
  }
  curvature_m_ = vertex_curvatures_per_m(points_W);
}

double EmbeddedPath::max_rest_curvature_per_m(double c0, double c1) const {
  const double s0 = std::clamp(c0, 0.0, 1.0) * length_m();
  const double s1 = std::clamp(c1, 0.0, 1.0) * length_m();
  if (!(s0 <= s1)) {  // an empty window, or a NaN
    return 0.0;
  }
  // The vertices with s0 <= arc <= s1 (arc_m_ increases).
  const auto first = std::lower_bound(arc_m_.begin(), arc_m_.end(), s0) - arc_m_.begin();
  const auto last = std::upper_bound(arc_m_.begin(), arc_m_.end(), s1) - arc_m_.begin();
  return first < last ? *std::max_element(curvature_m_.begin() + first, curvature_m_.begin() + last)
                      : 0.0;
}

std::vector<Eigen::Vector3d> EmbeddedPath::vertices(const Eigen::Matrix3Xd& x_gel) const {
  std::vector<Eigen::Vector3d> v;
  v.reserve(points_.size());
  for (std::size_t i = 0; i < points_.size(); ++i) {
    v.push_back(vertex(i, x_gel));
  }
  return v;
}

EmbeddedPath::Segment EmbeddedPath::segment_at(double c) const {
  const double s = std::clamp(c, 0.0, 1.0) * length_m();
  const auto after = std::upper_bound(arc_m_.begin(), arc_m_.end(), s);
  const std::size_t j =
      std::min<std::size_t>(static_cast<std::size_t>(after - arc_m_.begin()), arc_m_.size() - 1);
  const std::size_t i = j - 1;
  return {i, std::clamp((s - arc_m_[i]) / (arc_m_[i + 1] - arc_m_[i]), 0.0, 1.0)};
}

PathPoint EmbeddedPath::at(double c, const Eigen::Matrix3Xd& x_gel) const {
  return at(c, [&](const MaterialPoint& p) { return anchor_position(*mesh_, x_gel, p); });
}

double EmbeddedPath::distance(const Eigen::Vector3d& p, const Eigen::Matrix3Xd& x_gel) const {
  const std::vector<Eigen::Vector3d> v = vertices(x_gel);
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i + 1 < v.size(); ++i) {
    best = std::min(best, distance_to_segment(p, v[i], v[i + 1]));
  }
  return best;
}

}  // namespace needlesteer::fem
