#include "fem/gel/corotational_tet.hpp"

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <Eigen/SVD>

namespace needlesteer::fem {

namespace {

// Linear isotropic stress for a small strain eps: sigma = 2 mu eps + lambda tr(eps) I.
Eigen::Matrix3d linear_stress(const Lame& lame, const Eigen::Matrix3d& eps) {
  return 2.0 * lame.mu * eps + lame.lambda * eps.trace() * Eigen::Matrix3d::Identity();
}

// Rest stiffness block K0_ab = V (lambda g_a g_b^T + mu g_b g_a^T + mu (g_a . g_b) I).
Eigen::Matrix3d rest_block(const TetRestShape& rest, const Lame& lame, int a, int b) {
  const Eigen::Vector3d& ga = rest.grad_N[static_cast<std::size_t>(a)];
  const Eigen::Vector3d& gb = rest.grad_N[static_cast<std::size_t>(b)];
  return rest.volume_m3 * (lame.lambda * ga * gb.transpose() + lame.mu * gb * ga.transpose() +
                           lame.mu * ga.dot(gb) * Eigen::Matrix3d::Identity());
}

Eigen::Vector3d vee_of_skew_part(const Eigen::Matrix3d& A) {
  // vee(A - A^T), the axial vector of twice the skew part of A.
  return {A(2, 1) - A(1, 2), A(0, 2) - A(2, 0), A(1, 0) - A(0, 1)};
}

Eigen::Matrix3d skew(const Eigen::Vector3d& w) {
  Eigen::Matrix3d W;
  W << 0, -w.z(), w.y(), w.z(), 0, -w.x(), -w.y(), w.x(), 0;
  return W;
}

}  // namespace

Lame Lame::from_young_poisson(double young_modulus_Pa, double poisson_ratio) {
  const double E = young_modulus_Pa;
  const double nu = poisson_ratio;
  return {E * nu / ((1.0 + nu) * (1.0 - 2.0 * nu)), E / (2.0 * (1.0 + nu))};
}

TetRestShape make_rest_shape(const std::array<Eigen::Vector3d, 4>& X) {
  TetRestShape rest;
  Eigen::Matrix3d Dm;
  Dm << X[1] - X[0], X[2] - X[0], X[3] - X[0];
  rest.Dm_inv = Dm.inverse();
  rest.volume_m3 = Dm.determinant() / 6.0;
  // Rows of Dm^-1 are the gradients of N1..N3; N0 = 1 - N1 - N2 - N3.
  for (int a = 1; a < 4; ++a) {
    rest.grad_N[static_cast<std::size_t>(a)] = rest.Dm_inv.row(a - 1).transpose();
  }
  rest.grad_N[0] = -(rest.grad_N[1] + rest.grad_N[2] + rest.grad_N[3]);
  return rest;
}

Eigen::Matrix3d deformation_gradient(const TetRestShape& rest,
                                     const std::array<Eigen::Vector3d, 4>& x) {
  Eigen::Matrix3d Ds;
  Ds << x[1] - x[0], x[2] - x[0], x[3] - x[0];
  return Ds * rest.Dm_inv;
}

Eigen::Matrix3d polar_rotation(const Eigen::Matrix3d& F) {
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(F, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d U = svd.matrixU();
  const Eigen::Matrix3d& V = svd.matrixV();
  if ((U * V.transpose()).determinant() < 0.0) {
    U.col(2) = -U.col(2);  // singular values are sorted: negate the smallest
  }
  return U * V.transpose();
}

TetVector internal_force(const TetRestShape& rest, const Lame& lame, const Eigen::Matrix3d& R,
                         const Eigen::Matrix3d& F) {
  // Small strain of the unrotated displacement R^T x - X.
  const Eigen::Matrix3d RtF = R.transpose() * F;
  const Eigen::Matrix3d eps = 0.5 * (RtF + RtF.transpose()) - Eigen::Matrix3d::Identity();
  const Eigen::Matrix3d R_sigma = R * linear_stress(lame, eps);
  TetVector f;
  for (int a = 0; a < 4; ++a) {
    f.segment<3>(3 * a) = rest.volume_m3 * R_sigma * rest.grad_N[static_cast<std::size_t>(a)];
  }
  return f;
}

TetMatrix corotated_stiffness(const TetRestShape& rest, const Lame& lame,
                              const Eigen::Matrix3d& R) {
  TetMatrix K;
  for (int a = 0; a < 4; ++a) {
    for (int b = 0; b < 4; ++b) {
      K.block<3, 3>(3 * a, 3 * b) = R * rest_block(rest, lame, a, b) * R.transpose();
    }
  }
  return K;
}

TetMatrix consistent_stiffness(const TetRestShape& rest, const Lame& lame, const Eigen::Matrix3d& R,
                               const Eigen::Matrix3d& F) {
  TetMatrix K = corotated_stiffness(rest, lame, R);
  const Eigen::Matrix3d S = R.transpose() * F;
  const Eigen::Matrix3d G = S.trace() * Eigen::Matrix3d::Identity() - S;
  const double scale = S.cwiseAbs().maxCoeff();
  if (std::abs(G.determinant()) < 1e-8 * scale * scale * scale) {
    return K;
  }
  const Eigen::Matrix3d G_inv = G.inverse();
  const Eigen::Matrix3d eps = 0.5 * (S + S.transpose()) - Eigen::Matrix3d::Identity();
  const Eigen::Matrix3d sigma = linear_stress(lame, eps);
  // f_a = V R sigma(R^T F) g_a. With dR = R W: df_a = V R [W sigma + dsigma] g_a, where
  // dsigma = sigma_lin(sym(R^T dF - W S)). Column by column over the 12 dofs.
  for (int b = 0; b < 4; ++b) {
    for (int i = 0; i < 3; ++i) {
      const Eigen::Matrix3d dF =
          Eigen::Vector3d::Unit(i) * rest.grad_N[static_cast<std::size_t>(b)].transpose();
      const Eigen::Matrix3d W = skew(G_inv * vee_of_skew_part(R.transpose() * dF));
      // eq. (1) already holds R sigma_lin(sym(R^T dF)) g_a; add the rotation terms only.
      const Eigen::Matrix3d WS = W * S;
      const Eigen::Matrix3d dsigma_rot = linear_stress(lame, -0.5 * (WS + WS.transpose()));
      const Eigen::Matrix3d dP = R * (W * sigma + dsigma_rot);
      for (int a = 0; a < 4; ++a) {
        K.block<3, 1>(3 * a, 3 * b + i) +=
            rest.volume_m3 * dP * rest.grad_N[static_cast<std::size_t>(a)];
      }
    }
  }
  return K;
}

}  // namespace needlesteer::fem
