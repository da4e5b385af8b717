#pragma once
// Forces and tangent stiffness of one corotational beam element (beam_energy.hpp), in closed form:
// the consistent tangent with its geometric stiffness (corotational_beam.cpp), tested against
// automatic differentiation of the energy (beam_autodiff.hpp) and finite differences, at about a
// thirtieth of its cost. Generalised coordinates per node: a displacement and a spin
// (a small rotation in the world frame, R <- exp([spin]x) R), so the 12 entries are
// (f1, m1, f2, m2) for nodes 1 and 2.
#include <Eigen/Core>

#include "fem/needle/beam_energy.hpp"

namespace needlesteer::fem {

using BeamVector = Eigen::Matrix<double, 12, 1>;
using BeamMatrix = Eigen::Matrix<double, 12, 12>;

/// The element's energy depends on the positions only through the chord x2 - x1, so its
/// derivatives are taken in 9 reduced coordinates r = (chord change, spin 1, spin 2).
inline constexpr int kBeamReduced = 9;
using BeamReduction = Eigen::Matrix<double, kBeamReduced, 12>;
/// r = P (u1, spin1, u2, spin2), the chord change being u2 - u1: g = P^T g_r, K = P^T K_r P.
const BeamReduction& beam_reduction();

struct BeamNodeState {
  Eigen::Vector3d x = Eigen::Vector3d::Zero();
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
};

/// Elastic energy (J).
double beam_element_energy(const BeamSection& section, const BeamElementRest& rest,
                           const BeamNodeState& n1, const BeamNodeState& n2);

/// Internal generalised force g = dE/d(displacements, spins): forces (N) and moments (N m).
BeamVector beam_element_force(const BeamSection& section, const BeamElementRest& rest,
                              const BeamNodeState& n1, const BeamNodeState& n2);

/// Internal force and tangent K = d g / d(displacements, spins), where g is re-evaluated at the
/// state moved by exp-map spins: the Hessian of the energy plus, in each node's rotation block,
/// -1/2 [m]x (spins do not commute). Not symmetric away from equilibrium; its skew part cancels
/// between elements at an equilibrium without applied moments.
void beam_element_tangent(const BeamSection& section, const BeamElementRest& rest,
                          const BeamNodeState& n1, const BeamNodeState& n2, BeamVector& g,
                          BeamMatrix& K);

/// The largest bending curvature (1/m) along the element: the cubic deflection between its end
/// rotations has its largest curvature at an end, (4 theta_a + 2 theta_b) / L0 and (2 theta_a + 4
/// theta_b) / L0 per bending axis.
double beam_element_max_curvature(const BeamElementRest& rest, const BeamNodeState& n1,
                                  const BeamNodeState& n2);

/// R exp-map update: exp([spin]x) R (Rodrigues).
Eigen::Matrix3d rotate_by_spin(const Eigen::Vector3d& spin, const Eigen::Matrix3d& R);

}  // namespace needlesteer::fem
