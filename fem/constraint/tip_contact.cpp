#include "fem/constraint/tip_contact.hpp"

#include <cmath>

namespace needlesteer::fem {

std::optional<TipContact> detect_tip_contact(const BoundarySurface& surface,
                                             const SurfaceLocator& locator,
                                             const Eigen::Matrix3Xd& x_gel,
                                             const Eigen::Vector3d& tip, double alarm_m) {
  TipContact contact;
  contact.surface = locator.closest(tip);
  contact.triangle = surface.triangles[contact.surface.triangle];
  contact.normal_W =
      smooth_normal(surface, x_gel, contact.surface.triangle, contact.surface.barycentric);
  contact.gap_m = contact.normal_W.dot(tip - contact.surface.point);
  if (contact.gap_m >= alarm_m) {
    return std::nullopt;
  }
  return contact;
}

std::pair<Eigen::Vector3d, Eigen::Vector3d> tangent_basis(const Eigen::Vector3d& n) {
  // Cross with the world axis least aligned with n: well conditioned for any n.
  Eigen::Index axis = 0;
  n.cwiseAbs().minCoeff(&axis);
  const Eigen::Vector3d t1 = n.cross(Eigen::Vector3d::Unit(axis)).normalized();
  return {t1, n.cross(t1)};
}

void add_tip_contact(ConstraintRows& rows, int id, const TipContact& contact, int tip_node,
                     double friction) {
  rows.begin(id, ConstraintKind::tip_contact);
  ConstraintBlock law;
  law.kind = BlockKind::contact;
  law.friction = friction;
  rows.begin_block(law);
  PointWeights needle;
  needle.count = 1;
  needle.nodes[0] = tip_node;
  needle.weights[0] = 1.0;
  PointWeights gel;
  gel.count = 3;
  for (int k = 0; k < 3; ++k) {
    gel.nodes[k] = contact.triangle[k];
    gel.weights[k] = contact.surface.barycentric[k];
  }
  const auto [t1, t2] = tangent_basis(contact.normal_W);
  rows.add_point_row(contact.normal_W, needle, gel, contact.gap_m);
  rows.add_point_row(t1, needle, gel, 0.0);
  rows.add_point_row(t2, needle, gel, 0.0);
}

}  // namespace needlesteer::fem
