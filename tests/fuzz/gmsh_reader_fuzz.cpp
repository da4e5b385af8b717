// Fuzz target: the Gmsh reader (fem/mesh/gmsh_reader.hpp) on any text. It may refuse the input,
// with a MeshError only; a mesh it returns must be usable: finite coordinates, node indices in
// range, every tetrahedron positively oriented.
#include "fem/mesh/gmsh_reader.hpp"
#include "fuzz_target.hpp"

using needlesteer::fuzz::require;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const needlesteer::fem::TetMesh mesh =
        needlesteer::fem::parse_gmsh(needlesteer::fuzz::as_text(data, size), "fuzz.msh");
    require(mesh.tet_count() > 0 && mesh.rest_positions_G_m.allFinite());
    for (std::size_t e = 0; e < mesh.tet_count(); ++e) {
      for (const needlesteer::fem::NodeIndex n : mesh.tets[e]) {
        require(n >= 0 && n < mesh.node_count());
      }
      require(needlesteer::fem::tet_volume(mesh, e) > 0.0);
    }
  } catch (const needlesteer::fem::MeshError&) {
    // Refused with a message: what bad input should get.
  }
  return 0;
}
