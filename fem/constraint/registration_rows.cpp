#include "fem/constraint/registration_rows.hpp"

#include "fem/constraint/tip_contact.hpp"

namespace needlesteer::fem {

bool RegistrationTargets::any() const {
  if (p_WTip) {
    return true;
  }
  for (int i = 0; i < marker_count; ++i) {
    if (p_WMarker[static_cast<std::size_t>(i)]) {
      return true;
    }
  }
  return false;
}

void RegistrationTargets::clear_targets() {
  p_WTip.reset();
  for (std::optional<Eigen::Vector3d>& p : p_WMarker) {
    p.reset();
  }
}

namespace {

// One bilateral row per direction: delta = d . (x_needle - x_gel) + d . violation.
template <int Rows>
void add_point_rows(ConstraintRows& rows, int id,
                    const std::array<Eigen::Vector3d, Rows>& directions, const PointWeights& needle,
                    const PointWeights& gel, const Eigen::Vector3d& violation) {
  rows.begin(id, ConstraintKind::registration);
  rows.begin_block(ConstraintBlock{});  // bilateral
  for (const Eigen::Vector3d& d : directions) {
    rows.add_point_row(d, needle, gel, d.dot(violation));
  }
}

}  // namespace

void add_registration_rows(ConstraintRows& rows, const RegistrationTargets& targets,
                           const TetMesh& mesh, const Eigen::Matrix3Xd& x_gel, int tip_node,
                           const Eigen::Vector3d& p_WTip, const Eigen::Vector3d& u_WTip) {
  if (targets.p_WTip) {
    PointWeights tip;
    tip.count = 1;
    tip.nodes[0] = tip_node;
    tip.weights[0] = 1.0;
    const auto [t1, t2] = tangent_basis(u_WTip);
    add_point_rows<2>(rows, kTipRegistrationId, {t1, t2}, tip, {}, p_WTip - *targets.p_WTip);
  }
  for (int i = 0; i < targets.marker_count; ++i) {
    const auto at = static_cast<std::size_t>(i);
    if (!targets.p_WMarker[at]) {
      continue;
    }
    const Anchor& marker = targets.markers[at];
    PointWeights gel;
    gel.count = 4;
    for (int k = 0; k < 4; ++k) {
      gel.nodes[static_cast<std::size_t>(k)] = mesh.tets[marker.tet][static_cast<std::size_t>(k)];
      gel.weights[static_cast<std::size_t>(k)] = marker.barycentric[k];
    }
    add_point_rows<3>(
        rows, marker_registration_id(i),
        {Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ()}, {}, gel,
        *targets.p_WMarker[at] - anchor_position(mesh, x_gel, marker));
  }
}

}  // namespace needlesteer::fem
