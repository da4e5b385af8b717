#include "fem/needle/beam_section.hpp"

#include <cmath>
#include <numbers>

namespace needlesteer::fem {

BeamSection BeamSection::circular_tube(double outer_radius_m, double inner_radius_m,
                                       double young_modulus_Pa, double poisson_ratio) {
  const double ro = outer_radius_m;
  const double ri = inner_radius_m;
  BeamSection s;
  s.young_modulus_Pa = young_modulus_Pa;
  s.shear_modulus_Pa = young_modulus_Pa / (2.0 * (1.0 + poisson_ratio));
  s.area_m2 = std::numbers::pi * (ro * ro - ri * ri);
  s.second_moment_m4 = std::numbers::pi / 4.0 * (std::pow(ro, 4) - std::pow(ri, 4));
  s.polar_moment_m4 = 2.0 * s.second_moment_m4;
  s.outer_radius_m = ro;
  return s;
}

}  // namespace needlesteer::fem
