#pragma once
// Reader of Gmsh .msh files (ASCII format 4.1, and the legacy 2.2) for meshes made with the gmsh
// program. Only the nodes and the 4-node tetrahedra (element type 4) are kept; other elements
// (surface triangles, lines, points) are skipped. Coordinates are taken as metres in the gel
// frame G. Unused nodes are dropped and the rest renumbered; tetrahedra are made positively
// oriented. Pure parsing: the caller reads the file.
#include <string>
#include <string_view>

#include "fem/mesh/tet_mesh.hpp"

namespace needlesteer::fem {

/// Parses the text of a .msh file; source names it in MeshError messages ("file.msh:line: ...").
TetMesh parse_gmsh(std::string_view text, const std::string& source);

}  // namespace needlesteer::fem
