#include "tools/cli/insertion_trace.hpp"

#include <algorithm>
#include <functional>
#include <stdexcept>

#include <spdlog/fmt/fmt.h>

namespace needlesteer::cli {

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
          "gel_max_displacement_mm,needle_max_deflection_mm,constraint_rows,nlcp_iterations,"
          "nlcp_violation_m,fm_ms,cd_ms,cc_ms,sc_ms,step_ms\n";
}

void TraceWriter::write(int step, double t_s, const robot::JointVector& q_rad,
                        const fem::StepReport& r) {
  out_ << fmt::format("{},{:.6f}", step, t_s);
  for (const double q : q_rad) {
    out_ << fmt::format(",{:.10g}", q);
  }
  out_ << fmt::format(",{:.9g},{:.9g},{:.9g}", r.p_WTip.x(), r.p_WTip.y(), r.p_WTip.z());
  out_ << fmt::format(",{:.6f},{:.6f},{},{},{:.6g},{:.6g},{:.6f},{:.6f}", r.tip_depth_m * 1e3,
                      r.inserted_length_m * 1e3, r.anchors, phase_name(r.phase),
                      r.contact_force_N, r.shaft_friction_N, r.gel_max_displacement_m * 1e3,
                      r.needle_max_deflection_m * 1e3);
  out_ << fmt::format(",{},{},{:.3g},{:.4f},{:.4f},{:.4f},{:.4f},{:.4f}\n", r.constraint_rows,
                      r.nlcp.iterations, r.nlcp.violation_m, r.times.fm_ms, r.times.cd_ms,
                      r.times.cc_ms, r.times.sc_ms, r.times.total_ms());
}

void RunStatistics::add(int step, const fem::StepReport& report) {
  steps_ = step;
  if (report.punctured_now && !puncture_step_) {
    puncture_step_ = step;
    puncture_tip_depth_m_ = report.tip_depth_m;
  }
  max_contact_force_N_ = std::max(max_contact_force_N_, report.contact_force_N);
  anchors_max_ = std::max(anchors_max_, report.anchors);
  gel_max_displacement_m_ = std::max(gel_max_displacement_m_, report.gel_max_displacement_m);
  needle_max_deflection_m_ = std::max(needle_max_deflection_m_, report.needle_max_deflection_m);
  nlcp_iterations_max_ = std::max(nlcp_iterations_max_, report.nlcp.iterations);
  nlcp_violation_max_m_ = std::max(nlcp_violation_max_m_, report.nlcp.violation_m);
  nlcp_unconverged_ += report.nlcp.converged ? 0 : 1;
  last_ = report;
  times_.push_back(report.times);
}

namespace {

// The q-quantile (nearest rank) of one phase's times, in ms.
double quantile_ms(const std::vector<fem::PhaseTimes>& times,
                   const std::function<double(const fem::PhaseTimes&)>& pick, double q) {
  if (times.empty()) {
    return 0.0;
  }
  std::vector<double> values;
  values.reserve(times.size());
  for (const fem::PhaseTimes& t : times) {
    values.push_back(pick(t));
  }
  const auto rank = static_cast<std::size_t>(q * static_cast<double>(values.size() - 1) + 0.5);
  std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(rank),
                   values.end());
  return values[rank];
}

}  // namespace

nlohmann::json RunStatistics::to_json() const {
  const auto total = [](const fem::PhaseTimes& t) { return t.total_ms(); };
  nlohmann::json summary{
      {"punctured", puncture_step_.has_value()},
      {"puncture_step", puncture_step_ ? nlohmann::json(*puncture_step_) : nlohmann::json()},
      {"puncture_tip_depth_mm", puncture_step_ ? nlohmann::json(puncture_tip_depth_m_ * 1e3)
                                               : nlohmann::json()},
      {"max_contact_force_N", max_contact_force_N_},
      {"anchors_max", anchors_max_},
      {"anchors_final", last_.anchors},
      {"insertion_depth_mm", last_.inserted_length_m * 1e3},
      {"tip_depth_mm", last_.tip_depth_m * 1e3},
      {"gel_max_displacement_mm", gel_max_displacement_m_ * 1e3},
      {"needle_max_deflection_mm", needle_max_deflection_m_ * 1e3},
      {"steps", steps_},
      {"nlcp_iterations_max", nlcp_iterations_max_},
      {"nlcp_violation_max_m", nlcp_violation_max_m_},
      {"nlcp_unconverged_steps", nlcp_unconverged_},
      {"step_time_ms_median", quantile_ms(times_, total, 0.5)},
      {"step_time_ms_p99", quantile_ms(times_, total, 0.99)},
      {"phase_time_ms_median",
       {{"FM", quantile_ms(times_, [](const fem::PhaseTimes& t) { return t.fm_ms; }, 0.5)},
        {"CD", quantile_ms(times_, [](const fem::PhaseTimes& t) { return t.cd_ms; }, 0.5)},
        {"CC", quantile_ms(times_, [](const fem::PhaseTimes& t) { return t.cc_ms; }, 0.5)},
        {"SC", quantile_ms(times_, [](const fem::PhaseTimes& t) { return t.sc_ms; }, 0.5)}}}};
  return summary;
}

}  // namespace needlesteer::cli
