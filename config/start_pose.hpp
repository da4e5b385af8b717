#pragma once
// The robot's start configuration: the needle tip a short standoff in front of the path's entry
// point, the needle aligned with the path's first tangent (its roll left free), found by inverse
// kinematics from the scenario's start hint.
#include <string_view>

#include <Eigen/Geometry>

#include "config/scenario.hpp"

namespace needlesteer::config {

/// X_ETip: the tip of the straight needle in the flange frame.
Eigen::Isometry3d tip_in_flange(const RobotConfig& robot, const NeedleConfig& needle);

/// Solves for the start pose by inverse kinematics; check result.ik.converged.
StartPose plan_start_pose(const Scenario& scenario);

/// plan_start_pose, or a ConfigError located where the path came from (trajectory.source) when
/// the start is out of reach. What sets up an insertion calls it (config::insertion_parameters,
/// runtime::InsertionSession, needlesteer start-pose).
StartPose require_reachable_start(const Scenario& scenario);

}  // namespace needlesteer::config
