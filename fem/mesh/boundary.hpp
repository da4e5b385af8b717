#pragma once
// The boundary surface of a tetrahedral mesh: faces that belong to exactly one tetrahedron,
// oriented with their normal pointing out of the mesh.
#include <vector>

#include <Eigen/Geometry>

#include "fem/mesh/tet_mesh.hpp"

namespace needlesteer::fem {

using Triangle = std::array<NodeIndex, 3>;

struct BoundarySurface {
  std::vector<Triangle> triangles;      ///< counter-clockwise seen from outside
  std::vector<std::size_t> owner_tets;  ///< the tetrahedron each triangle belongs to
  std::vector<NodeIndex> nodes;         ///< sorted, unique nodes of the surface
  /// For every mesh node, the triangles it belongs to (empty for interior nodes).
  std::vector<std::vector<std::size_t>> node_triangles;
};

BoundarySurface extract_boundary(const TetMesh& mesh);

/// Angle-weighted normal of a surface node at positions x (Baerentzen & Aanaes 2005): the
/// triangles' unit normals weighted by their angle at the node, normalised.
Eigen::Vector3d vertex_normal(const BoundarySurface& surface, const Eigen::Matrix3Xd& x,
                              NodeIndex node);

/// A normal field continuous across edges and vertices: the vertex normals of a triangle
/// interpolated at barycentric coordinates, normalised. Closest-point contact at an edge or a
/// vertex then has no normal that jumps from one triangle to the next.
Eigen::Vector3d smooth_normal(const BoundarySurface& surface, const Eigen::Matrix3Xd& x,
                              std::size_t triangle, const Eigen::Vector3d& barycentric);

}  // namespace needlesteer::fem
