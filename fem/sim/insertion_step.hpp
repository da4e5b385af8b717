#pragma once
// One step of the forward simulation in the `sync` compliance mode (ARCHITECTURE.md section 2):
// the robot at q_robot, one linearised Newton step of the coupled equilibrium (paper eqs. 4-11)
// in the paper's five phases, everything recomputed:
//   FM  free motion x_free = K^-1 b for the needle (block-tridiagonal) and the gel (CHOLMOD);
//   CD  collision detection: chi, phi before puncture, psi after it (anchors added and removed);
//   CC  compliance W = H_n K_n^-1 H_n^T + H_v K_v^-1 H_v^T (eq. 10);
//   SC  the constraint solve W lambda = delta - H x_free (eq. 11), warm-started by constraint id,
//       and the corrective motion p = x_free + K^-1 H^T lambda;
// then the puncture switch: when phi's normal force reaches p_f the tip punctures and the entry
// point becomes the first anchor. Repeating the step with the robot still converges to the
// fully converged equilibrium of the same constrained problem (the paper's footnote 1).
#include "fem/sim/fault_text.hpp"
#include "fem/sim/insertion_model.hpp"

namespace needlesteer::fem {

struct PhaseTimes {
  double fm_ms = 0.0;
  double cd_ms = 0.0;
  double cc_ms = 0.0;
  double sc_ms = 0.0;
  [[nodiscard]] double total_ms() const { return fm_ms + cd_ms + cc_ms + sc_ms; }
};

struct StepReport {
  bool ok = true;
  FaultText fault;  ///< why the step failed (the state is then left as it was)
  PhaseTimes times;
  NlcpResult nlcp;
  int constraint_rows = 0;
  ContactPhase phase = ContactPhase::approach;  ///< after the step
  bool punctured_now = false;                   ///< the puncture happened in this step
  double contact_force_N = 0.0;                 ///< phi's normal multiplier (0 without contact)
  double shaft_friction_N = 0.0;                ///< axial force of all anchors resisting insertion
  int anchors = 0;
  Eigen::Vector3d p_WTip = Eigen::Vector3d::Zero();
  double tip_depth_m = 0.0;        ///< (tip - entry point at rest) . path tangent, signed
  double inserted_length_m = 0.0;  ///< shaft length beyond the shallowest anchor
  double gel_max_displacement_m = 0.0;
  double needle_max_deflection_m = 0.0;  ///< largest node distance from the base's axis
  double needle_max_stress_Pa = 0.0;     ///< largest bending stress (needle_max_bending_stress)
  /// Async: the largest distance (at rest) from a row's gel point to the linearisation's point
  /// whose compliance it borrowed (0 when every row's point had its own columns).
  double compliance_proxy_m = 0.0;
};

/// The forward step: linearize, solve_for_robot (warm-started by constraint id), commit.
StepReport step(const InsertionModel& model, InsertionData& data,
                const robot::JointVector& q_robot);

// The step in parts, for the inverse controller's extra constraint solves (paper eq. 14).

/// FM, CD and CC with the robot at q_robot: the linearisation (x_free, H, W) every constraint
/// solve of this step reuses; data.lambda gets the warm start. False (report.ok = false, with the
/// fault) when it cannot be built; the state is then unchanged.
bool linearize(const InsertionModel& model, InsertionData& data, const robot::JointVector& q_robot,
               StepReport& report);

/// What a constraint solve does with the registration rows (data.registration).
enum class Registration {
  solved,  ///< solved with the others: the model pulled onto the measurements
  held,    ///< their multipliers in lambda held as fixed forces (the motion the robot's makes)
};

/// The constraint solve (eq. 11) for the robot at q_robot, reusing the linearisation: only chi's
/// violation changes with the robot. lambda holds the warm start on entry and the multipliers on
/// exit; the committed state is not touched.
NlcpResult solve_for_robot(const InsertionModel& model, InsertionData& data,
                           const robot::JointVector& q_robot, ConstraintVector& lambda,
                           Registration registration);

/// A needle node, and a gel material point, as the corrective motion of lambda would leave them.
BeamNodeState corrected_node(const InsertionData& data, const ConstraintVector& lambda, int node);
Eigen::Vector3d corrected_point(const InsertionModel& model, const InsertionData& data,
                                const ConstraintVector& lambda, const Anchor& point);
/// The needle as the corrective motion of lambda would leave it (into `needle`, sized like
/// data.needle: no allocation), and its largest bending stress.
BendingStress corrected_bending_stress(const InsertionModel& model, const InsertionData& data,
                                       const ConstraintVector& lambda, NeedleState& needle);

/// Applies the corrective motion of data.lambda (the multipliers of the last solve_for_robot into
/// it), keeps them for the next warm start, then the puncture switch; fills the report.
bool commit(const InsertionModel& model, InsertionData& data, StepReport& report);

/// Largest distance of a needle node from the straight line of the base node's axis.
double needle_deflection(const NeedleModel& model, const NeedleState& state);

}  // namespace needlesteer::fem
