// Forward kinematics and Jacobian of the RV-1A model against robot-rv1a.md.
#include <numbers>
#include <random>

#include <catch2/catch.hpp>

#include "robot/serial_chain.hpp"

using needlesteer::robot::JointVector;
using needlesteer::robot::SerialChain;

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

JointVector degrees(double a, double b, double c, double d, double e, double f) {
  JointVector q;
  q << a, b, c, d, e, f;
  return q * kDeg;
}

// Reference positions are given to 0.01 mm and rotations to 1e-6: tolerances 0.01 mm and 1e-5.
void check_pose(const Eigen::Isometry3d& X_RE, const Eigen::Vector3d& p_mm,
                const Eigen::Matrix3d& R) {
  INFO("position mm: " << (X_RE.translation() * 1e3).transpose());
  INFO("rotation:\n" << X_RE.linear());
  CHECK((X_RE.translation() * 1e3 - p_mm).cwiseAbs().maxCoeff() <= 0.01);
  CHECK((X_RE.linear() - R).cwiseAbs().maxCoeff() <= 1e-5);
}

}  // namespace

TEST_CASE("RV-1A flange pose at home matches robot-rv1a.md", "[robot][fk]") {
  const SerialChain chain = SerialChain::rv1a();
  Eigen::Matrix3d R;
  R << 0, 0, 1, 0, 1, 0, -1, 0, 0;
  check_pose(chain.flange_pose(degrees(0, 0, 90, 0, 0, 0)), {232.00, 0.00, 640.00}, R);
}

TEST_CASE("RV-1A flange pose at a general posture matches robot-rv1a.md", "[robot][fk]") {
  const SerialChain chain = SerialChain::rv1a();
  Eigen::Matrix3d R;
  R << -0.863334, 0.172623, 0.474190,  //
      0.029051, 0.955116, -0.294805,   //
      -0.503797, -0.240739, -0.829598;
  check_pose(chain.flange_pose(degrees(30, 20, 100, -40, 50, 60)), {267.16, 113.31, 473.13}, R);
}

TEST_CASE("Geometric Jacobian matches central differences of forward kinematics",
          "[robot][jacobian]") {
  const SerialChain chain = SerialChain::rv1a();
  const Eigen::Vector3d p_EP(0.01, -0.02, 0.14);  // a needle-tip-like point on the flange
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  // Central differences with h = 1e-6 rad have truncation error ~h^2 * |p| ~ 1e-13 and rounding
  // error ~1e-16 * 0.5 m / h ~ 1e-10: a tolerance of 1e-8 is safely above both.
  constexpr double h = 1e-6;
  for (int sample = 0; sample < 50; ++sample) {
    const auto& limits = chain.limits();
    JointVector q;
    for (int i = 0; i < 6; ++i) {
      q[i] = limits.lower_rad[i] + unit(rng) * (limits.upper_rad[i] - limits.lower_rad[i]);
    }
    const auto frames = chain.forward_kinematics(q);
    const Eigen::Vector3d p_RP = frames[6] * p_EP;
    const auto J = SerialChain::geometric_jacobian(frames, p_RP);
    for (int i = 0; i < 6; ++i) {
      JointVector dq = JointVector::Zero();
      dq[i] = h;
      const Eigen::Isometry3d X_plus = chain.flange_pose(q + dq);
      const Eigen::Isometry3d X_minus = chain.flange_pose(q - dq);
      const Eigen::Vector3d v_fd = (X_plus * p_EP - X_minus * p_EP) / (2 * h);
      // Angular velocity from the skew part of dR/dq R^T.
      const Eigen::Matrix3d W =
          (X_plus.linear() - X_minus.linear()) / (2 * h) * frames[6].linear().transpose();
      const Eigen::Vector3d w_fd(W(2, 1), W(0, 2), W(1, 0));
      INFO("sample " << sample << " joint " << i);
      CHECK((J.block<3, 1>(0, i) - v_fd).norm() <= 1e-8);
      CHECK((J.block<3, 1>(3, i) - w_fd).norm() <= 1e-8);
    }
  }
}
