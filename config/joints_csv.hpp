#pragma once
// Joint trajectories from CSV files: a header row naming the columns, then one row per sample.
// The columns t_s and q1_rad .. q6_rad are used (others, such as a trace.csv's, are ignored), so
// the trace of one run can be replayed by another. Every value is checked where it is read: a
// finite number, times increasing, each joint inside the robot's limits (the scenario's
// robot.joint_min_deg / joint_max_deg), so that a file the robot cannot follow is refused at
// load (exit status 2) rather than at the step that reaches the bad row.
#include <filesystem>
#include <string_view>

#include "robot/joint_limits.hpp"
#include "robot/joint_trajectory.hpp"

namespace needlesteer::config {

/// Parses CSV text; errors (ConfigError) name `source`, the line, the column, the value
/// and what is allowed.
robot::JointTrajectory parse_joints_csv(std::string_view text, const std::string& source,
                                        const robot::JointLimits& limits);

/// Reads and parses a file.
robot::JointTrajectory read_joints_csv(const std::filesystem::path& file,
                                       const robot::JointLimits& limits);

}  // namespace needlesteer::config
