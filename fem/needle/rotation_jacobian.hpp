#pragma once
// The inverse left Jacobian of SO(3) and its derivative, for the corotational beam's consistent
// tangent (corotational_beam.cpp). For a rotation exp([theta]x) moved on the left by a small
// spin phi, log(exp([phi]x) exp([theta]x)) = theta + J^-1(theta) phi + O(phi^2), with
//   J^-1(theta) = I - 1/2 [theta]x + beta(t) [theta]x^2,  beta(t) = 1/t^2 - cot(t/2) / (2 t),
// t = |theta| (Battini & Pacoste 2002, the matrix T_s^-1; Crisfield, vol. 2, section 16.11).
#include <Eigen/Core>

namespace needlesteer::fem {

/// J^-1(theta).
Eigen::Matrix3d inverse_left_jacobian(const Eigen::Vector3d& theta);

/// d(J^-1(theta)^T m) / d(theta) for a fixed m: how a local moment m maps to the spins of the
/// element's nodes as the local rotation changes (the K_h part of the geometric stiffness).
Eigen::Matrix3d inverse_left_jacobian_transpose_derivative(const Eigen::Vector3d& theta,
                                                           const Eigen::Vector3d& m);

}  // namespace needlesteer::fem
