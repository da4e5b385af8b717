#pragma once
// The planned path carried by the gel (ARCHITECTURE.md section 1): its points are defined in the
// gel's rest configuration and embedded as material points (a tetrahedron and barycentric
// coordinates each), so the path moves and bends with the tissue. The desired point t(c) is the
// point at fraction c in [0, 1] of the path's rest arc length, on the deformed polyline.
#include <vector>

#include <Eigen/Core>

#include "fem/constraint/sliding_anchor.hpp"
#include "fem/mesh/spatial_queries.hpp"
#include "fem/mesh/tet_mesh.hpp"

namespace needlesteer::fem {

/// A gel material point (same embedding as an anchor).
using MaterialPoint = Anchor;

/// Embeds p_W (a point of the gel at rest, in W) with a locator on the rest mesh. Throws
/// std::invalid_argument when it lies outside the gel.
MaterialPoint embed_point(const TetLocator& rest_locator, const Eigen::Vector3d& p_W);
/// The same with a locator built for the one point.
MaterialPoint embed_point(const TetMesh& mesh, const Eigen::Matrix3Xd& rest_W,
                          const Eigen::Vector3d& p_W);

struct PathPoint {
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d tangent_W = Eigen::Vector3d::UnitZ();  ///< unit, along increasing c
  int segment = 0;
};

class EmbeddedPath {
 public:
  /// points_W: the path at rest (at least 2), each inside or on the gel.
  EmbeddedPath(const TetMesh& mesh, const Eigen::Matrix3Xd& rest_W,
               const std::vector<Eigen::Vector3d>& points_W);

  /// t(c) on the deformed path (gel node positions x_gel); c is clamped to [0, 1].
  [[nodiscard]] PathPoint at(double c, const Eigen::Matrix3Xd& x_gel) const;
  /// The same with the material points' positions given by position(MaterialPoint).
  template <class PointPosition>
  [[nodiscard]] PathPoint at(double c, const PointPosition& position) const {
    const Segment s = segment_at(c);
    const Eigen::Vector3d a = position(points_[s.index]);
    const Eigen::Vector3d b = position(points_[s.index + 1]);
    return {a + s.fraction * (b - a), (b - a).normalized(), static_cast<int>(s.index)};
  }
  /// The point at c on the deformed path, beyond its end (c > 1) continued along its last tangent.
  template <class PointPosition>
  [[nodiscard]] Eigen::Vector3d extended_at(double c, const PointPosition& position) const {
    if (c <= 1.0) {
      return at(c, position).p_W;
    }
    const PathPoint end = at(1.0, position);
    return end.p_W + (c - 1.0) * length_m() * end.tangent_W;
  }
  /// The largest curvature (1/m) of the path at rest between fractions c0 and c1 of its length:
  /// at each vertex, the turning angle over the mean length of its two segments.
  [[nodiscard]] double max_rest_curvature_per_m(double c0, double c1) const;
  /// The path's vertices at the gel's positions.
  [[nodiscard]] std::vector<Eigen::Vector3d> vertices(const Eigen::Matrix3Xd& x_gel) const;
  /// Vertex i at the gel's positions (real-time safe, unlike vertices()).
  [[nodiscard]] Eigen::Vector3d vertex(std::size_t i, const Eigen::Matrix3Xd& x_gel) const {
    return anchor_position(*mesh_, x_gel, points_[i]);
  }
  [[nodiscard]] std::size_t vertex_count() const { return points_.size(); }
  /// Distance from p to the deformed polyline.
  [[nodiscard]] double distance(const Eigen::Vector3d& p, const Eigen::Matrix3Xd& x_gel) const;
  /// Rest arc length (m).
  [[nodiscard]] double length_m() const { return arc_m_.back(); }
  [[nodiscard]] const std::vector<MaterialPoint>& points() const { return points_; }

 private:
  struct Segment {
    std::size_t index = 0;  // vertices index, index + 1
    double fraction = 0.0;  // along it, [0, 1]
  };
  [[nodiscard]] Segment segment_at(double c) const;

  const TetMesh* mesh_;
  std::vector<MaterialPoint> points_;
  std::vector<double> arc_m_;        // rest arc length at each vertex
  std::vector<double> curvature_m_;  // rest curvature at each vertex (1/m; 0 at the ends)
};

}  // namespace needlesteer::fem
