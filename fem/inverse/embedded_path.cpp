#include "fem/inverse/embedded_path.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>

#include "fem/mesh/spatial_queries.hpp"
#include "fem/mesh/tet_mesh.hpp"

namespace needlesteer::fem {

MaterialPoint embed_point(const TetMesh& mesh, const Eigen::Matrix3Xd& rest_W,
                          const Eigen::Vector3d& p_W) {
  const std::optional<TetLocation> location = TetLocator(mesh, rest_W).locate(p_W, 1e-7);
  if (!location) {
    throw std::invalid_argument("the point lies outside the gel");
  }
  MaterialPoint point;
  point.tet = location->tet;
  point.barycentric = location->barycentric;
  return point;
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
    const std::optional<TetLocation> location = locator.locate(points_W[i], 1e-7);
    if (!location) {
      throw std::invalid_argument("path point " + std::to_string(i) + " lies outside the gel");
    }
    points_.push_back({static_cast<int>(i), location->tet, location->barycentric});
    if (i > 0) {
      arc_m_.push_back(arc_m_.back() + (points_W[i] - points_W[i - 1]).norm());
    }
  }
}

std::vector<Eigen::Vector3d> EmbeddedPath::vertices(const Eigen::Matrix3Xd& x_gel) const {
  std::vector<Eigen::Vector3d> v;
  v.reserve(points_.size());
  for (const MaterialPoint& point : points_) {
    v.push_back(anchor_position(*mesh_, x_gel, point));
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
    const Eigen::Vector3d ab = v[i + 1] - v[i];
    const double u = std::clamp((p - v[i]).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
    best = std::min(best, (p - (v[i] + u * ab)).norm());
  }
  return best;
}

}  // namespace needlesteer::fem
