#pragma once
// `needlesteer run --plant`: the controller's session and a plant with its own scenario in one
// process, lock-step (ARCHITECTURE.md section 5b). Each step the plant's sensors are read (joint
// state, tip tracker, markers, with their noise and latency), handed to the controller, and the
// plant follows the controller's command; the plant's true errors are scored against its own path.
#include <nlohmann/json.hpp>

#include "config/scenario.hpp"
#include "offline/insertion_trace.hpp"
#include "offline/scene.hpp"
#include "plant/plant.hpp"
#include "runtime/insertion_session.hpp"

namespace needlesteer::offline {

class PlantCoupling {
 public:
  /// The plant starts where the controller's session does.
  PlantCoupling(const config::Scenario& plant_scenario,
                const runtime::InsertionSession& controller);

  /// Before the controller's step at t_s: the plant's readings into the controller's session.
  void feed(double t_s, runtime::InsertionSession& controller);
  /// After it: the plant follows the command until the next step; its true tracking.
  PlantTracking follow(double t_s, const robot::JointVector& q_command_rad, double c);

  /// plant_target_error_mean_mm, _max_mm, plant_final_target_error_mm, plant_obstacle_hits, and the
  /// measurements refused.
  void summarize(nlohmann::json& summary, const runtime::InsertionSession& controller) const;

 private:
  plant::Plant plant_;
  Scene scene_;
  double period_s_;
  unsigned hits_ = 0;
  std::string fault_;
};

}  // namespace needlesteer::offline
