#pragma once
#include "fem/mesh/tet_mesh.hpp"

namespace needlesteer::fem {

/// Shape measure of a tetrahedron in [0, 1]: 6 sqrt(2) V / l_rms^3 (1 for the regular
/// tetrahedron, 0 when flat; negative when inverted). Scale-invariant.
double tet_shape_quality(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                         const Eigen::Vector3d& c, const Eigen::Vector3d& d);

/// Throws MeshError naming the first bad element: a node index out of range, an inverted element
/// (negative volume) or a degenerate one (shape quality below min_quality). source names the mesh
/// in the message (file name or "box mesh").
void check_mesh(const TetMesh& mesh, const std::string& source, double min_quality = 1e-3);

}  // namespace needlesteer::fem
