#include "fem/constraint/sliding_anchor.hpp"

#include <algorithm>
#include <limits>

#include "fem/constraint/tip_contact.hpp"

namespace needlesteer::fem {

ShaftPoint closest_shaft_point(const NeedleModel& model, const NeedleState& state,
                               const Eigen::Vector3d& p) {
  ShaftPoint best;
  best.distance_m = std::numeric_limits<double>::infinity();
  const double h = model.length_m / static_cast<double>(model.elements.size());
  for (int e = 0; e + 1 < model.node_count(); ++e) {
    const Eigen::Vector3d& a = state.nodes[static_cast<std::size_t>(e)].x;
    const Eigen::Vector3d& b = state.nodes[static_cast<std::size_t>(e) + 1].x;
    const Eigen::Vector3d ab = b - a;
    const double xi = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
    const Eigen::Vector3d q = a + xi * ab;
    const double distance = (p - q).norm();
    if (distance < best.distance_m) {
      best = {e, xi, q, ab.normalized(), (e + xi) * h, distance};
    }
  }
  return best;
}

Eigen::Vector3d anchor_position(const TetMesh& mesh, const Eigen::Matrix3Xd& x_gel,
                                const Anchor& anchor) {
  const Tet& tet = mesh.tets[anchor.tet];
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  for (int k = 0; k < 4; ++k) {
    p += anchor.barycentric[k] * x_gel.col(tet[static_cast<std::size_t>(k)]);
  }
  return p;
}

bool anchor_left_behind(const NeedleModel& model, const ShaftPoint& shaft,
                        const Eigen::Vector3d& p_anchor) {
  // A micrometre beyond the end, far below one step's motion: an anchor just created at the tip
  // is not removed by rounding when the robot stops.
  constexpr double kBeyond_m = 1e-6;
  const double ahead = shaft.tangent_W.dot(p_anchor - shaft.point);
  const bool at_tip =
      shaft.element + 1 == static_cast<int>(model.elements.size()) && shaft.xi >= 1.0;
  const bool at_base = shaft.element == 0 && shaft.xi <= 0.0;
  return (at_tip && ahead > kBeyond_m) || (at_base && ahead < -kBeyond_m);
}

void add_sliding_anchor(ConstraintRows& rows, const Anchor& anchor, const TetMesh& mesh,
                        const Eigen::Vector3d& p_anchor, const ShaftPoint& shaft,
                        double axial_threshold_N) {
  PointWeights needle;
  needle.count = 2;
  needle.nodes = {shaft.element, shaft.element + 1, 0, 0};
  needle.weights = {1.0 - shaft.xi, shaft.xi, 0.0, 0.0};
  PointWeights gel;
  gel.count = 4;
  for (int k = 0; k < 4; ++k) {
    gel.nodes[static_cast<std::size_t>(k)] = mesh.tets[anchor.tet][static_cast<std::size_t>(k)];
    gel.weights[static_cast<std::size_t>(k)] = anchor.barycentric[k];
  }
  rows.begin(anchor.id, ConstraintKind::anchor);
  ConstraintBlock lateral;
  lateral.kind = BlockKind::bilateral;
  rows.begin_block(lateral);
  const Eigen::Vector3d offset = shaft.point - p_anchor;
  const auto [t1, t2] = tangent_basis(shaft.tangent_W);
  rows.add_point_row(t1, needle, gel, t1.dot(offset));
  rows.add_point_row(t2, needle, gel, t2.dot(offset));
  ConstraintBlock axial;
  axial.kind = BlockKind::bounded;
  axial.lower = -axial_threshold_N;
  axial.upper = axial_threshold_N;
  rows.begin_block(axial);
  // Re-projected: the closest shaft point has no axial offset; the row limits this step's slip.
  rows.add_point_row(shaft.tangent_W, needle, gel, 0.0);
}

}  // namespace needlesteer::fem
