#include "plant/sensor_noise.hpp"

#include <cmath>

#include <Eigen/Geometry>

namespace needlesteer::plant {

double SensorNoise::gaussian(double sigma) { return sigma * normal_(engine_); }

Eigen::Vector3d SensorNoise::position_error(double rms_m) {
  const double sigma = rms_m / std::sqrt(3.0);
  const double x = gaussian(sigma);
  const double y = gaussian(sigma);
  return {x, y, gaussian(sigma)};
}

Eigen::Vector3d SensorNoise::turned(const Eigen::Vector3d& u, double rms_rad) {
  // The two angles about axes perpendicular to u, each with sigma rms / sqrt(2).
  const Eigen::Vector3d a = u.unitOrthogonal();
  const Eigen::Vector3d b = u.cross(a);
  const double sigma = rms_rad / std::sqrt(2.0);
  const double about_a = gaussian(sigma);
  const Eigen::Vector3d spin = about_a * a + gaussian(sigma) * b;
  const double angle = spin.norm();
  if (angle == 0.0) {
    return u;
  }
  return Eigen::AngleAxisd(angle, spin / angle) * u;
}

bool SensorNoise::drops(double probability) {
  return probability > 0.0 && uniform_(engine_) < probability;
}

}  // namespace needlesteer::plant
