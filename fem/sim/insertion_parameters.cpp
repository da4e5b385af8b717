#include "fem/sim/insertion_parameters.hpp"

namespace needlesteer::fem {

GelModel make_gel_model(const GelParameters& gel, TetMesh mesh) {
  return make_gel_model(std::move(mesh), gel.young_modulus_Pa, gel.poisson_ratio, gel.fixed);
}

NeedleModel make_needle_model(const NeedleParameters& needle, const Eigen::Isometry3d& X_WB) {
  const BeamSection section = BeamSection::circular_tube(
      needle.outer_radius_m, needle.inner_radius_m, needle.young_modulus_Pa, needle.poisson_ratio);
  return make_needle_model(needle.length_m, section, needle.elements, X_WB);
}

}  // namespace needlesteer::fem
