#include "fem/sim/gel_row_columns.hpp"

#include "fem/sim/gel_linearization.hpp"

namespace needlesteer::fem {

double GelRowColumns::row_times(const GelLinearization& linearization, int free_dof,
                                const ConstraintVector& lambda) const {
  double sum = 0.0;
  for (int j = 0; j < rows; ++j) {
    const auto r = static_cast<std::size_t>(j);
    if (point[r] >= 0) {
      sum -= lambda[j] *
             linearization.columns.row(free_dof).segment<3>(3 * point[r]).dot(direction[r]);
    }
  }
  return sum;
}

void GelRowColumns::add_motion(const GelLinearization& linearization, double scale,
                               const ConstraintVector& lambda, Eigen::VectorXd& dx) const {
  // The rows' forces summed per point (an anchor's three rows share one), then G_p times each.
  std::array<int, kMaxConstraintRows> points{};
  std::array<Eigen::Vector3d, kMaxConstraintRows> forces{};
  std::size_t count = 0;
  for (int j = 0; j < rows; ++j) {
    const auto r = static_cast<std::size_t>(j);
    if (point[r] < 0) {
      continue;
    }
    std::size_t at = 0;
    while (at < count && points[at] != point[r]) {
      ++at;
    }
    if (at == count) {
      points[count] = point[r];
      forces[count++].setZero();
    }
    forces[at] += lambda[j] * direction[r];
  }
  for (std::size_t i = 0; i < count; ++i) {
    dx.noalias() -= scale * (linearization.columns.middleCols<3>(3 * points[i]) * forces[i]);
  }
}

}  // namespace needlesteer::fem
