#pragma once
// The scenario's [ros2] section (docs/DAEMON.md "From ROS 2"): needlesteerd's standard ROS 2
// endpoints, their topics and frames. Part of read_scenario (scenario_reader.hpp).
#include "config/scenario.hpp"
#include "config/toml_reader.hpp"

namespace needlesteer::config {

Ros2Config read_ros2(TableReader table);

}  // namespace needlesteer::config
