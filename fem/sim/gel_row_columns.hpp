#pragma once
// The gel's compliance columns of a step's rows from a linearisation (async): column j of
// X = K_v^-1 H_gel^T is -G_p d_j, for row j's point p (the linearisation's nearest) and direction
// d_j (gel_linearization.hpp). Kept as (p, d_j): the step reads X only at its rows' own dofs (W),
// at a few points' dofs, and times lambda (the motion), so it never forms X over every free dof,
// which would cost O(free dofs x rows) a step and make the step grow with the mesh.
#include <array>

#include <Eigen/Core>

#include "fem/constraint/constraint_space.hpp"

namespace needlesteer::fem {

struct GelLinearization;

struct GelRowColumns {
  int rows = 0;
  std::array<int, kMaxConstraintRows> point{};  ///< the linearisation's point; -1: no gel point
  std::array<Eigen::Vector3d, kMaxConstraintRows> direction{};
  /// X(free_dof, :) lambda.
  [[nodiscard]] double row_times(const GelLinearization& linearization, int free_dof,
                                 const ConstraintVector& lambda) const;
  /// dx += scale X lambda, one pass over each point's columns.
  void add_motion(const GelLinearization& linearization, double scale,
                  const ConstraintVector& lambda, Eigen::VectorXd& dx) const;
};

}  // namespace needlesteer::fem
