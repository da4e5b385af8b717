#include "fem/sim/insertion_step.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <span>
#include <string>
#include <utility>

#include "fem/constraint/base_constraint.hpp"
#include "fem/needle/needle_statics.hpp"
#include "fem/sim/gel_linearization.hpp"

namespace needlesteer::fem {

namespace {

using Clock = std::chrono::steady_clock;

// Milliseconds since `since`, which is moved on to now.
double lap_ms(Clock::time_point& since) {
  const Clock::time_point now = Clock::now();
  const double ms = std::chrono::duration<double, std::milli>(now - since).count();
  since = now;
  return ms;
}

constexpr int kBaseId = 0;
constexpr int kTipContactId = 1;

// FM, needle: x_free = K^-1 (-g) with the base node free (chi holds it) and regularised.
bool needle_free_motion(const InsertionModel& model, InsertionData& data, FaultText& fault) {
  assemble_needle_tangent(model.needle, data.needle, data.K_needle, data.g_needle);
  data.K_needle.diagonal(0) += model.base_stiffness;
  data.K_needle.symmetrize();  // drops the spin-consistent skew part (-1/2 [m]x): W symmetric
  // Not positive definite: the axial load has reached the needle's critical load, it buckles,
  // and no linearised step can follow it (the constraint solve would diverge).
  if (!data.K_needle.factorize() || !data.K_needle.positive_definite()) {
    fault = "the needle buckles: its tangent stiffness is no longer positive definite";
    return false;
  }
  data.dx_needle_free = -data.g_needle;
  data.K_needle.solve(data.dx_needle_free);
  return true;
}

// FM, gel: x_free = K^-1 (-f_int) over the free dofs, from the step's own tangent (sync) or the
// worker's linearisation (async).
bool gel_free_motion(const InsertionModel& model, InsertionData& data, FaultText& fault) {
  if (data.gel_linearization != nullptr) {
    if (!data.gel_linearization->ok) {
      fault = data.gel_linearization->fault;
      return false;
    }
    gel_free_motion_from(model, *data.gel_linearization, data.x_gel, data.dx_gel_free);
    return true;
  }
  return data.gel_tangent.linearize(model.gel, data.x_gel, model.options.gel_tangent,
                                    data.dx_gel_free, fault);
}

// Gel dofs (all of them, fixed ones 0) from a vector over the free dofs.
void scatter_free(const GelModel& gel, const Eigen::VectorXd& over_free, Eigen::VectorXd& all) {
  all.setZero(gel.dof_count());
  for (std::size_t dof = 0; dof < gel.free_index.size(); ++dof) {
    const int k = gel.free_index[dof];
    if (k >= 0) {
      all[static_cast<Eigen::Index>(dof)] = over_free[k];
    }
  }
}

// A new anchor at the gel material point where the tip is, once the tip is d_n beyond the deepest
// anchor; anchors the needle has been pulled back past are removed.
void update_anchors(const InsertionModel& model, InsertionData& data) {
  const TetMesh& mesh = model.gel.mesh;
  double deepest_m = -1.0;
  Eigen::Vector3d deepest_displacement = Eigen::Vector3d::Zero();
  std::erase_if(data.anchors, [&](const Anchor& anchor) {
    const Eigen::Vector3d p = anchor_position(mesh, data.x_gel, anchor);
    const ShaftPoint shaft = closest_shaft_point(model.needle, data.needle, p);
    if (anchor_left_behind(model.needle, shaft, p)) {
      return true;
    }
    if (shaft.arc_length_m > deepest_m) {
      deepest_m = shaft.arc_length_m;
      deepest_displacement = p - anchor_position(mesh, model.gel_rest_W, anchor);
    }
    return false;
  });
  if (data.anchors.empty()) {
    data.phase = ContactPhase::approach;  // pulled out of the gel: the surface holds again
    return;
  }
  if (model.needle.length_m - deepest_m < model.interaction.anchor_spacing_m ||
      data.anchors.size() >= static_cast<std::size_t>(kMaxAnchors)) {
    return;
  }
  // The tip's material point, walking from the deepest anchor's displacement (no allocation);
  // a locator on the deformed mesh only if the walk does not settle.
  const Eigen::Vector3d tip = data.needle.tip();
  std::optional<TetLocation> at_tip =
      locate_deformed(data.rest_locator, mesh, data.x_gel, tip, tip - deepest_displacement);
  if (!at_tip) {
    at_tip = TetLocator(mesh, data.x_gel).locate(tip);
  }
  if (at_tip) {
    data.anchors.push_back({data.next_anchor_id++, at_tip->tet, at_tip->barycentric});
  }
}

// CD: the constraint rows of chi, phi (before puncture) or psi (after it), and their H.
void detect_collisions(const InsertionModel& model, InsertionData& data,
                       const Eigen::Isometry3d& X_WB) {
  ConstraintRows& rows = data.rows;
  rows.clear();
  add_base_constraint(rows, kBaseId,
                      base_violation(data.needle.nodes[0], X_WB, model.needle.X_WB_rest.linear()));
  data.contact.reset();
  if (data.phase == ContactPhase::punctured) {
    update_anchors(model, data);
  }
  if (data.phase != ContactPhase::punctured) {
    data.surface_locator.update(data.x_gel);
    data.contact = detect_tip_contact(model.surface, data.surface_locator, data.x_gel,
                                      data.needle.tip(), model.options.contact_alarm_m);
    if (data.contact) {
      add_tip_contact(rows, kTipContactId, *data.contact, model.needle.node_count() - 1,
                      model.interaction.tip_friction_coefficient);
    }
  }
  for (const Anchor& anchor : data.anchors) {
    const Eigen::Vector3d p = anchor_position(model.gel.mesh, data.x_gel, anchor);
    add_sliding_anchor(rows, anchor, model.gel.mesh, p,
                       closest_shaft_point(model.needle, data.needle, p),
                       model.interaction.shaft_friction_N);
  }
  data.held_blocks_from = static_cast<int>(rows.blocks().size());
  const BeamNodeState& tip = data.needle.nodes.back();
  add_registration_rows(rows, data.registration, model.gel.mesh, data.x_gel,
                        model.needle.node_count() - 1, tip.x,
                        tip.R * model.needle.elements.back().R0.col(0));
  rows.finish(model.needle.node_count(), model.gel.mesh.node_count());
}

// CC: W = H_n K_n^-1 H_n^T + H_v K_v^-1 H_v^T (eq. 10).
void compute_compliance(const InsertionModel& model, InsertionData& data, StepReport& report) {
  needle_compliance(data.rows.H_needle(), data.K_needle, data.needle_workspace, data.W);
  if (data.gel_linearization != nullptr) {
    report.compliance_proxy_m = gel_compliance_from(model, *data.gel_linearization, data.rows,
                                                    data.gel_row_columns, data.W_gel);
  } else {
    gel_compliance(data.rows.H_gel(), model.gel.free_index, data.gel_tangent.factor,
                   data.gel_workspace, data.W_gel);
  }
  data.W += data.gel_compliance_scale * data.W_gel;
}

// delta_free = delta0 + H x_free for every row (chi's for the robot pose of detect_collisions).
void compute_free_violation(const InsertionModel& model, InsertionData& data) {
  scatter_free(model.gel, data.dx_gel_free, data.dx_gel_all);
  data.delta_free = data.rows.delta0();
  data.delta_free.noalias() += data.rows.H_needle() * data.dx_needle_free;
  data.delta_free.noalias() += data.rows.H_gel() * data.dx_gel_all;
}

void set_yield_fault(const InsertionModel& model, const BendingStress& bending, FaultText& fault) {
  fault.format(
      "the needle would yield: bending stress %ld MPa in element %d (0 at the base) exceeds "
      "needle.yield_stress_Pa = %ld MPa",
      std::lround(bending.stress_Pa * 1e-6), bending.element,
      std::lround(model.needle_yield_stress_Pa * 1e-6));
}

// The corrective motion of data.lambda applied to the state: p = x_free + K^-1 H^T lambda. The
// report gets the fault, or the needle's largest bending stress.
bool apply_motion(const InsertionModel& model, InsertionData& data, StepReport& report) {
  data.dx_needle = data.dx_needle_free;
  data.dx_needle.noalias() += data.needle_workspace.X() * data.lambda;
  data.dx_gel = data.dx_gel_free;
  if (data.gel_linearization != nullptr) {
    data.gel_row_columns.add_motion(*data.gel_linearization, data.gel_compliance_scale, data.lambda,
                                    data.dx_gel);
  } else {
    data.dx_gel.noalias() += data.gel_compliance_scale * (data.gel_workspace.X() * data.lambda);
  }
  if (!data.dx_needle.allFinite() || !data.dx_gel.allFinite() || !data.lambda.allFinite()) {
    report.fault = "the constraint solve produced a non-finite motion";
    return false;
  }
  // A state further than that from its laws (the tip through the gel's surface, the base off the
  // flange) is not the model's: the step is refused (docs/SAFETY.md rule 10).
  if (!usable(report.nlcp)) {
    report.fault.format(
        "the constraint solve did not converge (%d iterations, violation %.3g m, allowed %.0e m)",
        report.nlcp.iterations, report.nlcp.violation_m, kUsableViolation_m);
    return false;
  }
  for (std::size_t i = 0; i < data.needle.nodes.size(); ++i) {
    const Eigen::Index at = 6 * static_cast<Eigen::Index>(i);
    data.needle_next.nodes[i].x = data.needle.nodes[i].x + data.dx_needle.segment<3>(at);
    data.needle_next.nodes[i].R =
        rotate_by_spin(data.dx_needle.segment<3>(at + 3), data.needle.nodes[i].R);
  }
  // Beyond its yield stress the steel would stay bent: the model (elastic) no longer holds, and a
  // controller asking for it is asking too much of the needle.
  const BendingStress bending = needle_max_bending_stress(model.needle, data.needle_next);
  if (bending.stress_Pa > model.needle_yield_stress_Pa) {
    set_yield_fault(model, bending, report.fault);
    return false;
  }
  report.needle_max_stress_Pa = bending.stress_Pa;
  std::swap(data.needle.nodes, data.needle_next.nodes);
  scatter_free(model.gel, data.dx_gel, data.dx_gel_all);
  data.x_gel.reshaped() += data.dx_gel_all;
  data.rows.world_forces(data.lambda, data.forces);
  return true;
}

// The multiplier on the first row of the constraint of a kind, summed over those constraints.
double sum_first_rows(const InsertionData& data, ConstraintKind kind, int row_offset) {
  double sum = 0.0;
  for (const ConstraintRecord& record : data.rows.records()) {
    if (record.kind == kind) {
      sum += data.lambda[record.first_row + row_offset];
    }
  }
  return sum;
}

// The puncture switch: phi's normal force reached p_f.
void update_contact_phase(const InsertionModel& model, InsertionData& data, StepReport& report) {
  if (!data.contact) {
    return;
  }
  report.contact_force_N = sum_first_rows(data, ConstraintKind::tip_contact, 0);
  data.phase = report.contact_force_N > 0.0 ? ContactPhase::contact : ContactPhase::approach;
  if (report.contact_force_N >= model.interaction.puncture_force_N) {
    data.anchors.push_back(contact_anchor(model, *data.contact, data.next_anchor_id++));
    data.phase = ContactPhase::punctured;
    report.punctured_now = true;
  }
}

void describe_state(const InsertionModel& model, const InsertionData& data, StepReport& report) {
  report.phase = data.phase;
  report.anchors = static_cast<int>(data.anchors.size());
  report.shaft_friction_N = -sum_first_rows(data, ConstraintKind::anchor, 2);
  report.p_WTip = data.needle.tip();
  report.tip_depth_m = (report.p_WTip - model.p_WEntry).dot(model.u_WPath);
  double shallowest_m = model.needle.length_m;
  for (const Anchor& anchor : data.anchors) {
    const Eigen::Vector3d p = anchor_position(model.gel.mesh, data.x_gel, anchor);
    shallowest_m =
        std::min(shallowest_m, closest_shaft_point(model.needle, data.needle, p).arc_length_m);
  }
  report.inserted_length_m = model.needle.length_m - shallowest_m;
  report.gel_max_displacement_m = (data.x_gel - model.gel_rest_W).colwise().norm().maxCoeff();
  report.needle_max_deflection_m = needle_deflection(model.needle, data.needle);
}

}  // namespace

double needle_deflection(const NeedleModel& model, const NeedleState& state) {
  const Eigen::Vector3d axis = state.nodes[0].R * model.elements[0].R0.col(0);
  double largest = 0.0;
  for (const BeamNodeState& node : state.nodes) {
    const Eigen::Vector3d d = node.x - state.nodes[0].x;
    largest = std::max(largest, (d - d.dot(axis) * axis).norm());
  }
  return largest;
}

bool linearize(const InsertionModel& model, InsertionData& data, const robot::JointVector& q_robot,
               StepReport& report) {
  Clock::time_point lap = Clock::now();
  if (!needle_free_motion(model, data, report.fault) ||
      !gel_free_motion(model, data, report.fault)) {
    report.ok = false;
    return false;
  }
  report.times.fm_ms = lap_ms(lap);
  detect_collisions(model, data, needle_base(model, data, q_robot));
  report.constraint_rows = data.rows.rows();
  report.times.cd_ms = lap_ms(lap);
  compute_compliance(model, data, report);
  compute_free_violation(model, data);
  data.rows.warm_start(data.forces, data.lambda);
  report.times.cc_ms = lap_ms(lap);
  return true;
}

NlcpResult solve_for_robot(const InsertionModel& model, InsertionData& data,
                           const robot::JointVector& q_robot, ConstraintVector& lambda,
                           Registration registration) {
  // Only chi's violation depends on the robot (its H is the identity on the base node).
  data.delta_free.head<6>() =
      base_violation(data.needle.nodes[0], needle_base(model, data, q_robot),
                     model.needle.X_WB_rest.linear()) +
      data.dx_needle_free.head<6>();
  std::span<const ConstraintBlock> blocks = data.rows.blocks();
  if (registration == Registration::held) {
    blocks = blocks.first(static_cast<std::size_t>(data.held_blocks_from));
  }
  return solve_nlcp(data.W, data.delta_free, blocks, model.options.nlcp, lambda, data.delta);
}

BeamNodeState corrected_node(const InsertionData& data, const ConstraintVector& lambda, int node) {
  const Eigen::Index at = 6 * node;
  const Eigen::Matrix<double, 6, 1> dx =
      data.dx_needle_free.segment<6>(at) + data.needle_workspace.X().middleRows<6>(at) * lambda;
  const BeamNodeState& now = data.needle.nodes[static_cast<std::size_t>(node)];
  return {now.x + dx.head<3>(), rotate_by_spin(dx.tail<3>(), now.R)};
}

BendingStress corrected_bending_stress(const InsertionModel& model, const InsertionData& data,
                                       const ConstraintVector& lambda, NeedleState& needle) {
  for (int i = 0; i < model.needle.node_count(); ++i) {
    needle.nodes[static_cast<std::size_t>(i)] = corrected_node(data, lambda, i);
  }
  return needle_max_bending_stress(model.needle, needle);
}

Eigen::Vector3d corrected_point(const InsertionModel& model, const InsertionData& data,
                                const ConstraintVector& lambda, const Anchor& point) {
  const Tet& tet = model.gel.mesh.tets[point.tet];
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  for (int k = 0; k < 4; ++k) {
    const NodeIndex n = tet[static_cast<std::size_t>(k)];
    Eigen::Vector3d x = data.x_gel.col(n);
    for (int c = 0; c < 3; ++c) {
      const int f =
          model.gel.free_index[3 * static_cast<std::size_t>(n) + static_cast<std::size_t>(c)];
      if (f >= 0) {
        const double corrective =
            data.gel_linearization != nullptr
                ? data.gel_row_columns.row_times(*data.gel_linearization, f, lambda)
                : data.gel_workspace.X().row(f).dot(lambda);
        x[c] += data.dx_gel_free[f] + data.gel_compliance_scale * corrective;
      }
    }
    p += point.barycentric[k] * x;
  }
  return p;
}

bool commit(const InsertionModel& model, InsertionData& data, StepReport& report) {
  Clock::time_point lap = Clock::now();
  report.ok = apply_motion(model, data, report);
  if (report.ok) {
    update_contact_phase(model, data, report);
    ++data.steps;
  }
  describe_state(model, data, report);
  data.inserted_length_m = report.inserted_length_m;
  report.times.sc_ms += lap_ms(lap);
  return report.ok;
}

StepReport step(const InsertionModel& model, InsertionData& data,
                const robot::JointVector& q_robot) {
  StepReport report;
  if (!linearize(model, data, q_robot, report)) {
    return report;
  }
  Clock::time_point lap = Clock::now();
  report.nlcp = solve_for_robot(model, data, q_robot, data.lambda, Registration::solved);
  report.times.sc_ms = lap_ms(lap);
  commit(model, data, report);
  return report;
}

}  // namespace needlesteer::fem
