#pragma once
// Cross-section of the needle: a circular tube (or a solid rod when the inner radius is 0).

namespace needlesteer::fem {

struct BeamSection {
  double young_modulus_Pa = 0.0;
  double shear_modulus_Pa = 0.0;
  double area_m2 = 0.0;
  double second_moment_m4 = 0.0;  ///< I about either transverse axis (circular: Iy = Iz)
  double polar_moment_m4 = 0.0;   ///< J = 2 I for a circular tube
  double outer_radius_m = 0.0;    ///< the outermost fibre, for the bending stress E kappa r

  static BeamSection circular_tube(double outer_radius_m, double inner_radius_m,
                                   double young_modulus_Pa, double poisson_ratio);
  [[nodiscard]] double bending_stiffness_Nm2() const { return young_modulus_Pa * second_moment_m4; }
};

}  // namespace needlesteer::fem
