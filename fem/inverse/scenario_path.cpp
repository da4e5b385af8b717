#include "fem/inverse/scenario_path.hpp"

namespace needlesteer::fem {

std::vector<Eigen::Vector3d> scenario_path_W(const config::Scenario& scenario) {
  std::vector<Eigen::Vector3d> points_W;
  points_W.reserve(scenario.trajectory.path_G_m.size());
  for (const Eigen::Vector3d& p_G : scenario.trajectory.path_G_m) {
    points_W.push_back(scenario.gel.X_WG * p_G);
  }
  return points_W;
}

EmbeddedPath scenario_path(const config::Scenario& scenario, const InsertionModel& model) {
  return {model.gel.mesh, model.gel_rest_W, scenario_path_W(scenario)};
}

}  // namespace needlesteer::fem
