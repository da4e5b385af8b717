#pragma once
// Vectors and matrices over the constraint rows of a step (multipliers lambda, violations delta,
// the compliance W): sized at run time up to a fixed largest row count and stored inline, so that
// a step whose constraints come and go (anchors made, removed, the tip contact) never allocates:
// the control step allocates nothing (ARCHITECTURE.md section 3).
#include <Eigen/Core>

namespace needlesteer::fem {

/// The most gel markers a measurement registers (fem/inverse/registration.hpp).
inline constexpr int kMaxMarkers = 8;
/// chi (6 rows) and phi (3), 3 for the tracked tip's registration and 3 per marker's, and 3 per
/// sliding anchor: 30 anchors.
inline constexpr int kMaxConstraintRows = 128;
inline constexpr int kMaxAnchors = (kMaxConstraintRows - 9 - 3 - 3 * kMaxMarkers) / 3;

using ConstraintVector =
    Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, kMaxConstraintRows, 1>;
using ConstraintMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor,
                                       kMaxConstraintRows, kMaxConstraintRows>;

}  // namespace needlesteer::fem
