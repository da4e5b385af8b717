#pragma once
// Spatial queries on a tetrahedral mesh in a given configuration (rest or deformed positions),
// through a uniform grid: point location (containing tetrahedron and barycentric coordinates)
// and the closest boundary triangle.
#include <optional>

#include "fem/mesh/boundary.hpp"
#include "fem/mesh/uniform_grid.hpp"

namespace needlesteer::fem {

struct TetLocation {
  std::size_t tet = 0;
  Eigen::Vector4d barycentric = Eigen::Vector4d::Zero();  ///< weights of the 4 nodes, sum 1
};

/// Distance from point p to the segment [a, b].
double distance_to_segment(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                           const Eigen::Vector3d& b);

/// Barycentric coordinates of p in tetrahedron (a, b, c, d) (non-degenerate).
Eigen::Vector4d tet_barycentric(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                const Eigen::Vector3d& c, const Eigen::Vector3d& d,
                                const Eigen::Vector3d& p);

class TetLocator {
 public:
  TetLocator(const TetMesh& mesh, const Eigen::Matrix3Xd& positions);
  /// A tetrahedron containing p (barycentric coordinates >= -tolerance), or none when p is outside.
  [[nodiscard]] std::optional<TetLocation> locate(const Eigen::Vector3d& p,
                                                  double tolerance = 1e-9) const;

 private:
  const TetMesh* mesh_;
  const Eigen::Matrix3Xd* positions_;
  UniformGrid grid_;
};

struct SurfacePoint {
  std::size_t triangle = 0;
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  Eigen::Vector3d barycentric = Eigen::Vector3d::Zero();
  double distance = 0.0;
};

/// Closest point of triangle (a, b, c) to p, with its barycentric coordinates.
SurfacePoint closest_point_on_triangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                       const Eigen::Vector3d& b, const Eigen::Vector3d& c);

class SurfaceLocator {
 public:
  SurfaceLocator(const BoundarySurface& surface, const Eigen::Matrix3Xd& positions);
  /// The same surface at new positions, rebuilt in the storage it has (no allocation once warm:
  /// the insertion step's contact detection, every step).
  void update(const Eigen::Matrix3Xd& positions);
  /// The boundary point closest to p (any p, inside or outside the mesh).
  [[nodiscard]] SurfacePoint closest(const Eigen::Vector3d& p) const;

 private:
  void test_cell(const UniformGrid::CellIndex& cell, const Eigen::Vector3d& p,
                 SurfacePoint& best) const;

  const BoundarySurface* surface_;
  const Eigen::Matrix3Xd* positions_;
  std::vector<Eigen::AlignedBox3d> boxes_;
  UniformGrid grid_;
};

/// The tetrahedron of the deformed mesh (node positions x) containing p, found without a locator
/// on x: from a guess of p's rest position, a fixed-point walk X <- X + (p - x(X)) through the
/// locator on the rest mesh, checked in the deformed tetrahedron. Allocation-free; none when it
/// does not settle (far from a rest position, or outside the mesh).
std::optional<TetLocation> locate_deformed(const TetLocator& rest_locator, const TetMesh& mesh,
                                           const Eigen::Matrix3Xd& x, const Eigen::Vector3d& p,
                                           const Eigen::Vector3d& rest_guess);

}  // namespace needlesteer::fem
