#include "fem/needle/beam_autodiff.hpp"

#include <unsupported/Eigen/AutoDiff>

namespace needlesteer::fem {

namespace {

// The energy depends on the positions only through the chord x2 - x1 (translation invariance), so
// it is differentiated in 9 reduced coordinates r = (chord change, spin 1, spin 2) and mapped
// back to the 12 nodal ones: a nested (second-order) pass costs ~N^2, (9/12)^2 of the full one.
constexpr int kReduced = 9;
using Gradient = Eigen::Matrix<double, kReduced, 1>;
using First = Eigen::AutoDiffScalar<Gradient>;                            // value + gradient
using Second = Eigen::AutoDiffScalar<Eigen::Matrix<First, kReduced, 1>>;  // + Hessian

// Rotation moved by a spin (only derivatives at r = 0 matter, so exp is replaced by its
// second-order Taylor polynomial, exact there).
template <class T>
Mat3<T> spun(const Eigen::Matrix3d& R, const Vec3<T>& spin) {
  const Mat3<T> W = skew3<T>(spin);
  return (Mat3<T>::Identity() + W + (W * W) * T(0.5)) * R.cast<T>();
}

template <class T>
T energy_of(const BeamSection& section, const BeamElementRest& rest, const BeamNodeState& n1,
            const BeamNodeState& n2, const Eigen::Matrix<T, kReduced, 1>& r) {
  const Vec3<T> x1 = n1.x.cast<T>();
  const Vec3<T> x2 = n2.x.cast<T>() + r.template segment<3>(0);
  return beam_energy<T>(section, rest, x1, spun<T>(n1.R, r.template segment<3>(3)), x2,
                        spun<T>(n2.R, r.template segment<3>(6)));
}

// Nodal generalised coordinates (u1, spin1, u2, spin2) from the reduced ones: chord = u2 - u1.
Eigen::Matrix<double, kReduced, 12> reduction() {
  Eigen::Matrix<double, kReduced, 12> P = Eigen::Matrix<double, kReduced, 12>::Zero();
  P.block<3, 3>(0, 0) = -Eigen::Matrix3d::Identity();
  P.block<3, 3>(0, 6) = Eigen::Matrix3d::Identity();
  P.block<3, 3>(3, 3) = Eigen::Matrix3d::Identity();
  P.block<3, 3>(6, 9) = Eigen::Matrix3d::Identity();
  return P;
}

const Eigen::Matrix<double, kReduced, 12> kP = reduction();

}  // namespace

BeamVector beam_element_force_autodiff(const BeamSection& section, const BeamElementRest& rest,
                                       const BeamNodeState& n1, const BeamNodeState& n2) {
  Eigen::Matrix<First, kReduced, 1> r;
  for (int i = 0; i < kReduced; ++i) {
    r(i) = First(0.0, kReduced, i);
  }
  return kP.transpose() * energy_of<First>(section, rest, n1, n2, r).derivatives();
}

void beam_element_tangent_autodiff(const BeamSection& section, const BeamElementRest& rest,
                                   const BeamNodeState& n1, const BeamNodeState& n2, BeamVector& g,
                                   BeamMatrix& K) {
  Eigen::Matrix<Second, kReduced, 1> r;
  for (int i = 0; i < kReduced; ++i) {
    r(i).value() = First(0.0, kReduced, i);
    r(i).derivatives() = Eigen::Matrix<First, kReduced, 1>::Unit(kReduced, i);
    for (int j = 0; j < kReduced; ++j) {
      r(i).derivatives()(j).derivatives().setZero();
    }
  }
  const auto energy = energy_of<Second>(section, rest, n1, n2, r);
  Eigen::Matrix<double, kReduced, kReduced> H;
  for (int i = 0; i < kReduced; ++i) {
    H.row(i) = energy.derivatives()(i).derivatives().transpose();
  }
  g = kP.transpose() * energy.value().derivatives();
  K = kP.transpose() * H * kP;
  // Non-commuting spins: g at exp(e) exp(d) R differs from the Hessian by -1/2 [m]x.
  for (int node = 0; node < 2; ++node) {
    const Eigen::Vector3d m = g.segment<3>(6 * node + 3);
    K.block<3, 3>(6 * node + 3, 6 * node + 3) -= 0.5 * skew3<double>(m);
  }
}

}  // namespace needlesteer::fem
