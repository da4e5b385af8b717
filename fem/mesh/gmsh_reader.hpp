#pragma once
// Reader of Gmsh .msh files (ASCII format 4.1, and the legacy 2.2) for meshes made with the gmsh
// program. Only the nodes and the 4-node tetrahedra (element type 4) are kept; other elements
// (surface triangles, lines, points) are skipped. Coordinates are taken as metres in the gel
// frame G. Unused nodes are dropped and the rest renumbered. Pure parsing: the caller reads the
// file. What is refused (MeshError "file:line: ..."), checked where it is read: a coordinate that
// is not a finite number, or beyond 10 m; a count in a header that is negative, over kGmshMaxCount
// or more than the rest of the file can hold (checked before anything is sized by it); a node tag
// defined twice; a tetrahedron that is inverted or flat (Gmsh writes them positively oriented:
// signed volume > 0), named by its element tag.
#include <string>
#include <string_view>

#include "fem/mesh/tet_mesh.hpp"

namespace needlesteer::fem {

/// Parses the text of a .msh file; source names it in MeshError messages ("file.msh:line: ...").
TetMesh parse_gmsh(std::string_view text, const std::string& source);

}  // namespace needlesteer::fem
