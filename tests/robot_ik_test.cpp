// Inverse kinematics round trips and failure reporting.
#include <numbers>
#include <random>

#include <catch2/catch.hpp>

#include "robot/inverse_kinematics.hpp"
#include "robot/rotation.hpp"

using namespace needlesteer::robot;

namespace {

JointVector random_q(const JointLimits& limits, std::mt19937& rng) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  JointVector q;
  for (int i = 0; i < 6; ++i) {
    q[i] = limits.lower_rad[i] + unit(rng) * (limits.upper_rad[i] - limits.lower_rad[i]);
  }
  return q;
}

Eigen::Isometry3d needle_tool() {
  Eigen::Isometry3d X_ET = Eigen::Isometry3d::Identity();
  X_ET.translation() << 0.0, 0.0, 0.14;  // 20 mm holder + 120 mm needle
  return X_ET;
}

}  // namespace

TEST_CASE("IK round trip on seeded random reachable poses", "[robot][ik]") {
  const SerialChain chain = SerialChain::rv1a();
  const Eigen::Isometry3d X_ET = needle_tool();
  std::mt19937 rng(42);
  for (int sample = 0; sample < 100; ++sample) {
    const JointVector q_true = random_q(chain.limits(), rng);
    IkTarget target;
    target.X_RT = chain.flange_pose(q_true) * X_ET;
    const IkResult result = solve_ik(chain, X_ET, target, chain.limits().middle());
    INFO("sample " << sample << ": " << describe(result));
    REQUIRE(result.converged);
    const Eigen::Isometry3d X_RT = chain.flange_pose(result.q_rad) * X_ET;
    CHECK((X_RT.translation() - target.X_RT.translation()).norm() <= 1e-6);
    CHECK(rotation_vector(X_RT.linear() * target.X_RT.linear().transpose()).norm() <= 1e-6);
    CHECK(chain.limits().contains(result.q_rad));
  }
}

TEST_CASE("IK axis-only target leaves the roll free", "[robot][ik]") {
  const SerialChain chain = SerialChain::rv1a();
  const Eigen::Isometry3d X_ET = needle_tool();
  IkTarget target;
  target.axis_only = true;
  target.X_RT.translation() << 0.30, 0.02, 0.105;
  target.X_RT.linear() = rotation_from_rpy({0.1, std::numbers::pi, 0.0});  // z about -z: downward
  JointVector seed;
  seed << 0, 0, 90, 0, 0, 0;
  seed *= std::numbers::pi / 180.0;
  const IkResult result = solve_ik(chain, X_ET, target, seed);
  INFO(describe(result));
  REQUIRE(result.converged);
  const Eigen::Isometry3d X_RT = chain.flange_pose(result.q_rad) * X_ET;
  CHECK((X_RT.translation() - target.X_RT.translation()).norm() <= 1e-6);
  CHECK(X_RT.linear().col(2).dot(target.X_RT.linear().col(2)) >= std::cos(1e-6));
}

TEST_CASE("IK reports an unreachable pose with its remaining error", "[robot][ik]") {
  const SerialChain chain = SerialChain::rv1a();
  IkTarget target;
  target.X_RT.translation() << 1.5, 0.0, 0.3;  // far beyond the ~0.45 m reach
  IkOptions options;
  options.restarts = 4;
  const IkResult result = solve_ik(chain, needle_tool(), target, chain.limits().middle(), options);
  CHECK_FALSE(result.converged);
  CHECK(result.position_error_m > 0.8);
  CHECK(chain.limits().contains(result.q_rad));
  CHECK_THAT(describe(result), Catch::Matchers::Contains("not reachable within the joint limits"));
}
