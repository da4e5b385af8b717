#include "fem/needle/corotational_beam.hpp"

#include <Eigen/Geometry>
#include <unsupported/Eigen/AutoDiff>

namespace needlesteer::fem {

namespace {

using Gradient = Eigen::Matrix<double, 12, 1>;
using First = Eigen::AutoDiffScalar<Gradient>;                      // value + gradient
using Second = Eigen::AutoDiffScalar<Eigen::Matrix<First, 12, 1>>;  // + Hessian

// Node position and rotation moved by the 12 generalised coordinates d (only their derivatives
// at d = 0 matter, so exp is replaced by its second-order Taylor polynomial, exact there).
template <class T>
void perturbed(const BeamNodeState& node, const Eigen::Matrix<T, 12, 1>& d, int offset, Vec3<T>& x,
               Mat3<T>& R) {
  x = node.x.cast<T>() + d.template segment<3>(offset);
  const Mat3<T> W = skew3<T>(d.template segment<3>(offset + 3));
  R = (Mat3<T>::Identity() + W + (W * W) * T(0.5)) * node.R.cast<T>();
}

template <class T>
T energy_of(const BeamSection& section, const BeamElementRest& rest, const BeamNodeState& n1,
            const BeamNodeState& n2, const Eigen::Matrix<T, 12, 1>& d) {
  Vec3<T> x1;
  Vec3<T> x2;
  Mat3<T> R1;
  Mat3<T> R2;
  perturbed(n1, d, 0, x1, R1);
  perturbed(n2, d, 6, x2, R2);
  return beam_energy<T>(section, rest, x1, R1, x2, R2);
}

}  // namespace

double beam_element_energy(const BeamSection& section, const BeamElementRest& rest,
                           const BeamNodeState& n1, const BeamNodeState& n2) {
  return energy_of<double>(section, rest, n1, n2, Eigen::Matrix<double, 12, 1>::Zero());
}

BeamVector beam_element_force(const BeamSection& section, const BeamElementRest& rest,
                              const BeamNodeState& n1, const BeamNodeState& n2) {
  Eigen::Matrix<First, 12, 1> d;
  for (int i = 0; i < 12; ++i) {
    d(i) = First(0.0, 12, i);
  }
  return energy_of<First>(section, rest, n1, n2, d).derivatives();
}

void beam_element_tangent(const BeamSection& section, const BeamElementRest& rest,
                          const BeamNodeState& n1, const BeamNodeState& n2, BeamVector& g,
                          BeamMatrix& K) {
  Eigen::Matrix<Second, 12, 1> d;
  for (int i = 0; i < 12; ++i) {
    d(i).value() = First(0.0, 12, i);
    d(i).derivatives() = Eigen::Matrix<First, 12, 1>::Unit(12, i);
    for (int j = 0; j < 12; ++j) {
      d(i).derivatives()(j).derivatives().setZero();
    }
  }
  const auto energy = energy_of<Second>(section, rest, n1, n2, d);
  g = energy.value().derivatives();
  for (int i = 0; i < 12; ++i) {
    K.row(i) = energy.derivatives()(i).derivatives().transpose();
  }
  // Non-commuting spins: g at exp(e) exp(d) R differs from the Hessian by -1/2 [m]x.
  for (int node = 0; node < 2; ++node) {
    const Eigen::Vector3d m = g.segment<3>(6 * node + 3);
    K.block<3, 3>(6 * node + 3, 6 * node + 3) -= 0.5 * skew3<double>(m);
  }
}

Eigen::Matrix3d rotate_by_spin(const Eigen::Vector3d& spin, const Eigen::Matrix3d& R) {
  const double angle = spin.norm();
  if (angle < 1e-300) {
    return R;
  }
  return Eigen::AngleAxisd(angle, spin / angle).toRotationMatrix() * R;
}

}  // namespace needlesteer::fem
