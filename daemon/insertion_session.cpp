#include "daemon/insertion_session.hpp"

#include "config/layers.hpp"
#include "fem/inverse/scenario_path.hpp"
#include "fem/sim/scenario_models.hpp"

namespace needlesteer::daemon {

namespace {

fem::TetMesh gel_mesh(const config::Scenario& scenario) {
  return fem::make_gel_mesh(scenario.gel,
                            scenario.gel.is_box()
                                ? std::string()
                                : config::read_text_file(scenario.gel.mesh_file, "gel mesh file"));
}

}  // namespace

InsertionSession::InsertionSession(const config::Scenario& scenario)
    : scenario_(scenario),
      mesh_(gel_mesh(scenario)),
      model_(fem::make_insertion_model(scenario, mesh_)),
      data_(model_),
      compliance_(model_, scenario.compliance),
      path_(fem::scenario_path(scenario, model_)),
      options_(fem::inverse_options(scenario)),
      q_rad_(scenario.start.ik.q_rad) {
  fault_.reserve(512);
  compliance_.start(data_, compliance_clock_s());
}

CycleResult InsertionSession::step(double c) {
  const robot::JointVector q_before = q_rad_;
  if (!compliance_.prepare(data_, compliance_clock_s())) {
    return failed(c, compliance_.fault());
  }
  const LinearizationStatus used =
      compliance_.status(data_, compliance_clock_s());  // as the step uses it
  const fem::InverseReport report = fem::inverse_step(model_, data_, path_, c, q_rad_, options_);
  if (!report.step.ok) {
    return failed(c, report.step.fault.c_str());
  }
  compliance_.committed(data_, compliance_clock_s());
  q_rad_ = report.q_command;
  CycleResult result = measure(c, (q_rad_ - q_before) * scenario_.run.rate_Hz);
  result.constraint_rows = report.step.constraint_rows;
  result.linearization = used;

  cycles_at_end_ = c >= 1.0 ? cycles_at_end_ + 1 : 0;
  result.reached_end =
      c >= 1.0 && (result.objective.e.norm() <= options_.tolerance_m ||
                   cycles_at_end_ >= static_cast<int>(kSettle_s * scenario_.run.rate_Hz));
  return result;
}

CycleResult InsertionSession::failed(double c, const char* reason) {
  fault_ = reason;  // within the reserved capacity
  CycleResult result = hold(c);
  result.ok = false;
  result.fault = fault_.c_str();
  return result;
}

CycleResult InsertionSession::hold(double c) const {
  return measure(c, robot::JointVector::Zero());
}

CycleResult InsertionSession::measure(double c, const robot::JointVector& qdot_rad_s) const {
  CycleResult result;
  result.q_rad = q_rad_;
  result.qdot_rad_s = qdot_rad_s;
  result.objective = fem::committed_objective(model_, data_, path_, c, options_);
  result.p_WTip = data_.needle.tip();
  result.p_WTarget = result.p_WTip + result.objective.e;
  result.in_gel = data_.phase == fem::ContactPhase::punctured;
  result.linearization = compliance_.status(data_, compliance_clock_s());
  result.inserted_length_m = data_.inserted_length_m;
  return result;
}

void InsertionSession::reset() {
  data_ = fem::InsertionData(model_);
  compliance_.start(data_, compliance_clock_s());
  q_rad_ = scenario_.start.ik.q_rad;
  cycles_at_end_ = 0;
}

}  // namespace needlesteer::daemon
