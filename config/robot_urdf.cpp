#include "config/robot_urdf.hpp"

#include "robot/urdf.hpp"

namespace needlesteer::config {

std::string robot_urdf(const Scenario& scenario) {
  robot::UrdfDescription description;
  description.world_frame = scenario.ros2.frames.world;
  description.joint_names = scenario.ros2.joint_names;
  description.X_WR = scenario.robot.X_WR;
  description.X_EB = scenario.robot.X_EB;
  description.needle_length_m = scenario.needle.length_m;
  description.needle_radius_m = scenario.needle.outer_radius_m;
  return robot::urdf_of(scenario.robot.chain, description);
}

}  // namespace needlesteer::config
