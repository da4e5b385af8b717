// The kinematics the control thread will call make no heap allocation.
#include <catch2/catch.hpp>

#include "allocation_counter.hpp"
#include "robot/serial_chain.hpp"

using needlesteer::robot::JointVector;
using needlesteer::robot::SerialChain;
using needlesteer::testing::AllocationScope;

TEST_CASE("Forward kinematics, Jacobian and limits allocate nothing", "[robot][realtime]") {
  const SerialChain chain = SerialChain::rv1a();
  JointVector q;
  q << 0.1, 0.2, 1.6, -0.3, 0.4, 0.5;
  const Eigen::Vector3d p_EP(0.0, 0.0, 0.14);
  double sink = 0.0;
  {
    const auto warm_up = chain.forward_kinematics(q);  // first call may touch lazy statics
    sink += warm_up[6].translation().x();
  }
  const AllocationScope scope;
  for (int i = 0; i < 100; ++i) {
    q[0] += 1e-3;
    const auto frames = chain.forward_kinematics(q);
    const auto J = SerialChain::geometric_jacobian(frames, frames[6] * p_EP);
    const JointVector clamped = chain.limits().clamp(q + J.row(0).transpose());
    sink += clamped.sum() + (chain.limits().contains(clamped) ? 1.0 : 0.0);
  }
  CHECK(scope.allocations() == 0);
  CHECK(sink != 0.0);

  const AllocationScope control;         // the counter itself works
  int* volatile allocated = new int(3);  // volatile: the compiler may not elide the pair
  delete allocated;
  CHECK(control.allocations() == 1);
  // Eigen's dynamic matrices allocate with std::malloc, not operator new: counted too.
  const AllocationScope eigen;
  const Eigen::VectorXd dynamic = Eigen::VectorXd::Constant(100, q[0]);
  CHECK(eigen.allocations() == 1);
  CHECK(dynamic.sum() > 0.0);
}
