#include "fem/sim/scenario_models.hpp"

#include "fem/mesh/box_mesh.hpp"
#include "fem/mesh/gmsh_reader.hpp"

namespace needlesteer::fem {

TetMesh make_gel_mesh(const config::GelConfig& gel, std::string_view mesh_file_text) {
  if (gel.is_box()) {
    return make_box_mesh(gel.size_m, choose_box_resolution(gel.size_m, gel.target_nodes));
  }
  return parse_gmsh(mesh_file_text, gel.mesh_file.string());
}

GelModel make_gel_model(const config::GelConfig& gel, TetMesh mesh) {
  std::vector<DirichletBox> fixed;
  for (const config::FixedRegion& region : gel.fixed) {
    fixed.push_back({region.box_G_m, region.components});
  }
  return make_gel_model(std::move(mesh), gel.young_modulus_Pa, gel.poisson_ratio, fixed);
}

NeedleModel make_needle_model(const config::NeedleConfig& needle, const Eigen::Isometry3d& X_WB) {
  const BeamSection section = BeamSection::circular_tube(
      needle.outer_radius_m, needle.inner_radius_m, needle.young_modulus_Pa, needle.poisson_ratio);
  return make_needle_model(needle.length_m, section, needle.elements, X_WB);
}

}  // namespace needlesteer::fem
