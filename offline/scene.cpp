#include "offline/scene.hpp"

#include <algorithm>

#include "config/scenario_geometry.hpp"

namespace needlesteer::offline {

Scene embed_scene(const config::Scenario& scenario, const fem::InsertionModel& model) {
  Scene scene{config::scenario_path_W(scenario), {}};
  for (const config::Obstacle& obstacle : scenario.obstacles) {
    scene.obstacles.push_back({fem::embed_point(model.gel.mesh, model.gel_rest_W,
                                                scenario.gel.X_WG * obstacle.center_G_m),
                               obstacle.radius_m});
  }
  return scene;
}

ObstacleClearance measure_obstacles(const fem::InsertionModel& model,
                                    const fem::InsertionData& data, const Scene& scene) {
  ObstacleClearance result;
  for (std::size_t o = 0; o < scene.obstacles.size(); ++o) {
    const Eigen::Vector3d center =
        fem::anchor_position(model.gel.mesh, data.x_gel, scene.obstacles[o].center);
    // From the needle's wall: the centre line's distance less the tube's outer radius.
    const double reach_m = scene.obstacles[o].radius_m + model.needle.section.outer_radius_m;
    double gap = 1e9;
    for (std::size_t i = 0; i + 1 < data.needle.nodes.size(); ++i) {
      gap = std::min(gap, config::distance_to_segment(center, data.needle.nodes[i].x,
                                                      data.needle.nodes[i + 1].x) -
                              reach_m);
    }
    result.clearance_m = std::min(result.clearance_m, gap);
    if (gap < 0.0) {
      result.hit_mask |= 1U << o;
    }
  }
  return result;
}

}  // namespace needlesteer::offline
