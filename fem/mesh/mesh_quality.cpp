#include "fem/mesh/mesh_quality.hpp"

#include <cmath>
#include <cstdio>

namespace needlesteer::fem {

double tet_shape_quality(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                         const Eigen::Vector3d& c, const Eigen::Vector3d& d) {
  const double sum_squares = (b - a).squaredNorm() + (c - a).squaredNorm() + (d - a).squaredNorm() +
                             (c - b).squaredNorm() + (d - b).squaredNorm() + (d - c).squaredNorm();
  if (sum_squares <= 0.0) {
    return 0.0;
  }
  const double l_rms = std::sqrt(sum_squares / 6.0);
  return 6.0 * std::sqrt(2.0) * signed_volume(a, b, c, d) / (l_rms * l_rms * l_rms);
}

void check_mesh(const TetMesh& mesh, const std::string& source, double min_quality) {
  if (mesh.tets.empty()) {
    throw MeshError(source + ": the mesh has no tetrahedra");
  }
  for (std::size_t e = 0; e < mesh.tets.size(); ++e) {
    const Tet& t = mesh.tets[e];
    for (const NodeIndex n : t) {
      if (n < 0 || n >= mesh.node_count()) {
        throw MeshError(source + ": tetrahedron " + std::to_string(e) + " refers to node " +
                        std::to_string(n) + ", outside 0.." +
                        std::to_string(mesh.node_count() - 1));
      }
    }
    const double quality =
        tet_shape_quality(mesh.node(t[0]), mesh.node(t[1]), mesh.node(t[2]), mesh.node(t[3]));
    if (quality < 0.0 || quality < min_quality) {
      char text[160];
      std::snprintf(text, sizeof text, "%s (volume %.3g m^3, shape quality %.3g, minimum %.3g)",
                    quality < 0.0 ? "is inverted" : "is degenerate", tet_volume(mesh, e), quality,
                    min_quality);
      throw MeshError(source + ": tetrahedron " + std::to_string(e) + " " + text);
    }
  }
}

}  // namespace needlesteer::fem
