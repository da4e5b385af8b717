#pragma once
// The robot's start configuration: the needle tip a short standoff in front of the path's entry
// point, the needle aligned with the path's first tangent (its roll left free), found by inverse
// kinematics from the scenario's start hint.
#include <string_view>

#include <Eigen/Geometry>

#include "config/scenario.hpp"
#include "robot/inverse_kinematics.hpp"

namespace needlesteer::config {

struct StartPose {
  Eigen::Vector3d p_WEntry = Eigen::Vector3d::Zero();  ///< entry point on the gel surface
  Eigen::Vector3d u_WPath = Eigen::Vector3d::UnitZ();  ///< first tangent of the path
  Eigen::Vector3d p_RTipTarget = Eigen::Vector3d::Zero();
  robot::IkResult ik;
  Eigen::Isometry3d X_RE = Eigen::Isometry3d::Identity();    ///< flange, as reached
  Eigen::Isometry3d X_RB = Eigen::Isometry3d::Identity();    ///< needle base, as reached
  Eigen::Isometry3d X_RTip = Eigen::Isometry3d::Identity();  ///< needle tip (straight needle)
};

/// X_ETip: the tip of the straight needle in the flange frame.
Eigen::Isometry3d tip_in_flange(const RobotConfig& robot, const NeedleConfig& needle);

/// Solves for the start pose; check result.ik.converged.
StartPose plan_start_pose(const Scenario& scenario);

/// plan_start_pose, or a ConfigError located at where when the start is out of reach.
StartPose require_reachable_start(const Scenario& scenario, std::string_view where);

}  // namespace needlesteer::config
