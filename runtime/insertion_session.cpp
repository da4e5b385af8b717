#include "runtime/insertion_session.hpp"

#include <cmath>

#include "config/fem_adapter.hpp"

namespace needlesteer::runtime {

const char* controller_name(Controller controller) {
  switch (controller) {
    case Controller::inverse:
      return "inverse";
    case Controller::rigid:
      return "rigid";
    case Controller::replay:
      return "replay";
  }
  return "?";
}

InsertionSession::InsertionSession(const config::Scenario& scenario, Controller controller,
                                   const config::StartPose* start, SessionSeam* seam,
                                   int worker_priority)
    : scenario_(scenario),
      controller_(controller),
      start_(start != nullptr ? *start : config::require_reachable_start(scenario)),
      model_(config::make_insertion_model(scenario, start_, config::read_gel_mesh(scenario.gel))),
      data_(model_),
      rest_gel_(model_.gel.mesh, model_.gel_rest_W),
      compliance_(model_, scenario.compliance, seam, worker_priority),
      path_(config::scenario_path(scenario, model_)),
      options_(config::inverse_options(scenario)),
      seam_(seam),
      q_rad_(start_.ik.q_rad),
      feedback_(scenario, model_) {
  feedback_.attach(data_);
  compliance_.start(data_, compliance_clock_s());
  feedback_.record(model_, data_, now_s_);
}

bool InsertionSession::prepare(CycleResult& result) {
  result.q_rad = q_rad_;
  if (!compliance_.prepare(data_, compliance_clock_s())) {
    result.step.ok = false;
    result.step.fault = compliance_.fault();
    return false;
  }
  result.linearization = compliance_.status(data_, compliance_clock_s());  // as the step uses it
  return true;
}

bool InsertionSession::step(double c, const robot::JointVector& q_replay_rad, CycleResult& result) {
  if (seam_ != nullptr) {
    seam_->before_step(data_.steps, options_);  // a test's failing, slow or non-finite step
  }
  result.constraint_solves = 1;
  feedback_.register_gel_pose(data_);
  feedback_.set_targets(model_, data_);
  switch (controller_) {
    case Controller::inverse: {
      const fem::InverseReport report =
          fem::inverse_step(model_, data_, path_, c, q_rad_, options_);
      result.step = report.step;
      result.constraint_solves = report.constraint_solves;
      result.q_rad = report.q_command;
      result.pace = report.pace;
      return result.step.ok;
    }
    case Controller::rigid: {
      const std::optional<robot::JointVector> q =
          fem::rigid_inverse_step(model_, path_, c, q_rad_, options_);
      if (!q) {
        result.step.ok = false;
        result.step.fault = "the rigid baseline's joint step is not finite";
        return false;
      }
      result.q_rad = *q;
      break;
    }
    case Controller::replay:
      result.q_rad = q_replay_rad;
      break;
  }
  result.step = fem::step(model_, data_, result.q_rad);
  return result.step.ok;
}

void InsertionSession::commit(double c, CycleResult& result) {
  compliance_.committed(data_, compliance_clock_s());
  last_step_ = result.step;
  pace_ = result.pace;
  result.qdot_rad_s = (result.q_rad - q_rad_) * scenario_.run.rate_Hz;
  options_.limits.last_step_rad = result.q_rad - q_rad_;  // the next step's acceleration bound
  q_rad_ = result.q_rad;
  result.stepped = true;
  feedback_.adapt_gel_stiffness(model_, data_);
  feedback_.record(model_, data_, now_s_ + 1.0 / scenario_.run.rate_Hz);
  measure(c, result);
  result.counted = counts_toward_errors(result.step);
  errors_.add(result.counted, result.objective.e.norm());
  cycles_at_end_ = c >= 1.0 ? cycles_at_end_ + 1 : 0;
  result.reached_end =
      c >= 1.0 && (result.objective.e.norm() <= options_.tolerance_m ||
                   cycles_at_end_ >= static_cast<int>(kSettle_s * scenario_.run.rate_Hz));
}

CycleResult InsertionSession::cycle(double c, const robot::JointVector& q_replay_rad) {
  if (const char* reason = feedback_.stale_reason(now_s_)) {
    return held_for(c, reason, false);
  }
  // Asked before prepare(), which takes the newest linearisation last: the one the step uses.
  const char* worker_reason = compliance_.hold_reason(data_);
  CycleResult result;
  if (prepare(result)) {  // a stopped worker is a fault, while the session waits for it too
    if (worker_reason != nullptr) {
      return held_for(c, worker_reason, true);
    }
    if (step(c, q_replay_rad, result)) {
      commit(c, result);
      return result;
    }
  }
  // The failed step left the state as it was: the command holds, with the reason.
  result.q_rad = q_rad_;
  result.qdot_rad_s.setZero();
  options_.limits.last_step_rad.setZero();
  measure(c, result);
  result.linearization = compliance_.status(data_, compliance_clock_s());  // e.g. how stale
  return result;
}

CycleResult InsertionSession::hold(double c) {
  options_.limits.last_step_rad.setZero();  // a held robot stands: the next step starts from rest
  feedback_.record(model_, data_, now_s_ + 1.0 / scenario_.run.rate_Hz);
  CycleResult result;
  // The state stands as the last step left it: that step's report, without its events and times.
  result.step = last_step_;
  result.step.punctured_now = false;
  result.step.times = {};
  result.q_rad = q_rad_;
  measure(c, result);
  result.linearization = compliance_.status(data_, compliance_clock_s());
  return result;
}

CycleResult InsertionSession::held_for(double c, const char* reason, bool waiting_for_worker) {
  CycleResult held = hold(c);
  held.hold_reason = reason;
  held.waiting_for_worker = waiting_for_worker;
  return held;
}

bool InsertionSession::needle_in_gel(const robot::JointVector& q_rad) const {
  // Every 0.5 mm of the shaft, from the base to the tip: no point between the samples can be
  // deeper in the gel than a quarter of a millimetre.
  constexpr double kSpacing_m = 0.0005;
  const Eigen::Isometry3d X_WB = model_.needle_base(q_rad);
  const double length_m = model_.needle.length_m;
  const int samples = static_cast<int>(std::ceil(length_m / kSpacing_m));
  for (int i = 0; i <= samples; ++i) {
    const double s_m = length_m * i / samples;
    if (rest_gel_.locate(X_WB * Eigen::Vector3d(0.0, 0.0, s_m))) {
      return true;
    }
  }
  return false;
}

void InsertionSession::measure(double c, CycleResult& result) const {
  result.objective = fem::committed_objective(model_, data_, path_, c, options_);
  // In the robot's world: the model's frame differs once the markers registered the gel.
  const Eigen::Isometry3d X_WM = data_.X_MW.inverse();
  result.p_WTip = X_WM * data_.needle.tip();
  result.p_WTarget = X_WM * (data_.needle.tip() + result.objective.e);
  result.in_gel = data_.phase == fem::ContactPhase::punctured;
  result.inserted_length_m = data_.inserted_length_m;
}

}  // namespace needlesteer::runtime
