#include "fem/needle/beam_autodiff.hpp"

#include <unsupported/Eigen/AutoDiff>

namespace needlesteer::fem {

namespace {

// The energy depends on the positions only through the chord x2 - x1 (translation invariance), so
// it is differentiated in 9 reduced coordinates r = (chord change, spin 1, spin 2) and mapped
// back to the 12 nodal ones: a nested (second-order) pass costs ~N^2, (9/12)^2 of the full one.
using Gradient = Eigen::Matrix<double, kBeamReduced, 1>;
using First = Eigen::AutoDiffScalar<Gradient>;                                // value + gradient
using Second = Eigen::AutoDiffScalar<Eigen::Matrix<First, kBeamReduced, 1>>;  // + Hessian

// Rotation moved by a spin (only derivatives at r = 0 matter, so exp is replaced by its
// second-order Taylor polynomial, exact there).
template <class T>
Mat3<T> spun(const Eigen::Matrix3d& R, const Vec3<T>& spin) {
  const Mat3<T> W = skew3<T>(spin);
  return (Mat3<T>::Identity() + W + (W * W) * T(0.5)) * R.cast<T>();
}

template <class T>
T energy_of(const BeamSection& section, const BeamElementRest& rest, const BeamNodeState& n1,
            const BeamNodeState& n2, const Eigen::Matrix<T, kBeamReduced, 1>& r) {
  const Vec3<T> x1 = n1.x.cast<T>();
  const Vec3<T> x2 = n2.x.cast<T>() + r.template segment<3>(0);
  return beam_energy<T>(section, rest, x1, spun<T>(n1.R, r.template segment<3>(3)), x2,
                        spun<T>(n2.R, r.template segment<3>(6)));
}

}  // namespace

BeamVector beam_element_force_autodiff(const BeamSection& section, const BeamElementRest& rest,
                                       const BeamNodeState& n1, const BeamNodeState& n2) {
  Eigen::Matrix<First, kBeamReduced, 1> r;
  for (int i = 0; i < kBeamReduced; ++i) {
    r(i) = First(0.0, kBeamReduced, i);
  }
  return beam_reduction().transpose() * energy_of<First>(section, rest, n1, n2, r).derivatives();
}

void beam_element_tangent_autodiff(const BeamSection& section, const BeamElementRest& rest,
                                   const BeamNodeState& n1, const BeamNodeState& n2, BeamVector& g,
                                   BeamMatrix& K) {
  Eigen::Matrix<Second, kBeamReduced, 1> r;
  for (int i = 0; i < kBeamReduced; ++i) {
    r(i).value() = First(0.0, kBeamReduced, i);
    r(i).derivatives() = Eigen::Matrix<First, kBeamReduced, 1>::Unit(kBeamReduced, i);
    for (int j = 0; j < kBeamReduced; ++j) {
      r(i).derivatives()(j).derivatives().setZero();
    }
  }
  const auto energy = energy_of<Second>(section, rest, n1, n2, r);
  Eigen::Matrix<double, kBeamReduced, kBeamReduced> H;
  for (int i = 0; i < kBeamReduced; ++i) {
    H.row(i) = energy.derivatives()(i).derivatives().transpose();
  }
  g = beam_reduction().transpose() * energy.value().derivatives();
  K = beam_reduction().transpose() * H * beam_reduction();
  // Non-commuting spins: g at exp(e) exp(d) R differs from the Hessian by -1/2 [m]x.
  for (int node = 0; node < 2; ++node) {
    const Eigen::Vector3d m = g.segment<3>(6 * node + 3);
    K.block<3, 3>(6 * node + 3, 6 * node + 3) -= 0.5 * skew3<double>(m);
  }
}

}  // namespace needlesteer::fem
