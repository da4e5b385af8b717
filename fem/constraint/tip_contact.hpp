#pragma once
// phi (ARCHITECTURE.md section 1): the needle tip against the closest triangle of the gel's
// boundary before puncture. Rows (n, t1, t2) of one contact block: the normal gap
//     delta_n = n . (x_tip - x_surface)          (Signorini: delta_n >= 0, lambda_n >= 0)
// and the tangential slips of this step (delta_t = 0 at the start of the step), with Coulomb
// friction mu_s on the tangential multipliers. x_surface interpolates the triangle's nodes, so
// H has the tip's 3 translation dofs and the 9 dofs of the triangle.
#include <optional>

#include "fem/constraint/constraint_rows.hpp"
#include "fem/mesh/spatial_queries.hpp"

namespace needlesteer::fem {

struct TipContact {
  SurfacePoint surface;      ///< closest point of the deformed boundary
  Triangle triangle{};       ///< its nodes
  Eigen::Vector3d normal_W;  ///< outward unit normal there (smooth_normal of the deformed surface)
  double gap_m = 0.0;        ///< signed: negative when the tip is inside
};

/// The tip's closest boundary point when the signed gap is below alarm_m (the proximity
/// detection of the paper's step 2), none otherwise.
std::optional<TipContact> detect_tip_contact(const BoundarySurface& surface,
                                             const SurfaceLocator& locator,
                                             const Eigen::Matrix3Xd& x_gel,
                                             const Eigen::Vector3d& tip, double alarm_m);

/// Appends phi's contact block (3 rows) for the needle's tip node.
void add_tip_contact(ConstraintRows& rows, int id, const TipContact& contact, int tip_node,
                     double friction);

/// Two unit vectors completing n to a right-handed orthonormal frame (n, t1, t2).
std::pair<Eigen::Vector3d, Eigen::Vector3d> tangent_basis(const Eigen::Vector3d& n);

}  // namespace needlesteer::fem
