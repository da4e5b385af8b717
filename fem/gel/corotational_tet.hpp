#pragma once
// Corotational linear tetrahedron (paper eq. 1): K_e = R_e (V B^T D B) R_e^T with the element
// rotation R_e from the polar decomposition of the deformation gradient, and internal force
// f_e = R_e K0_e (R_e^T x_e - X_e). All functions are allocation-free (fixed-size Eigen), so the
// control and worker threads may call them.
#include <array>

#include <Eigen/Core>

namespace needlesteer::fem {

using TetVector = Eigen::Matrix<double, 12, 1>;  ///< node-major: (x0, y0, z0, x1, ...)
using TetMatrix = Eigen::Matrix<double, 12, 12>;

/// Lame parameters from Young's modulus and Poisson's ratio.
struct Lame {
  double lambda = 0.0;
  double mu = 0.0;
  static Lame from_young_poisson(double young_modulus_Pa, double poisson_ratio);
};

/// What the rest configuration fixes: shape-function gradients and volume.
struct TetRestShape {
  std::array<Eigen::Vector3d, 4> grad_N;  ///< gradients of the 4 linear shape functions (1/m)
  double volume_m3 = 0.0;
  Eigen::Matrix3d Dm_inv;  ///< inverse of the rest edge matrix [X1-X0, X2-X0, X3-X0]
};

/// Requires a positively oriented, non-degenerate rest tetrahedron.
TetRestShape make_rest_shape(const std::array<Eigen::Vector3d, 4>& X);

/// F = Ds Dm^-1 for current node positions x.
Eigen::Matrix3d deformation_gradient(const TetRestShape& rest,
                                     const std::array<Eigen::Vector3d, 4>& x);

/// Rotation R of the polar decomposition F = R S, by SVD (a bounded Jacobi sweep on 3x3 in
/// Eigen). Inverted elements (det F < 0) get the proper rotation nearest to F, with the
/// smallest singular value negated (Irving et al. 2004); a flat element still gets a rotation.
Eigen::Matrix3d polar_rotation(const Eigen::Matrix3d& F);

/// Internal force f = R K0 (R^T x - X): the gradient of the corotated linear energy.
TetVector internal_force(const TetRestShape& rest, const Lame& lame, const Eigen::Matrix3d& R,
                         const Eigen::Matrix3d& F);

/// The paper's stiffness R K0 R^T (eq. 1), which treats R as constant.
TetMatrix corotated_stiffness(const TetRestShape& rest, const Lame& lame, const Eigen::Matrix3d& R);

/// Consistent tangent d f / d x: eq. (1) plus the terms from the rotation's derivative
/// (dR = R [w]x, w = (tr(S) I - S)^-1 vee(R^T dF - dF^T R)). Where tr(S) I - S is near singular
/// (a flat or inverted element) those terms are dropped and eq. (1) is returned.
TetMatrix consistent_stiffness(const TetRestShape& rest, const Lame& lame, const Eigen::Matrix3d& R,
                               const Eigen::Matrix3d& F);

}  // namespace needlesteer::fem
