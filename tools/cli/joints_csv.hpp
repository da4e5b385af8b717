#pragma once
// Joint trajectories from CSV files: a header row naming the columns, then one row per sample.
// The columns t_s and q1_rad .. q6_rad are used (others, such as a trace.csv's, are ignored), so
// the trace of one run can be replayed by another.
#include <filesystem>
#include <string_view>

#include "robot/joint_trajectory.hpp"

namespace needlesteer::cli {

/// Parses CSV text; errors (config::ConfigError) name `source`, the line and the column.
robot::JointTrajectory parse_joints_csv(std::string_view text, const std::string& source);

/// Reads and parses a file.
robot::JointTrajectory read_joints_csv(const std::filesystem::path& file);

}  // namespace needlesteer::cli
