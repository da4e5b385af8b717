#pragma once
// Structured tetrahedral mesh of the box [0, size] (gel frame G): a grid of nearly cubic cells,
// each split into 6 tetrahedra around its main diagonal (Kuhn/Freudenthal subdivision, which is
// conforming because every cell splits its faces along the same diagonals).
#include <array>

#include "fem/mesh/tet_mesh.hpp"

namespace needlesteer::fem {

struct GridResolution {
  std::array<int, 3> nodes_per_axis{2, 2, 2};
  [[nodiscard]] int node_count() const {
    return nodes_per_axis[0] * nodes_per_axis[1] * nodes_per_axis[2];
  }
};

/// The grid whose node count is closest to target_nodes among grids with cells of aspect ratio at
/// most 1.5 (ties: the more cubic cells). Throws MeshError when target_nodes < 8.
GridResolution choose_box_resolution(const Eigen::Vector3d& size_m, int target_nodes);

/// The box mesh on that grid: nodes ordered x fastest, then y, then z.
TetMesh make_box_mesh(const Eigen::Vector3d& size_m, const GridResolution& resolution);

}  // namespace needlesteer::fem
