// Cost of the robot model: forward kinematics and Jacobian (called on every control step and
// every Jacobian column) and the start-pose inverse kinematics (called once per run).
// Run: build/bench/kinematics_bench (Release build).
#include <cstdio>

#include "bench/timing.hpp"
#include "robot/inverse_kinematics.hpp"

int main() {
  using namespace needlesteer;
  const robot::SerialChain chain = robot::SerialChain::rv1a();
  robot::JointVector q;
  q << 0.0, 0.8, 2.2, 0.0, 0.1, 0.0;
  Eigen::Isometry3d X_ET = Eigen::Isometry3d::Identity();
  X_ET.translation().z() = 0.14;
  volatile double sink = 0.0;

  const double fk_ns = bench::median_ns_per_call([&] {
    q[0] += 1e-9;
    sink = sink + chain.forward_kinematics(q)[6].translation().x();
  });
  const double jacobian_ns = bench::median_ns_per_call([&] {
    q[0] += 1e-9;
    const auto frames = chain.forward_kinematics(q);
    sink =
        sink + robot::SerialChain::geometric_jacobian(frames, frames[6] * X_ET.translation())(0, 0);
  });
  robot::IkTarget target;
  target.axis_only = true;
  target.X_RT.translation() << 0.30, 0.0, 0.105;
  target.X_RT.linear() = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).toRotationMatrix();
  robot::JointVector seed;
  seed << 0.0, 0.5, 2.1, 0.0, 0.5, 0.0;
  const double ik_ns = bench::median_ns_per_call(
      [&] { sink = sink + robot::solve_ik(chain, X_ET, target, seed).q_rad[1]; }, 21, 20);

  std::printf("machine: %s\n\n", bench::machine_description().c_str());
  std::printf("| operation | median time per call |\n|---|---|\n");
  std::printf("| forward kinematics (7 frames) | %.0f ns |\n", fk_ns);
  std::printf("| forward kinematics + geometric Jacobian | %.0f ns |\n", jacobian_ns);
  std::printf("| start-pose IK (axis target, from the hint) | %.1f us |\n", ik_ns * 1e-3);
  return sink == 12345.0 ? 1 : 0;
}
