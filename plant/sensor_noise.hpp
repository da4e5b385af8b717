#pragma once
// The plant's sensors' randomness (ARCHITECTURE.md section 5b): Gaussian noise and dropouts from a
// seeded engine, so that a run with the same seed reproduces to the last digit (one engine per
// sensor: enabling one does not change another's sequence).
#include <cstdint>
#include <random>

#include <Eigen/Core>

namespace needlesteer::plant {

class SensorNoise {
 public:
  explicit SensorNoise(std::uint64_t seed) : engine_(seed) {}

  /// A Gaussian position error whose 3D RMS is rms_m (sigma rms / sqrt(3) on each axis).
  Eigen::Vector3d position_error(double rms_m);
  /// The unit vector u turned by a Gaussian angle whose RMS is rms_rad about a random axis
  /// perpendicular to it.
  Eigen::Vector3d turned(const Eigen::Vector3d& u, double rms_rad);
  /// Gaussian, sigma.
  double gaussian(double sigma);
  /// True with the given probability (a reading lost).
  bool drops(double probability);

 private:
  std::mt19937_64 engine_;
  std::normal_distribution<double> normal_{0.0, 1.0};
  std::uniform_real_distribution<double> uniform_{0.0, 1.0};
};

}  // namespace needlesteer::plant
