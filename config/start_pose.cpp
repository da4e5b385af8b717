#include "config/start_pose.hpp"

#include <sstream>

#include "config/config_error.hpp"
#include "config/range.hpp"
#include "config/scenario_geometry.hpp"

namespace needlesteer::config {

Eigen::Isometry3d tip_in_flange(const RobotConfig& robot, const NeedleConfig& needle) {
  return robot.X_EB * Eigen::Translation3d(0.0, 0.0, needle.length_m);
}

StartPose plan_start_pose(const Scenario& scenario) {
  StartPose start;
  const Eigen::Isometry3d& X_WG = scenario.gel.X_WG;
  start.p_WEntry = X_WG * entry_point_G(scenario.gel, scenario.trajectory);
  start.u_WPath = X_WG.linear() * first_tangent_G(scenario.trajectory);

  const Eigen::Isometry3d X_RW = scenario.robot.X_WR.inverse();
  robot::IkTarget target;
  target.axis_only = true;
  start.p_RTipTarget = X_RW * (start.p_WEntry - scenario.run.start_standoff_m * start.u_WPath);
  target.X_RT.translation() = start.p_RTipTarget;
  // Only the z axis of the target matters (axis_only); complete it to any rotation.
  const Eigen::Vector3d u_RPath = X_RW.linear() * start.u_WPath;
  target.X_RT.linear() =
      Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), u_RPath).toRotationMatrix();

  const Eigen::Isometry3d X_ETip = tip_in_flange(scenario.robot, scenario.needle);
  const robot::SerialChain& chain = scenario.robot.chain;
  start.ik = robot::solve_ik(chain, X_ETip, target, scenario.robot.start_q_hint_rad);
  start.X_RE = chain.flange_pose(start.ik.q_rad);
  start.X_RB = start.X_RE * scenario.robot.X_EB;
  start.X_RTip = start.X_RE * X_ETip;
  return start;
}

StartPose require_reachable_start(const Scenario& scenario) {
  StartPose start = plan_start_pose(scenario);
  if (!start.ik.converged) {
    std::ostringstream out;
    out << scenario.trajectory.source << ": start pose (needle tip at "
        << format_vector(start.p_RTipTarget) << " m in the robot base frame, pointing along "
        << format_vector(start.u_WPath) << " in the world) is " << robot::describe(start.ik)
        << "; move the gel (gel.position_m), the robot (robot.base_position_m) or the path "
           "(trajectory.points_m)";
    throw ConfigError(out.str());
  }
  return start;
}

}  // namespace needlesteer::config
