#include "fem/needle/corotational_beam.hpp"

#include <algorithm>
#include <array>

#include <Eigen/Geometry>

#include "fem/needle/rotation_jacobian.hpp"

// The consistent tangent in closed form (after Battini & Pacoste 2002, section 3, and Crisfield,
// vol. 2, chapter 17), in 9 reduced coordinates r = (chord change, spin 1, spin 2): the energy
// depends on the positions only through the chord x2 - x1. With the local deformation
// d = (stretch, theta1, theta2) and its local force f = K_l d (the linear beam of beam_energy.hpp),
//   g_r = B^T f,                  B = dd/dr,
//   K_r = B^T K_l B + K_geo,      K_geo = d(B^T)/dr f at fixed f (the geometric stiffness),
// where, for a spin phi_i = Rr^T s_i - w of node i relative to the corotated frame (w its spin in
// its own axes), d theta_i = J^-1(theta_i) phi_i (rotation_jacobian.hpp), and w follows from the
// frame's definition: e1 along the chord, e3 normal to the mean second axis q of the nodes' triads:
//   w1 = (e3 . dq) / q2 - (q1 / q2) (e3 . dc) / l,   w2 = -(e3 . dc) / l,   w3 = (e2 . dc) / l.
// K is d g / d(displacements, spins) with the state moved by the spins, as the Newton solver uses.

namespace needlesteer::fem {

namespace {

using Row = Eigen::Matrix<double, 1, kBeamReduced>;
using Rows3 = Eigen::Matrix<double, 3, kBeamReduced>;
using ReducedVector = Eigen::Matrix<double, kBeamReduced, 1>;
using ReducedMatrix = Eigen::Matrix<double, kBeamReduced, kBeamReduced>;
using LocalVector = Eigen::Matrix<double, 7, 1>;  // (stretch, theta1, theta2)
using LocalMatrix = Eigen::Matrix<double, 7, 7>;
using Eigen::Matrix3d;
using Eigen::Vector3d;

// d(spin of node i)/dr: the selection of its three reduced coordinates.
Rows3 node_spin(int node) {
  Rows3 E = Rows3::Zero();
  E.block<3, 3>(0, 3 + 3 * node).setIdentity();
  return E;
}

// The element's corotated frame and the first derivatives of its local deformation.
struct Kinematics {
  BeamLocalDeformation<double> local;
  std::array<Vector3d, 2> t;  // the nodes' second triad axes (world)
  Vector3d q;                 // their mean
  double length = 0.0;
  double q1 = 0.0;   // q . e1
  double q2 = 0.0;   // q . e2
  Rows3 frame_spin;  // w: the corotated frame's spin in its own axes
  Row d_stretch;
  std::array<Rows3, 2> d_theta;
  std::array<Matrix3d, 2> jacobian_inverse;  // J^-1(theta_i)
};

Kinematics kinematics(const BeamElementRest& rest, const BeamNodeState& n1,
                      const BeamNodeState& n2) {
  Kinematics k;
  k.local = beam_local_deformation<double>(rest, n1.x, n1.R, n2.x, n2.R);
  const Matrix3d& Rr = k.local.frame;
  const Vector3d e1 = Rr.col(0);
  const Vector3d e2 = Rr.col(1);
  const Vector3d e3 = Rr.col(2);
  k.length = (n2.x - n1.x).norm();
  k.t = {n1.R * rest.R0.col(1), n2.R * rest.R0.col(1)};
  k.q = 0.5 * (k.t[0] + k.t[1]);
  k.q1 = k.q.dot(e1);
  k.q2 = k.q.dot(e2);
  const double l = k.length;
  k.frame_spin.setZero();
  k.frame_spin.block<1, 3>(0, 0) = -(k.q1 / k.q2) / l * e3.transpose();
  for (int node = 0; node < 2; ++node) {
    const auto i = static_cast<std::size_t>(node);
    k.frame_spin.block<1, 3>(0, 3 + 3 * node) = k.t[i].cross(e3).transpose() / (2.0 * k.q2);
  }
  k.frame_spin.block<1, 3>(1, 0) = -e3.transpose() / l;
  k.frame_spin.block<1, 3>(2, 0) = e2.transpose() / l;
  k.d_stretch.setZero();
  k.d_stretch.head<3>() = e1.transpose();
  const std::array<Vector3d, 2> theta = {k.local.theta1, k.local.theta2};
  for (int node = 0; node < 2; ++node) {
    const auto i = static_cast<std::size_t>(node);
    k.jacobian_inverse[i] = inverse_left_jacobian(theta[i]);
    k.d_theta[i] = k.jacobian_inverse[i] * (Rr.transpose() * node_spin(node) - k.frame_spin);
  }
  return k;
}

Eigen::Matrix<double, 7, kBeamReduced> deformation_jacobian(const Kinematics& k) {
  Eigen::Matrix<double, 7, kBeamReduced> B;
  B << k.d_stretch, k.d_theta[0], k.d_theta[1];
  return B;
}

// The linear beam in the corotated frame: E = 1/2 d^T K_l d (beam_energy.hpp).
LocalMatrix local_stiffness(const BeamSection& section, const BeamElementRest& rest) {
  const double L0 = rest.length_m;
  const double EA = section.young_modulus_Pa * section.area_m2 / L0;
  const double GJ = section.shear_modulus_Pa * section.polar_moment_m4 / L0;
  const double EI = section.young_modulus_Pa * section.second_moment_m4 / L0;
  LocalMatrix K = LocalMatrix::Zero();
  K(0, 0) = EA;
  K(1, 1) = K(4, 4) = GJ;
  K(1, 4) = K(4, 1) = -GJ;
  for (int axis = 1; axis <= 2; ++axis) {
    K(1 + axis, 1 + axis) = K(4 + axis, 4 + axis) = 4.0 * EI;
    K(1 + axis, 4 + axis) = K(4 + axis, 1 + axis) = 2.0 * EI;
  }
  return K;
}

LocalVector local_deformation(const Kinematics& k) {
  LocalVector d;
  d << k.local.stretch, k.local.theta1, k.local.theta2;
  return d;
}

// d(B^T f)/dr at fixed f = (N, m1, m2). B^T f = N d_stretch^T + sum_i E_i^T Rr mu_i - w^T M, with
// mu_i = J^-T(theta_i) m_i and M = mu_1 + mu_2; each factor's derivative in turn.
ReducedMatrix geometric_stiffness(const Kinematics& k, const LocalVector& f) {
  const Matrix3d& Rr = k.local.frame;
  const Vector3d e1 = Rr.col(0);
  const Vector3d e2 = Rr.col(1);
  const Vector3d e3 = Rr.col(2);
  const double l = k.length;
  const double eta = k.q1 / k.q2;
  const Rows3 world_spin = Rr * k.frame_spin;
  const auto d_axis = [&](const Vector3d& e) -> Rows3 { return -skew3<double>(e) * world_spin; };
  const Rows3 de1 = d_axis(e1);
  const Rows3 de2 = d_axis(e2);
  const Rows3 de3 = d_axis(e3);
  const Row& dl = k.d_stretch;
  const std::array<Rows3, 2> dt = {-skew3<double>(k.t[0]) * node_spin(0),
                                   -skew3<double>(k.t[1]) * node_spin(1)};
  const Rows3 dq = 0.5 * (dt[0] + dt[1]);
  const Row dq1 = k.q.transpose() * de1 + e1.transpose() * dq;
  const Row dq2 = k.q.transpose() * de2 + e2.transpose() * dq;
  const Row deta = (dq1 - eta * dq2) / k.q2;

  const std::array<Vector3d, 2> theta = {k.local.theta1, k.local.theta2};
  const std::array<Vector3d, 2> m = {f.segment<3>(1), f.segment<3>(4)};
  ReducedMatrix K = ReducedMatrix::Zero();
  K.topRows<3>() += f(0) * de1;  // N d_stretch^T: e1 turns with the chord
  Vector3d M = Vector3d::Zero();
  Rows3 dM = Rows3::Zero();
  for (int node = 0; node < 2; ++node) {
    const auto i = static_cast<std::size_t>(node);
    const Vector3d mu = k.jacobian_inverse[i].transpose() * m[i];
    const Rows3 dmu = inverse_left_jacobian_transpose_derivative(theta[i], m[i]) * k.d_theta[i];
    K.middleRows<3>(3 + 3 * node) += -skew3<double>(Rr * mu) * world_spin + Rr * dmu;
    M += mu;
    dM += dmu;
  }
  K -= k.frame_spin.transpose() * dM;
  // The rows of w (as columns w_0, w_1, w_2 of w^T), differentiated, weighted by M.
  Eigen::Matrix<double, kBeamReduced, kBeamReduced> dw0 = ReducedMatrix::Zero();
  dw0.topRows<3>() = -(e3 * deta + eta * de3) / l + eta / (l * l) * e3 * dl;
  for (int node = 0; node < 2; ++node) {
    const auto i = static_cast<std::size_t>(node);
    dw0.middleRows<3>(3 + 3 * node) =
        -k.t[i].cross(e3) * dq2 / (2.0 * k.q2 * k.q2) +
        (-skew3<double>(e3) * dt[i] + skew3<double>(k.t[i]) * de3) / (2.0 * k.q2);
  }
  K -= M(0) * dw0;
  K.topRows<3>() -= M(1) * (-de3 / l + e3 * dl / (l * l));
  K.topRows<3>() -= M(2) * (de2 / l - e2 * dl / (l * l));
  return K;
}

}  // namespace

const BeamReduction& beam_reduction() {
  static const BeamReduction P = [] {
    BeamReduction reduction = BeamReduction::Zero();
    reduction.block<3, 3>(0, 0) = -Matrix3d::Identity();
    reduction.block<3, 3>(0, 6) = Matrix3d::Identity();
    reduction.block<3, 3>(3, 3) = Matrix3d::Identity();
    reduction.block<3, 3>(6, 9) = Matrix3d::Identity();
    return reduction;
  }();
  return P;
}

double beam_element_energy(const BeamSection& section, const BeamElementRest& rest,
                           const BeamNodeState& n1, const BeamNodeState& n2) {
  return beam_energy<double>(section, rest, n1.x, n1.R, n2.x, n2.R);
}

double beam_element_max_curvature(const BeamElementRest& rest, const BeamNodeState& n1,
                                  const BeamNodeState& n2) {
  const BeamLocalDeformation<double> local = beam_local_deformation(rest, n1.x, n1.R, n2.x, n2.R);
  const Eigen::Vector2d a = local.theta1.tail<2>();
  const Eigen::Vector2d b = local.theta2.tail<2>();
  return std::max((4.0 * a + 2.0 * b).norm(), (2.0 * a + 4.0 * b).norm()) / rest.length_m;
}

BeamVector beam_element_force(const BeamSection& section, const BeamElementRest& rest,
                              const BeamNodeState& n1, const BeamNodeState& n2) {
  const Kinematics k = kinematics(rest, n1, n2);
  const LocalVector f = local_stiffness(section, rest) * local_deformation(k);
  return beam_reduction().transpose() * (deformation_jacobian(k).transpose() * f);
}

void beam_element_tangent(const BeamSection& section, const BeamElementRest& rest,
                          const BeamNodeState& n1, const BeamNodeState& n2, BeamVector& g,
                          BeamMatrix& K) {
  const Kinematics k = kinematics(rest, n1, n2);
  const LocalMatrix K_l = local_stiffness(section, rest);
  const LocalVector f = K_l * local_deformation(k);
  const Eigen::Matrix<double, 7, kBeamReduced> B = deformation_jacobian(k);
  const ReducedMatrix K_r = B.transpose() * K_l * B + geometric_stiffness(k, f);
  g = beam_reduction().transpose() * (B.transpose() * f);
  K = beam_reduction().transpose() * K_r * beam_reduction();
}

Eigen::Matrix3d rotate_by_spin(const Eigen::Vector3d& spin, const Eigen::Matrix3d& R) {
  const double angle = spin.norm();
  if (angle < 1e-300) {
    return R;
  }
  return Eigen::AngleAxisd(angle, spin / angle).toRotationMatrix() * R;
}

}  // namespace needlesteer::fem
