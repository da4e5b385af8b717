#pragma once
// Linear tetrahedral mesh of the gel in its rest configuration (gel frame G, metres).
#include <array>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace needlesteer::fem {

using NodeIndex = std::int32_t;
using Tet = std::array<NodeIndex, 4>;

struct TetMesh {
  /// Rest positions, one column per node, in G (m).
  Eigen::Matrix3Xd rest_positions_G_m;
  /// Tetrahedra, positively oriented: (p1 - p0) . ((p2 - p0) x (p3 - p0)) > 0.
  std::vector<Tet> tets;

  [[nodiscard]] NodeIndex node_count() const {
    return static_cast<NodeIndex>(rest_positions_G_m.cols());
  }
  [[nodiscard]] std::size_t tet_count() const { return tets.size(); }
  [[nodiscard]] Eigen::Vector3d node(NodeIndex i) const { return rest_positions_G_m.col(i); }
};

/// A mesh that cannot be used: bad file, degenerate or inverted element. The message names the
/// file or the element.
class MeshError : public std::runtime_error {
 public:
  explicit MeshError(const std::string& message) : std::runtime_error(message) {}
};

/// Signed volume of tetrahedron (a, b, c, d): positive when (b-a, c-a, d-a) is right-handed.
double signed_volume(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                     const Eigen::Vector3d& d);

/// Signed volume of element e of mesh.
double tet_volume(const TetMesh& mesh, std::size_t e);

}  // namespace needlesteer::fem
