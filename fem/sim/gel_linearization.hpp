#pragma once
// The gel's linearisation as the async compliance mode shares it (ARCHITECTURE.md section 2): the
// compliance worker computes it from a committed state, the control step uses the newest one.
//  - the free motion x_free = x_L + K_v(x_L)^-1 (-f_int(x_L)), as positions over the free dofs;
//  - the compliance columns G_p = K_v(x_L)^-1 B_p^T of the gel material points the constraints act
//    on (B_p interpolates the point from its tetrahedron's nodes): the anchors, the tip contact,
//    the registered markers (closed loop), the entry point, and the material points at the tip and
//    ahead of it along its axis over the request's lead, where the next anchors and the tip's
//    contact will be before a newer linearisation is in use (the worker works ahead).
// A constraint row r on point p with world direction d has H_r = -d^T B_p (constraint_rows.hpp),
// so its column K_v^-1 H_r^T = -G_p d and W_gel = H_gel X (eq. 10) need no solve with K_v, and
// the corrective motion x_free + X lambda is the quasi-static gel linearised about x_L under the
// total constraint forces lambda: an older linearisation changes the tangent, not the balance
// being solved. A row whose point has no columns (a constraint made since the linearisation)
// borrows those of the nearest point; the distance is reported (compliance_proxy_m).
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "fem/sim/gel_tangent.hpp"
#include "fem/sim/insertion_model.hpp"

namespace needlesteer::fem {

/// What the control step hands the worker after it commits.
struct LinearizationRequest {
  int step = 0;         ///< data.steps of the committed state
  double time_s = 0.0;  ///< when it was committed (the caller's clock)
  Eigen::Matrix3Xd x_gel;
  std::vector<Anchor> points;  ///< the anchors, the tip contact's and the markers' material points
  std::size_t max_points = 0;  ///< points' reserved capacity (more are left out)
  Eigen::Vector3d p_WTip = Eigen::Vector3d::Zero();
  Eigen::Vector3d u_WTip = Eigen::Vector3d::UnitZ();  ///< the tip's axis, pointing forward
  /// How far ahead of the tip to compute columns (m): one anchor spacing unless the caller knows
  /// better (runtime/compliance_source sizes it by the insertion's speed). fill_request keeps it.
  double lead_m = 0.0;

  /// Sized for the model, so that filling it allocates nothing (a copy loses the reserve: make
  /// each one with this constructor).
  explicit LinearizationRequest(const InsertionModel& model);
  LinearizationRequest() = default;
};

/// The request for a committed state (allocation-free within the reserved capacity).
void fill_request(const InsertionModel& model, const InsertionData& data, double time_s,
                  LinearizationRequest& request);

struct GelLinearization {
  std::uint64_t version = 0;  ///< 0: none yet
  int source_step = 0;        ///< the request's step and time
  double source_time_s = 0.0;
  double compute_s = 0.0;                            ///< how long the worker took
  Eigen::Vector3d p_WTip = Eigen::Vector3d::Zero();  ///< the needle's tip in the linearised state
  bool ok = false;
  FaultText fault;         ///< why not ok
  Eigen::VectorXd x_free;  ///< over the free dofs
  std::vector<Anchor> points;
  std::vector<Eigen::Vector3d> points_rest_W;  ///< their rest positions (matching rows to them)
  Eigen::MatrixXd columns;                     ///< free dofs x 3 per point: G_p
};

/// The worker's computation (allocates; never on the control thread).
class GelLinearizer {
 public:
  explicit GelLinearizer(const InsertionModel& model);
  /// The linearisation of the request's state into out, with the next version number.
  void compute(const InsertionModel& model, const LinearizationRequest& request,
               GelLinearization& out);

 private:
  GelTangent tangent_;
  Eigen::VectorXd dx_free_;
  Eigen::MatrixXd rhs_;
  std::optional<Anchor> entry_;
  std::uint64_t version_ = 0;
};

/// FM from a linearisation: dx_free = x_free - x_gel over the free dofs.
void gel_free_motion_from(const InsertionModel& model, const GelLinearization& linearization,
                          const Eigen::Matrix3Xd& x_gel, Eigen::VectorXd& dx_gel_free);

/// CC for the gel from a linearisation: the rows' columns of X = K_v^-1 H_gel^T from the points'
/// columns, and W_gel = H X over H's nonzeros (O(rows^2), whatever the mesh). Returns the largest
/// rest distance from a row's gel point to the point it borrowed (m).
double gel_compliance_from(const InsertionModel& model, const GelLinearization& linearization,
                           const ConstraintRows& rows, GelRowColumns& columns,
                           ConstraintMatrix& W_gel);

}  // namespace needlesteer::fem
