#include "fem/sim/gel_tangent.hpp"

namespace needlesteer::fem {

GelTangent::GelTangent(const GelModel& gel) : assembly(gel), K(assembly.pattern()) {
  factor.analyze(K);
  f_int.setZero(gel.dof_count());
  b.setZero(gel.free_count);
}

bool GelTangent::linearize(const GelModel& gel, const Eigen::Matrix3Xd& x, Tangent tangent,
                           Eigen::VectorXd& dx_free, FaultText& fault) {
  assembly.assemble(gel, x, tangent, K, f_int);
  FactorStatus status = factor.factorize(K);
  if (!status.ok && tangent == Tangent::consistent) {
    assembly.assemble(gel, x, Tangent::corotated, K, f_int);
    status = factor.factorize(K);
  }
  if (!status.ok) {
    fault.format("gel tangent is not positive definite: %s", status.message.c_str());
    return false;
  }
  for (std::size_t dof = 0; dof < gel.free_index.size(); ++dof) {
    const int k = gel.free_index[dof];
    if (k >= 0) {
      b[k] = -f_int[static_cast<Eigen::Index>(dof)];
    }
  }
  factor.solve(b, dx_free);
  return true;
}

}  // namespace needlesteer::fem
