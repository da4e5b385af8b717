#include "fem/mesh/tet_mesh.hpp"

#include <Eigen/Geometry>

namespace needlesteer::fem {

double signed_volume(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                     const Eigen::Vector3d& d) {
  return (b - a).dot((c - a).cross(d - a)) / 6.0;
}

double tet_volume(const TetMesh& mesh, std::size_t e) {
  const Tet& t = mesh.tets[e];
  return signed_volume(mesh.node(t[0]), mesh.node(t[1]), mesh.node(t[2]), mesh.node(t[3]));
}

}  // namespace needlesteer::fem
