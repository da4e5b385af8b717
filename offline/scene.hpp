#pragma once
// What a run measures of a model besides its session's own errors: the path at rest, and the
// obstacles (carried by the gel) the needle must not enter.
#include <vector>

#include <Eigen/Core>

#include "config/scenario.hpp"
#include "fem/inverse/embedded_path.hpp"
#include "fem/sim/insertion_model.hpp"

namespace needlesteer::offline {

struct EmbeddedObstacle {
  fem::MaterialPoint center;
  double radius_m = 0.0;
};

struct Scene {
  std::vector<Eigen::Vector3d> path_rest_W;
  std::vector<EmbeddedObstacle> obstacles;
};

Scene embed_scene(const config::Scenario& scenario, const fem::InsertionModel& model);

/// The needle's smallest clearance from the obstacles (m), and which it touches (bit i: obstacle
/// i, clearance below 0), measured from the needle's surface (its outer radius off the centre line)
/// over the whole shaft.
struct ObstacleClearance {
  double clearance_m = 1e9;
  unsigned hit_mask = 0;
};
ObstacleClearance measure_obstacles(const fem::InsertionModel& model,
                                    const fem::InsertionData& data, const Scene& scene);

}  // namespace needlesteer::offline
