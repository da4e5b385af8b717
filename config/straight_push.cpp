#include "config/straight_push.hpp"

#include <cmath>

#include "config/config_error.hpp"
#include "config/knots.hpp"
#include "config/range.hpp"

namespace needlesteer::config {

robot::JointTrajectory straight_push(const Scenario& scenario, const StartPose& start) {
  const std::vector<Knot>& push = scenario.replay.push;
  const double dt = 1.0 / scenario.run.rate_Hz;
  const auto steps = static_cast<int>(std::ceil(push.back().t_s / dt - 1e-9));
  robot::IkTarget target;
  robot::IkOptions options;
  options.restarts = 0;  // stay on the branch of the previous sample
  robot::JointTrajectory trajectory;
  robot::JointVector q = start.ik.q_rad;
  for (int k = 0; k <= steps; ++k) {
    const double t = k * dt;
    target.X_RT = start.X_RB;
    target.X_RT.translation() += interpolate(push, t) * start.X_RB.linear().col(2);
    const robot::IkResult ik =
        robot::solve_ik(scenario.robot.chain, scenario.robot.X_EB, target, q, options);
    if (!ik.converged) {
      throw ConfigError(scenario.source + ": replay.push: at t = " + format_rounded(t, 3) +
                        " s the needle base is " + robot::describe(ik));
    }
    q = ik.q_rad;
    trajectory.add(t, q);
  }
  return trajectory;
}

}  // namespace needlesteer::config
