#pragma once
// The scenario's robot as a URDF (robot/urdf.hpp): its DH table and limits, base pose, needle
// holder and needle, the joints named as [ros2] names them. `needlesteer urdf` prints it;
// needlesteerd publishes it on /robot_description (docs/DAEMON.md "From ROS 2").
#include <string>

#include "config/scenario.hpp"

namespace needlesteer::config {

std::string robot_urdf(const Scenario& scenario);

}  // namespace needlesteer::config
