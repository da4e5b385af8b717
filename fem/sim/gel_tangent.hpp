#pragma once
// The gel's factorised tangent at a configuration and its free motion (paper eqs. 4-6 on the gel
// side): K_v(x) assembled and factorised by CHOLMOD (symbolic analysis once, at construction),
// dx_free = K_v^-1 (-f_int(x)) over the free dofs. The sync step computes it every step; in the
// async mode the compliance worker does (fem/sim/gel_linearization.hpp).
#include "fem/sim/fault_text.hpp"

#include "fem/gel/gel_model.hpp"
#include "fem/solve/sparse_cholesky.hpp"

namespace needlesteer::fem {

struct GelTangent {
  explicit GelTangent(const GelModel& gel);

  /// K_v and f_int at x with the given tangent (consistent falls back to eq. (1) where it is not
  /// positive definite), factorised, and the free motion into dx_free. False with the fault when
  /// the tangent cannot be factorised.
  bool linearize(const GelModel& gel, const Eigen::Matrix3Xd& x, Tangent tangent,
                 Eigen::VectorXd& dx_free, FaultText& fault);

  GelAssembly assembly;
  SymmetricLower K;
  SparseCholesky factor;
  Eigen::VectorXd f_int;  ///< internal forces, all gel dofs
  Eigen::VectorXd b;      ///< -f_int over the free dofs
};

}  // namespace needlesteer::fem
