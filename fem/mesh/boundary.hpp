#pragma once
// The boundary surface of a tetrahedral mesh: faces that belong to exactly one tetrahedron,
// oriented with their normal pointing out of the mesh.
#include <vector>

#include "fem/mesh/tet_mesh.hpp"

namespace needlesteer::fem {

using Triangle = std::array<NodeIndex, 3>;

struct BoundarySurface {
  std::vector<Triangle> triangles;      ///< counter-clockwise seen from outside
  std::vector<std::size_t> owner_tets;  ///< the tetrahedron each triangle belongs to
  std::vector<NodeIndex> nodes;         ///< sorted, unique nodes of the surface
};

BoundarySurface extract_boundary(const TetMesh& mesh);

}  // namespace needlesteer::fem
