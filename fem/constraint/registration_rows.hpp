#pragma once
// The rows that register the model to measurements (ARCHITECTURE.md section 5b): a measured
// point pulls its model point through bilateral rows,
//     tip     delta_k = t_k . (x_tip - p_target)       on the needle's tip node, t_1, t_2 across
//                                                     the tip's axis (along it the steel needle
//                                                     does not stretch: no force there explains
//                                                     an offset, and one would buckle it);
//     marker  delta_k = e_k . (p_target - x_marker)    on a material point of the gel, along the
//                                                     world axes;
// solved with chi, phi and psi, so that the whole model (needle bent, gel deformed, anchors
// slipping or not) agrees with the measured positions, and held as fixed forces by the inverse
// step's other solves (fem/inverse/inverse_step.hpp). The targets are the measurements weighed by
// their noise against the model's prediction (fem/inverse/registration.hpp): the noise sets how far
// a target lies towards the measurement, not the rows' stiffness (a row's compliance would weigh
// the noise against the point's own compliance W, which the anchors around it make another).
#include <array>
#include <optional>

#include <Eigen/Core>

#include "fem/constraint/constraint_rows.hpp"
#include "fem/constraint/sliding_anchor.hpp"
#include "fem/mesh/tet_mesh.hpp"

namespace needlesteer::fem {

/// Where this step's measurements put the model's points (in W); nothing: no registration rows.
struct RegistrationTargets {
  std::optional<Eigen::Vector3d> p_WTip;
  int marker_count = 0;  ///< markers[0, marker_count) are the gel's tracked material points
  std::array<Anchor, kMaxMarkers> markers{};
  std::array<std::optional<Eigen::Vector3d>, kMaxMarkers> p_WMarker{};

  [[nodiscard]] bool any() const;
  /// No targets (the markers' material points stay).
  void clear_targets();
};

/// Constraint ids of the registration rows: negative, never an anchor's.
inline constexpr int kTipRegistrationId = -1;
inline int marker_registration_id(int marker) { return -2 - marker; }
/// The marker of a constraint id (its inverse): negative for the tip's and every other id.
inline int registered_marker(int id) { return id <= kTipRegistrationId ? -2 - id : -1; }

/// Appends the rows of every target (the tip node's index is the needle's last; u_WTip its axis).
void add_registration_rows(ConstraintRows& rows, const RegistrationTargets& targets,
                           const TetMesh& mesh, const Eigen::Matrix3Xd& x_gel, int tip_node,
                           const Eigen::Vector3d& p_WTip, const Eigen::Vector3d& u_WTip);

}  // namespace needlesteer::fem
