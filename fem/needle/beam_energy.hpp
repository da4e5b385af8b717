#pragma once
// Strain energy of a corotational 3D Euler-Bernoulli beam element (after Battini & Pacoste,
// "Co-rotational beam elements with warping effects in instability problems", CMAME 2002),
// written once for any scalar type: corotational_beam.cpp differentiates it in closed form, and
// beam_autodiff.cpp by automatic differentiation, the reference the closed form is tested against.
//
// Each node i has a position x_i and a rotation R_i (current triad = R_i R0, R0 the element's
// rest frame, first axis along the beam). The corotated frame Rr has e1 along x2 - x1 and e2, e3
// from the mean of the nodes' second axes; in it the element is a linear beam with
//   axial stretch      u = l - L0,
//   local rotations    theta_i = log(Rr^T R_i R0)  (twist, bending about e2, bending about e3),
// and energy  EA/(2 L0) u^2 + GJ/(2 L0) (theta_2x - theta_1x)^2
//           + sum over bending axes of EI/L0 (2 theta_1^2 + 2 theta_1 theta_2 + 2 theta_2^2).
#include <cmath>

#include <Eigen/Core>
#include <Eigen/Geometry>  // cross

#include "fem/needle/beam_section.hpp"

namespace needlesteer::fem {

template <class T>
using Vec3 = Eigen::Matrix<T, 3, 1>;
template <class T>
using Mat3 = Eigen::Matrix<T, 3, 3>;

/// Rotation vector of R (angle in [0, pi]), smooth through R = I: the quaternion form with a
/// series for small angles, so derivatives stay exact at the rest state.
template <class T>
Vec3<T> log_rotation(const Mat3<T>& R) {
  using std::acos;
  using std::asin;
  using std::sqrt;
  // Shepperd's method: build the quaternion from the largest of its four squared components.
  const T trace = R(0, 0) + R(1, 1) + R(2, 2);
  T w;
  Vec3<T> v;
  if (trace > R(0, 0) && trace > R(1, 1) && trace > R(2, 2)) {
    const T s = sqrt(T(1.0) + trace) * 2.0;
    w = 0.25 * s;
    v << (R(2, 1) - R(1, 2)) / s, (R(0, 2) - R(2, 0)) / s, (R(1, 0) - R(0, 1)) / s;
  } else {
    int i = 0;
    if (R(1, 1) > R(0, 0)) {
      i = 1;
    }
    if (R(2, 2) > R(i, i)) {
      i = 2;
    }
    const int j = (i + 1) % 3;
    const int k = (i + 2) % 3;
    const T s = sqrt(T(1.0) + R(i, i) - R(j, j) - R(k, k)) * 2.0;
    v(i) = 0.25 * s;
    v(j) = (R(j, i) + R(i, j)) / s;
    v(k) = (R(k, i) + R(i, k)) / s;
    w = (R(k, j) - R(j, k)) / s;
  }
  if (w < 0.0) {  // the same rotation with angle <= pi
    w = -w;
    v = -v;
  }
  const T s2 = v.squaredNorm();
  // theta = 2 atan2(|v|, w) v / |v|; for small |v|, atan2(s, w) / s = (1/w)(1 - s^2/(3 w^2) + ...)
  T factor;
  if (s2 < 1e-10) {
    factor = (T(1.0) - s2 / (3.0 * w * w)) / w;
  } else {
    // atan2(s, w), the half angle in [0, pi/2], by whichever of asin and acos is well conditioned
    // there: Eigen's atan2 of AutoDiffScalars returns a dynamic-size derivative, which allocates.
    const T s = sqrt(s2);
    const T r = sqrt(s2 + w * w);
    factor = (w >= s ? asin(s / r) : acos(w / r)) / s;
  }
  return v * T(2.0 * factor);
}

template <class T>
Mat3<T> skew3(const Vec3<T>& w) {
  Mat3<T> W;
  W << T(0.0), -w(2), w(1), w(2), T(0.0), -w(0), -w(1), w(0), T(0.0);
  return W;
}

/// Rest data of one element.
struct BeamElementRest {
  double length_m = 0.0;
  Eigen::Matrix3d R0 = Eigen::Matrix3d::Identity();  ///< rest frame, column 0 along the beam
};

/// The element's deformation in its corotated frame Rr: stretch and the nodes' local rotations.
template <class T>
struct BeamLocalDeformation {
  T stretch{};
  Vec3<T> theta1;  ///< (twist, bending about e2, bending about e3) at node 1
  Vec3<T> theta2;  ///< the same at node 2
  Mat3<T> frame;   ///< Rr = (e1, e2, e3) in the world frame
};

template <class T>
BeamLocalDeformation<T> beam_local_deformation(const BeamElementRest& rest, const Vec3<T>& x1,
                                               const Mat3<T>& R1, const Vec3<T>& x2,
                                               const Mat3<T>& R2) {
  using std::sqrt;
  const Vec3<T> chord = x2 - x1;
  const T length = sqrt(chord.squaredNorm());
  const Vec3<T> e1 = chord / length;
  const Mat3<T> triad1 = R1 * rest.R0.template cast<T>();
  const Mat3<T> triad2 = R2 * rest.R0.template cast<T>();
  const Vec3<T> q = (triad1.col(1) + triad2.col(1)) * T(0.5);
  Vec3<T> e3 = e1.cross(q);
  e3 /= sqrt(e3.squaredNorm());
  const Vec3<T> e2 = e3.cross(e1);
  Mat3<T> Rr;
  Rr << e1, e2, e3;
  return {length - rest.length_m, log_rotation<T>(Rr.transpose() * triad1),
          log_rotation<T>(Rr.transpose() * triad2), Rr};
}

/// Energy for node positions x1, x2 and rotations R1, R2 (J).
template <class T>
T beam_energy(const BeamSection& section, const BeamElementRest& rest, const Vec3<T>& x1,
              const Mat3<T>& R1, const Vec3<T>& x2, const Mat3<T>& R2) {
  const BeamLocalDeformation<T> local = beam_local_deformation(rest, x1, R1, x2, R2);
  const Vec3<T>& theta1 = local.theta1;
  const Vec3<T>& theta2 = local.theta2;
  const double L0 = rest.length_m;
  const double EA = section.young_modulus_Pa * section.area_m2;
  const double GJ = section.shear_modulus_Pa * section.polar_moment_m4;
  const double EI = section.young_modulus_Pa * section.second_moment_m4;
  const T& stretch = local.stretch;
  const T twist = theta2(0) - theta1(0);
  T energy = 0.5 * EA / L0 * stretch * stretch + 0.5 * GJ / L0 * twist * twist;
  for (int axis = 1; axis <= 2; ++axis) {
    energy += EI / L0 *
              (2.0 * theta1(axis) * theta1(axis) + 2.0 * theta1(axis) * theta2(axis) +
               2.0 * theta2(axis) * theta2(axis));
  }
  return energy;
}

}  // namespace needlesteer::fem
