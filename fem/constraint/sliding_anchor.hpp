#pragma once
// psi (ARCHITECTURE.md section 1): a sliding anchor, a material point of the gel (a tetrahedron
// and barycentric coordinates: it moves with the tissue, no remeshing) paired with the closest
// point of the needle shaft, re-projected every step. Rows, with tau the shaft tangent there and
// (t1, t2) perpendicular to it:
//     lateral  delta_k = t_k . (x_shaft - x_anchor), bilateral: the shaft passes through the
//     anchor; axial    delta_a = tau . (motion of x_shaft - motion of x_anchor) this step, a
//     bounded row
//              |lambda_a| <= mu_n: the tissue sticks to the shaft below the threshold and slips
//              at it (the friction the shaft meets along the cut).
// x_shaft interpolates the two nodes of the beam it lies on (linear, as the element's chord).
#include "fem/constraint/constraint_rows.hpp"
#include "fem/mesh/tet_mesh.hpp"
#include "fem/needle/needle_model.hpp"

namespace needlesteer::fem {

struct Anchor {
  int id = 0;
  std::size_t tet = 0;
  Eigen::Vector4d barycentric = Eigen::Vector4d::Zero();
};

/// The closest point of the needle's polyline to a point.
struct ShaftPoint {
  int element = 0;  ///< the beam it lies on (nodes element, element + 1)
  double xi = 0.0;  ///< position along that beam, [0, 1]
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  Eigen::Vector3d tangent_W = Eigen::Vector3d::UnitZ();  ///< unit, towards the tip
  double arc_length_m = 0.0;  ///< from the base, at the rest length of the beams
  double distance_m = 0.0;
};

ShaftPoint closest_shaft_point(const NeedleModel& model, const NeedleState& state,
                               const Eigen::Vector3d& p);

/// The anchor's current position (the material point at the gel's positions x_gel).
Eigen::Vector3d anchor_position(const TetMesh& mesh, const Eigen::Matrix3Xd& x_gel,
                                const Anchor& anchor);

/// True when the needle no longer passes through the anchor: the anchor lies beyond the tip (the
/// needle was pulled back past it) or behind the base.
bool anchor_left_behind(const NeedleModel& model, const ShaftPoint& shaft,
                        const Eigen::Vector3d& p_anchor);

/// Appends psi's two blocks: 2 bilateral lateral rows and the bounded axial row.
void add_sliding_anchor(ConstraintRows& rows, const Anchor& anchor, const TetMesh& mesh,
                        const Eigen::Vector3d& p_anchor, const ShaftPoint& shaft,
                        double axial_threshold_N);

}  // namespace needlesteer::fem
