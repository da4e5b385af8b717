#include "offline/insertion_trace.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <functional>
#include <numbers>
#include <numeric>
#include <stdexcept>

#include <spdlog/fmt/fmt.h>

#include "runtime/percentiles.hpp"

namespace needlesteer::offline {

const char* phase_name(fem::ContactPhase phase) {
  switch (phase) {
    case fem::ContactPhase::approach:
      return "approach";
    case fem::ContactPhase::contact:
      return "contact";
    case fem::ContactPhase::punctured:
      return "punctured";
  }
  return "?";
}

TraceWriter::TraceWriter(const std::filesystem::path& file) : out_(file) {
  if (!out_) {
    throw std::runtime_error(file.string() + ": cannot write the trace");
  }
  out_ << "step,t_s,q1_rad,q2_rad,q3_rad,q4_rad,q5_rad,q6_rad,tip_x_m,tip_y_m,tip_z_m,"
          "tip_depth_mm,inserted_length_mm,anchors,phase,contact_force_N,shaft_friction_N,"
          "gel_max_displacement_mm,needle_max_deflection_mm,c,target_x_m,target_y_m,target_z_m,"
          "target_error_mm,path_error_mm,theta1_rad,theta2_rad,w2,wp,obstacle_clearance_mm,"
          "constraint_rows,constraint_solves,nlcp_iterations,nlcp_violation_m,fm_ms,cd_ms,"
          "cc_ms,sc_ms,step_ms,needle_max_stress_MPa,linearization_version,linearization_age_steps,"
          "linearization_age_ms,linearization_compute_ms,compliance_proxy_mm,held,"
          "wrist_singularity_deg,plant_tip_x_m,plant_tip_y_m,plant_tip_z_m,plant_target_error_mm\n";
}

void TraceWriter::write(const StepRecord& record) {
  const fem::StepReport& r = record.report;
  const Tracking& k = record.tracking;
  out_ << fmt::format("{},{:.6f}", record.step, record.t_s);
  for (const double q : record.q_rad) {
    out_ << fmt::format(",{:.10g}", q);
  }
  out_ << fmt::format(",{:.9g},{:.9g},{:.9g}", r.p_WTip.x(), r.p_WTip.y(), r.p_WTip.z());
  out_ << fmt::format(",{:.6f},{:.6f},{},{},{:.6g},{:.6g},{:.6f},{:.6f}", r.tip_depth_m * 1e3,
                      r.inserted_length_m * 1e3, r.anchors, phase_name(r.phase), r.contact_force_N,
                      r.shaft_friction_N, r.gel_max_displacement_m * 1e3,
                      r.needle_max_deflection_m * 1e3);
  out_ << fmt::format(
      ",{:.9g},{:.9g},{:.9g},{:.9g},{:.6f},{:.6f},{:.6g},{:.6g},{:.4f},{:.4f},{:.6f}", k.c,
      k.p_WTarget.x(), k.p_WTarget.y(), k.p_WTarget.z(), k.target_error_m * 1e3,
      k.path_error_m * 1e3, k.theta1_rad, k.theta2_rad, k.w2, k.wp, k.obstacle_clearance_m * 1e3);
  out_ << fmt::format(",{},{},{},{:.3g},{:.4f},{:.4f},{:.4f},{:.4f},{:.4f},{:.2f}",
                      r.constraint_rows, k.constraint_solves, r.nlcp.iterations, r.nlcp.violation_m,
                      r.times.fm_ms, r.times.cd_ms, r.times.cc_ms, r.times.sc_ms,
                      r.times.total_ms(), r.needle_max_stress_Pa * 1e-6);
  const runtime::LinearizationStatus& l = record.linearization;
  out_ << fmt::format(",{},{},{:.3f},{:.3f},{:.4f},{:d},{:.3f}", l.version, l.age_steps,
                      l.age_s * 1e3, l.compute_s * 1e3, r.compliance_proxy_m * 1e3, record.held,
                      k.wrist_singularity_rad * 180.0 / std::numbers::pi);
  if (const std::optional<PlantTracking>& plant = record.plant) {
    out_ << fmt::format(",{:.9g},{:.9g},{:.9g},{:.6f}\n", plant->p_WTip.x(), plant->p_WTip.y(),
                        plant->p_WTip.z(), plant->target_error_m * 1e3);
  } else {
    out_ << ",,,,\n";
  }
}

ConstraintTraceWriter::ConstraintTraceWriter(const std::filesystem::path& file) : out_(file) {
  if (!out_) {
    throw std::runtime_error(file.string() + ": cannot write the constraint trace");
  }
  out_ << "step,id,kind,rows,force_x_N,force_y_N,force_z_N,moment_x_Nm,moment_y_Nm,moment_z_Nm\n";
}

void ConstraintTraceWriter::write(int step, const fem::InsertionData& data) {
  const std::vector<fem::ConstraintRecord>& records = data.rows.records();
  for (std::size_t i = 0; i < records.size() && i < data.forces.size(); ++i) {
    const fem::ConstraintRecord& record = records[i];
    const char* kind = record.kind == fem::ConstraintKind::base          ? "chi"
                       : record.kind == fem::ConstraintKind::tip_contact ? "phi"
                       : record.kind == fem::ConstraintKind::anchor      ? "psi"
                                                                         : "registration";
    const Eigen::Matrix<double, 6, 1>& f = data.forces[i].second;
    out_ << fmt::format("{},{},{},{},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g}\n", step, record.id,
                        kind, record.directions.cols(), f[0], f[1], f[2], f[3], f[4], f[5]);
  }
}

void RunStatistics::add(const StepRecord& record) {
  const fem::StepReport& report = record.report;
  steps_ = record.step;
  held_steps_ += record.held ? 1 : 0;
  worker_held_steps_ += record.waiting_for_worker ? 1 : 0;
  const runtime::LinearizationStatus& linearization = record.linearization;
  if (linearization.version != 0 && linearization.version != last_version_) {
    last_version_ = linearization.version;
    worker_refresh_ms_.push_back(linearization.compute_s * 1e3);
  }
  if (report.punctured_now && !puncture_step_) {
    puncture_step_ = record.step;
    puncture_tip_depth_m_ = report.tip_depth_m;
  }
  max_contact_force_N_ = std::max(max_contact_force_N_, report.contact_force_N);
  anchors_max_ = std::max(anchors_max_, report.anchors);
  gel_max_displacement_m_ = std::max(gel_max_displacement_m_, report.gel_max_displacement_m);
  needle_max_deflection_m_ = std::max(needle_max_deflection_m_, report.needle_max_deflection_m);
  needle_max_stress_Pa_ = std::max(needle_max_stress_Pa_, report.needle_max_stress_Pa);
  path_max_displacement_m_ =
      std::max(path_max_displacement_m_, record.tracking.path_max_displacement_m);
  if (record.counted) {
    path_errors_m_.push_back(record.tracking.path_error_m);
  }
  obstacle_min_clearance_m_ =
      std::min(obstacle_min_clearance_m_, record.tracking.obstacle_clearance_m);
  obstacles_hit_mask_ |= record.tracking.obstacles_hit_mask;
  wrist_singularity_min_rad_ =
      std::min(wrist_singularity_min_rad_, record.tracking.wrist_singularity_rad);
  last_ = record;
  if (!record.held) {  // a held cycle took no step: no time, no solve, and its age is no step's
    nlcp_iterations_max_ = std::max(nlcp_iterations_max_, report.nlcp.iterations);
    nlcp_violation_max_m_ = std::max(nlcp_violation_max_m_, report.nlcp.violation_m);
    nlcp_unconverged_ += report.nlcp.converged ? 0 : 1;
    times_.push_back(report.times);
    age_steps_.push_back(linearization.age_steps);
  }
}

namespace {

std::vector<double> phase_values(const std::vector<fem::PhaseTimes>& times,
                                 const std::function<double(const fem::PhaseTimes&)>& pick) {
  std::vector<double> values;
  values.reserve(times.size());
  for (const fem::PhaseTimes& t : times) {
    values.push_back(pick(t));
  }
  return values;
}

double phase_median(const std::vector<fem::PhaseTimes>& times,
                    const std::function<double(const fem::PhaseTimes&)>& pick) {
  return runtime::quantile(phase_values(times, pick), 0.5);
}

double mean(const std::vector<double>& values) {
  return values.empty() ? 0.0
                        : std::accumulate(values.begin(), values.end(), 0.0) /
                              static_cast<double>(values.size());
}

double phase_mean(const std::vector<fem::PhaseTimes>& times,
                  const std::function<double(const fem::PhaseTimes&)>& pick) {
  return mean(phase_values(times, pick));
}

double largest(const std::vector<double>& values) {
  return values.empty() ? 0.0 : *std::max_element(values.begin(), values.end());
}

}  // namespace

nlohmann::json RunStatistics::to_json() const {
  std::vector<double> totals;
  totals.reserve(times_.size());
  for (const fem::PhaseTimes& t : times_) {
    totals.push_back(t.total_ms());
  }
  const nlohmann::json none;
  return {{"punctured", puncture_step_.has_value()},
          {"puncture_step", puncture_step_ ? nlohmann::json(*puncture_step_) : none},
          {"puncture_tip_depth_mm",
           puncture_step_ ? nlohmann::json(puncture_tip_depth_m_ * 1e3) : none},
          {"max_contact_force_N", max_contact_force_N_},
          {"anchors_max", anchors_max_},
          {"anchors_final", last_.report.anchors},
          {"insertion_depth_mm", last_.report.inserted_length_m * 1e3},
          {"tip_depth_mm", last_.report.tip_depth_m * 1e3},
          {"path_error_mean_mm", mean(path_errors_m_) * 1e3},
          {"counted_steps", path_errors_m_.size()},
          {"path_error_max_mm", largest(path_errors_m_) * 1e3},
          {"final_target_error_mm", last_.tracking.target_error_m * 1e3},
          {"final_c", last_.tracking.c},
          {"obstacle_min_clearance_mm", obstacle_min_clearance_m_ * 1e3},
          {"obstacle_hits", std::popcount(obstacles_hit_mask_)},
          {"wrist_singularity_min_deg", wrist_singularity_min_rad_ * 180.0 / std::numbers::pi},
          {"gel_max_displacement_mm", gel_max_displacement_m_ * 1e3},
          {"needle_max_deflection_mm", needle_max_deflection_m_ * 1e3},
          {"needle_max_stress_MPa", needle_max_stress_Pa_ * 1e-6},
          {"path_max_displacement_mm", path_max_displacement_m_ * 1e3},
          {"steps", steps_},
          {"held_steps", held_steps_},
          {"worker_held_steps", worker_held_steps_},
          {"worker_refresh_ms_median", runtime::quantile(worker_refresh_ms_, 0.5)},
          {"linearisation_age_steps_median", runtime::quantile(age_steps_, 0.5)},
          {"linearisation_age_steps_max", largest(age_steps_)},
          {"nlcp_iterations_max", nlcp_iterations_max_},
          {"nlcp_violation_max_m", nlcp_violation_max_m_},
          {"nlcp_unconverged_steps", nlcp_unconverged_},
          {"step_time_ms_median", runtime::quantile(totals, 0.5)},
          {"step_time_ms_mean", mean(totals)},
          {"phase_time_ms_mean",
           {{"FM", phase_mean(times_, [](const fem::PhaseTimes& t) { return t.fm_ms; })},
            {"CD", phase_mean(times_, [](const fem::PhaseTimes& t) { return t.cd_ms; })},
            {"CC", phase_mean(times_, [](const fem::PhaseTimes& t) { return t.cc_ms; })},
            {"SC", phase_mean(times_, [](const fem::PhaseTimes& t) { return t.sc_ms; })}}},
          {"step_time_ms_p99", runtime::quantile(totals, 0.99)},
          {"phase_time_ms_median",
           {{"FM", phase_median(times_, [](const fem::PhaseTimes& t) { return t.fm_ms; })},
            {"CD", phase_median(times_, [](const fem::PhaseTimes& t) { return t.cd_ms; })},
            {"CC", phase_median(times_, [](const fem::PhaseTimes& t) { return t.cc_ms; })},
            {"SC", phase_median(times_, [](const fem::PhaseTimes& t) { return t.sc_ms; })}}}};
}

}  // namespace needlesteer::offline
