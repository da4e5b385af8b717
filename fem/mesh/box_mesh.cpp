#include "fem/mesh/box_mesh.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>

namespace needlesteer::fem {

namespace {

constexpr double kMaxAspect = 1.5;

double cell_aspect(const Eigen::Vector3d& size_m, const std::array<int, 3>& n) {
  double lo = std::numeric_limits<double>::infinity();
  double hi = 0.0;
  for (std::size_t a = 0; a < 3; ++a) {
    const double h = size_m[static_cast<Eigen::Index>(a)] / (n[a] - 1);
    lo = std::min(lo, h);
    hi = std::max(hi, h);
  }
  return hi / lo;
}

}  // namespace

GridResolution choose_box_resolution(const Eigen::Vector3d& size_m, int target_nodes) {
  if (target_nodes < 8) {
    throw MeshError("box mesh: target node count " + std::to_string(target_nodes) +
                    " is below the minimum of 8 (one cell)");
  }
  // Spacing of a cubic grid with the target count, ignoring the +1 per axis: a starting point.
  const double h0 = std::cbrt(size_m.prod() / target_nodes);
  GridResolution best;
  int best_miss = std::numeric_limits<int>::max();
  double best_aspect = std::numeric_limits<double>::infinity();
  std::array<int, 3> centre{};
  for (std::size_t a = 0; a < 3; ++a) {
    centre[a] =
        std::max(2, static_cast<int>(std::lround(size_m[static_cast<Eigen::Index>(a)] / h0)) + 1);
  }
  // Search the neighbourhood of the cubic guess; the count is monotone per axis, so +-4 suffices.
  for (int dx = -4; dx <= 4; ++dx) {
    for (int dy = -4; dy <= 4; ++dy) {
      for (int dz = -4; dz <= 4; ++dz) {
        const std::array<int, 3> n{centre[0] + dx, centre[1] + dy, centre[2] + dz};
        if (*std::min_element(n.begin(), n.end()) < 2) {
          continue;
        }
        const double aspect = cell_aspect(size_m, n);
        const int miss = std::abs(n[0] * n[1] * n[2] - target_nodes);
        if (aspect <= kMaxAspect &&
            (miss < best_miss || (miss == best_miss && aspect < best_aspect))) {
          best.nodes_per_axis = n;
          best_miss = miss;
          best_aspect = aspect;
        }
      }
    }
  }
  return best;
}

TetMesh make_box_mesh(const Eigen::Vector3d& size_m, const GridResolution& resolution) {
  const auto& n = resolution.nodes_per_axis;
  TetMesh mesh;
  mesh.rest_positions_G_m.resize(3, resolution.node_count());
  const auto index = [&n](int i, int j, int k) {
    return static_cast<NodeIndex>(i + n[0] * (j + n[1] * k));
  };
  for (int k = 0; k < n[2]; ++k) {
    for (int j = 0; j < n[1]; ++j) {
      for (int i = 0; i < n[0]; ++i) {
        mesh.rest_positions_G_m.col(index(i, j, k)) = Eigen::Vector3d(
            size_m.x() * i / (n[0] - 1), size_m.y() * j / (n[1] - 1), size_m.z() * k / (n[2] - 1));
      }
    }
  }
  // Kuhn subdivision: one tetrahedron per order in which the path from corner (0,0,0) to (1,1,1)
  // takes the three unit steps.
  constexpr std::array<std::array<int, 3>, 6> kStepOrders{
      {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}}};
  mesh.tets.reserve(6 * static_cast<std::size_t>((n[0] - 1) * (n[1] - 1) * (n[2] - 1)));
  for (int k = 0; k + 1 < n[2]; ++k) {
    for (int j = 0; j + 1 < n[1]; ++j) {
      for (int i = 0; i + 1 < n[0]; ++i) {
        for (const auto& order : kStepOrders) {
          std::array<int, 3> corner{i, j, k};
          Tet tet{};
          tet[0] = index(corner[0], corner[1], corner[2]);
          for (std::size_t s = 0; s < 3; ++s) {
            ++corner[static_cast<std::size_t>(order[s])];
            tet[s + 1] = index(corner[0], corner[1], corner[2]);
          }
          if (signed_volume(mesh.node(tet[0]), mesh.node(tet[1]), mesh.node(tet[2]),
                            mesh.node(tet[3])) < 0.0) {
            std::swap(tet[2], tet[3]);
          }
          mesh.tets.push_back(tet);
        }
      }
    }
  }
  return mesh;
}

}  // namespace needlesteer::fem
