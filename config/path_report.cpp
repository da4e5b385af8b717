#include "config/path_report.hpp"

#include "config/fem_adapter.hpp"
#include "config/scenario_geometry.hpp"

namespace needlesteer::config {

double needle_yield_curvature_per_m(const NeedleConfig& needle) {
  return needle.yield_stress_Pa / (needle.young_modulus_Pa * needle.outer_radius_m);
}

PathReport path_report(const Scenario& scenario) {
  PathReport report;
  report.shape = fem::path_shape(scenario_path_W(scenario));
  report.needle_yield_curvature_per_m = needle_yield_curvature_per_m(scenario.needle);
  const std::vector<Eigen::Vector3d>& path = scenario.trajectory.path_G_m;
  for (const Obstacle& obstacle : scenario.obstacles) {
    const double reach_m = obstacle.radius_m + scenario.needle.outer_radius_m;
    report.obstacles.push_back(
        {path_clearance(obstacle.center_G_m, scenario.trajectory) - reach_m,
         distance_to_segment(obstacle.center_G_m, path.front(), path.back()) - reach_m});
  }
  return report;
}

}  // namespace needlesteer::config
