#pragma once
// The beam element's force and tangent by forward automatic differentiation of its energy
// (beam_energy.hpp, Eigen's AutoDiffScalar): exact, with no hand-derived geometric stiffness, and
// about 30 times the cost of the closed form (corotational_beam.hpp). It is the reference the
// closed form is tested against (tests/needle_test.cpp) and timed against (bench/mechanics_bench).
#include "fem/needle/corotational_beam.hpp"

namespace needlesteer::fem {

/// g = dE/d(displacements, spins), as beam_element_force.
BeamVector beam_element_force_autodiff(const BeamSection& section, const BeamElementRest& rest,
                                       const BeamNodeState& n1, const BeamNodeState& n2);

/// g and K, as beam_element_tangent: the Hessian of the energy in exp-map spins, plus -1/2 [m]x
/// in each node's rotation block (spins do not commute).
void beam_element_tangent_autodiff(const BeamSection& section, const BeamElementRest& rest,
                                   const BeamNodeState& n1, const BeamNodeState& n2, BeamVector& g,
                                   BeamMatrix& K);

}  // namespace needlesteer::fem
