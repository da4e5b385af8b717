#include "fem/needle/rotation_jacobian.hpp"

#include <cmath>

#include "fem/needle/beam_energy.hpp"

namespace needlesteer::fem {

namespace {

// Below this angle beta and beta'/t come from their series (the closed forms cancel to the
// leading 1/t^2 terms); at 0.5 rad the first terms left out are below 1e-10 of either.
constexpr double kSeriesAngle = 0.5;

// beta(t) = 1/t^2 - cot(t/2) / (2 t) = 1/12 + t^2/720 + t^4/30240 + t^6/1209600
//                                      + t^8/47900160 + ...
double beta(double t) {
  if (t < kSeriesAngle) {
    const double t2 = t * t;
    return 1.0 / 12.0 +
           t2 * (1.0 / 720.0 + t2 * (1.0 / 30240.0 + t2 * (1.0 / 1209600.0 + t2 / 47900160.0)));
  }
  return 1.0 / (t * t) - 1.0 / (2.0 * t * std::tan(0.5 * t));
}

// beta'(t) / t = 1/360 + t^2/7560 + t^4/201600 + t^6/5987520 + ...
double beta_derivative_over_t(double t) {
  if (t < kSeriesAngle) {
    const double t2 = t * t;
    return 1.0 / 360.0 + t2 * (1.0 / 7560.0 + t2 * (1.0 / 201600.0 + t2 / 5987520.0));
  }
  const double half_sine = std::sin(0.5 * t);
  const double derivative = -2.0 / (t * t * t) + 1.0 / (4.0 * t * half_sine * half_sine) +
                            1.0 / (2.0 * t * t * std::tan(0.5 * t));
  return derivative / t;
}

}  // namespace

Eigen::Matrix3d inverse_left_jacobian(const Eigen::Vector3d& theta) {
  const Eigen::Matrix3d S = skew3<double>(theta);
  return Eigen::Matrix3d::Identity() - 0.5 * S + beta(theta.norm()) * (S * S);
}

Eigen::Matrix3d inverse_left_jacobian_transpose_derivative(const Eigen::Vector3d& theta,
                                                           const Eigen::Vector3d& m) {
  // J^-T m = m + 1/2 theta x m + beta(t) (theta (theta . m) - t^2 m).
  const double t = theta.norm();
  const double theta_m = theta.dot(m);
  const Eigen::Vector3d curl = theta * theta_m - theta.squaredNorm() * m;
  return -0.5 * skew3<double>(m) + beta_derivative_over_t(t) * curl * theta.transpose() +
         beta(t) * (theta * m.transpose() + theta_m * Eigen::Matrix3d::Identity() -
                    2.0 * m * theta.transpose());
}

}  // namespace needlesteer::fem
