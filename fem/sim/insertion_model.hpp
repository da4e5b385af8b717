#pragma once
// The forward insertion simulation of the paper's section III as a Model / Data pair
// (ARCHITECTURE.md section 7): InsertionModel is built once from a scenario and never changes;
// InsertionData holds the state (needle, gel, contact phase, anchors) and every buffer a step
// needs. Everything is in the world frame W: the gel's nodes are its rest positions carried by
// X_WG (corotational elements do not mind the rigid placement).
#include <optional>
#include <utility>
#include <vector>

#include "fem/constraint/constraint_rows.hpp"
#include "fem/constraint/registration_rows.hpp"
#include "fem/constraint/sliding_anchor.hpp"
#include "fem/constraint/tip_contact.hpp"
#include "fem/gel/gel_model.hpp"
#include "fem/needle/block_tridiagonal.hpp"
#include "fem/needle/needle_model.hpp"
#include "fem/sim/gel_row_columns.hpp"
#include "fem/sim/gel_tangent.hpp"
#include "fem/sim/insertion_parameters.hpp"
#include "robot/serial_chain.hpp"

namespace needlesteer::fem {

struct GelLinearization;

struct InsertionOptions {
  /// The tip-surface contact phi is built when the signed gap is below this (m): larger than one
  /// step's advance, so a contact is never missed.
  double contact_alarm_m = 0.002;
  /// Gauss-Seidel converges slowly on the anchors' lateral rows, which the stiff needle couples.
  NlcpOptions nlcp{.max_iterations = 2000};
  /// Gel tangent of the linearised step; consistent falls back to eq. (1) where not positive
  /// definite.
  Tangent gel_tangent = Tangent::consistent;
};

struct InsertionModel {
  GelModel gel;  ///< mesh and Dirichlet conditions in G
  BoundarySurface surface;
  Eigen::Matrix3Xd gel_rest_W;  ///< rest positions in W
  NeedleModel needle;           ///< at rest at the start pose's needle base
  robot::SerialChain chain = robot::SerialChain::rv1a();
  Eigen::Isometry3d X_WR = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d X_EB = Eigen::Isometry3d::Identity();
  InteractionParameters interaction;
  double needle_yield_stress_Pa = 0.0;
  Eigen::Vector3d p_WEntry = Eigen::Vector3d::Zero();  ///< entry point at rest
  Eigen::Vector3d u_WPath = Eigen::Vector3d::UnitZ();  ///< path's first tangent
  /// Stiffness added to the base node's block of the needle tangent: a free needle's tangent is
  /// singular (6 rigid modes) and chi holds the base instead. chi prescribes the base's motion
  /// exactly, so this block changes only chi's multiplier, never the motion of the other nodes
  /// (a stiff "ghost beam", see make_insertion_model).
  BlockTridiagonal::Block base_stiffness = BlockTridiagonal::Block::Zero();
  InsertionOptions options;

  /// Needle base pose X_WB for joint positions q (rad).
  [[nodiscard]] Eigen::Isometry3d needle_base(const robot::JointVector& q_rad) const;
};

/// The gel material point under a tip contact: the surface triangle's owner tetrahedron with the
/// triangle's barycentric weights on its nodes (the entry anchor at the puncture).
Anchor contact_anchor(const InsertionModel& model, const TipContact& contact, int id);

/// How many anchors a needle of this length can hold at this anchor spacing (length / spacing + 1,
/// not rounded); make_insertion_model needs it at most kMaxAnchors (the constraint space's room).
double anchors_needed(double needle_length_m, double anchor_spacing_m);

/// Builds the model from its parameters and the gel mesh (in G), the needle placed at the start
/// pose. Throws std::invalid_argument when the needle would hold more anchors than kMaxAnchors.
InsertionModel make_insertion_model(const InsertionParameters& parameters, TetMesh mesh,
                                    const InsertionOptions& options = {});

enum class ContactPhase {
  approach,   ///< the tip is away from the gel
  contact,    ///< the tip presses on the surface (phi active)
  punctured,  ///< the shaft slides through anchors (psi)
};

/// Multipliers of last step by constraint id (world force and moment), for warm starts.
using ConstraintForces = std::vector<std::pair<int, Eigen::Matrix<double, 6, 1>>>;

struct InsertionData {
  // State.
  /// The robot's world W in the model's frame, where the model's gel is where the scenario put it
  /// (p_model = X_MW p_W). The identity, until the gel's tracked markers register the gel
  /// elsewhere before the needle touches it (fem/inverse/gel_pose.hpp): the model then keeps its
  /// gel and places the robot, whose every reading is in W, through this.
  Eigen::Isometry3d X_MW = Eigen::Isometry3d::Identity();
  NeedleState needle;
  NeedleState needle_next;      ///< the needle a step would leave, checked before it is committed
  Eigen::Matrix3Xd x_gel;       ///< gel node positions in W
  std::vector<Anchor> anchors;  ///< in creation order: the entry anchor first
  ContactPhase phase = ContactPhase::approach;
  int next_anchor_id = 2;          ///< 0 is chi, 1 is phi
  ConstraintForces forces;         ///< last step's multipliers
  double inserted_length_m = 0.0;  ///< shaft beyond the shallowest anchor, after the last step
  int steps = 0;
  int held_blocks_from = 0;  ///< the registration's blocks start here (RegistrationTargets)
  /// The gel's compliance against its scenario's (1 / the stiffness factor of an online estimate,
  /// runtime/measurement_feedback.hpp): E scales the gel's tangent and internal forces alike, so
  /// its free motion is unchanged and its compliance, and the motion of the constraint forces,
  /// scale by this (W_gel, K_v^-1 H_v^T lambda).
  double gel_compliance_scale = 1.0;

  // Linearisation (free motion).
  /// The async mode's gel linearisation the next step uses (the compliance worker's newest);
  /// null: the step linearises the gel itself (sync).
  const GelLinearization* gel_linearization = nullptr;
  GelTangent gel_tangent;       ///< sync only
  Eigen::VectorXd dx_gel_free;  ///< free motion over the gel's free dofs
  Eigen::VectorXd dx_gel_all;   ///< the same over all gel dofs (fixed ones 0)
  BlockTridiagonal K_needle;
  Eigen::VectorXd g_needle;
  Eigen::VectorXd dx_needle_free;
  Eigen::VectorXd dx_needle;  ///< free plus corrective motion (6 per node)
  Eigen::VectorXd dx_gel;     ///< the same over the gel's free dofs

  // Constraints (collision detection, compliance, solve).
  TetLocator rest_locator;         ///< on the gel at rest: where new anchors are (locate_deformed)
  SurfaceLocator surface_locator;  ///< on the deformed surface, rebuilt in place each step
  std::optional<TipContact> contact;
  ConstraintRows rows;
  /// Where the measurements put the model this step (set by the caller before it; none: open
  /// loop). Their rows come last, after the first `held_blocks_from` blocks.
  RegistrationTargets registration;
  ComplianceWorkspace needle_workspace;
  ComplianceWorkspace gel_workspace;  ///< sync: X over every free dof
  GelRowColumns gel_row_columns;      ///< async: X by the rows' points (gel_linearization.hpp)
  ConstraintMatrix W;
  ConstraintMatrix W_gel;
  ConstraintVector delta_free;
  ConstraintVector lambda;
  ConstraintVector delta;

  explicit InsertionData(const InsertionModel& model);
};

/// The needle base pose for joints q in the model's frame: model.needle_base(q) carried by
/// data.X_MW.
Eigen::Isometry3d needle_base(const InsertionModel& model, const InsertionData& data,
                              const robot::JointVector& q_rad);

}  // namespace needlesteer::fem
