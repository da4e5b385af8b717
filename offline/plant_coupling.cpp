#include "offline/plant_coupling.hpp"

#include <bit>
#include <numbers>

namespace needlesteer::offline {

PlantCoupling::PlantCoupling(const config::Scenario& plant_scenario,
                             const runtime::InsertionSession& controller)
    : plant_(plant_scenario, &controller.start()),
      scene_(embed_scene(plant_scenario, plant_.session().model())),
      period_s_(1.0 / controller.scenario().run.rate_Hz) {}

void PlantCoupling::feed(double t_s, runtime::InsertionSession& controller) {
  const plant::PlantReadings readings = plant_.sense(t_s);
  controller.set_time(t_s);
  controller.set_robot_joints(readings.q_rad);
  if (readings.tip) {
    controller.measure_tip(*readings.tip);
  }
  if (readings.markers) {
    controller.measure_markers(*readings.markers);
  }
}

PlantTracking PlantCoupling::follow(double t_s, const robot::JointVector& q_command_rad, double c) {
  const runtime::CycleResult& result = plant_.follow(t_s + period_s_, q_command_rad, c);
  if (!result.ok() && fault_.empty()) {
    fault_ = result.step.fault.c_str();
  }
  hits_ |= measure_obstacles(plant_.session().model(), plant_.session().data(), scene_).hit_mask;
  return {plant_.session().data().needle.tip(), result.objective.e.norm()};
}

void PlantCoupling::summarize(nlohmann::json& summary,
                              const runtime::InsertionSession& controller) const {
  const runtime::ErrorStatistics& errors = plant_.session().report();
  summary["plant_scenario"] = plant_.session().scenario().source;
  summary["plant_target_error_mean_mm"] = errors.mean_m() * 1e3;
  summary["plant_target_error_max_mm"] = errors.max_m() * 1e3;
  summary["plant_final_target_error_mm"] = errors.final_m() * 1e3;
  summary["plant_obstacle_hits"] = std::popcount(hits_);
  summary["plant_fault"] = fault_.empty() ? nlohmann::json() : nlohmann::json(fault_);
  const runtime::FeedbackStatus feedback = controller.feedback_status();
  summary["feedback_mode"] = feedback.mode == config::FeedbackMode::none  ? "none"
                             : feedback.mode == config::FeedbackMode::tip ? "tip"
                                                                          : "tip_and_markers";
  summary["measurements_accepted"] = feedback.accepted;
  summary["measurements_refused"] = feedback.refused;
  summary["measurement_refusal_reason"] = feedback.last_refusal;
  summary["gel_registered_shift_mm"] = feedback.gel_shift_m * 1e3;
  summary["gel_registered_turn_deg"] = feedback.gel_turn_rad * 180.0 / std::numbers::pi;
  summary["gel_stiffness_estimate"] = feedback.gel_stiffness_factor;
}

}  // namespace needlesteer::offline
