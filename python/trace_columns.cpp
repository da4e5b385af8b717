#include "python/trace_columns.hpp"

namespace needlesteer::python {

namespace {

template <class Vector>
void append(std::vector<double>& column, const Vector& value) {
  column.insert(column.end(), value.data(), value.data() + value.size());
}

}  // namespace

void TraceColumns::add(const offline::StepRecord& record) {
  const fem::StepReport& r = record.report;
  const offline::Tracking& k = record.tracking;
  ++rows;
  t_s.push_back(record.t_s);
  append(q_rad, record.q_rad);
  append(tip_w_m, r.p_WTip);
  append(target_w_m, k.p_WTarget);
  progress.push_back(k.c);
  target_error_m.push_back(k.target_error_m);
  path_error_m.push_back(k.path_error_m);
  tip_depth_m.push_back(r.tip_depth_m);
  inserted_length_m.push_back(r.inserted_length_m);
  contact_force_N.push_back(r.contact_force_N);
  gel_max_displacement_m.push_back(r.gel_max_displacement_m);
  needle_max_deflection_m.push_back(r.needle_max_deflection_m);
  step_time_s.push_back(r.times.total_ms() * 1e-3);
  anchors.push_back(r.anchors);
  phase.emplace_back(offline::phase_name(r.phase));
  counted.push_back(record.counted);
  held.push_back(record.held);
  if (record.plant) {
    append(plant_tip_w_m, record.plant->p_WTip);
    plant_target_error_m.push_back(record.plant->target_error_m);
  }
}

}  // namespace needlesteer::python
