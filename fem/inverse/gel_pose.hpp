#pragma once
// Registration of the gel's pose from its tracked markers, before the needle touches it
// (docs/controller.md, "Closed loop"): while the gel is at rest, every difference between where
// the markers are measured and where the model has them is the gel's placement, not its
// deformation. The markers' mean measured positions give the rigid transform X_WM from the model's
// frame M (the gel where the scenario put it) to the robot's world W (where the robot's base and
// every sensor reading are): the least-squares rotation and translation (Umeyama's method; the
// translation alone with fewer than three markers). The controller then keeps its model in M and
// places the robot in it through X_MW (fem::InsertionData::X_MW), so that the needle meets the
// model's gel where the real needle will meet the real one.
// Fixed-size: real-time safe.
#include <array>
#include <optional>

#include <Eigen/Geometry>

#include "fem/constraint/constraint_space.hpp"
#include "fem/inverse/registration.hpp"

namespace needlesteer::fem {

class GelPoseEstimate {
 public:
  /// The markers' material points at rest, in M (the first `count` of p_M).
  GelPoseEstimate(std::array<Eigen::Vector3d, kMaxMarkers> p_M, int count);

  /// One accepted reading of every marker (in W), all taken at rest.
  void add(const MarkerMeasurement& markers);
  /// The gel's pose from the readings so far: none before min_readings of them. Its translation
  /// and its rotation each only where they stand out of the readings' noise (noise_rms_m, 3D RMS
  /// of one marker's reading): beyond the 99 % quantile of what the noise alone would give (a
  /// rotation from a few noisy readings of markers 30 mm apart turned the model's needle by
  /// milliradians, and cost a matched plant 0.2 mm with a 1 mm tracker); otherwise the identity.
  [[nodiscard]] std::optional<Eigen::Isometry3d> X_WM(int min_readings,
                                                      double noise_rms_m = 0.0) const;
  [[nodiscard]] int readings() const { return readings_; }
  /// The mean of the readings of marker i so far (W).
  [[nodiscard]] Eigen::Vector3d mean_W(int i) const;

 private:
  std::array<Eigen::Vector3d, kMaxMarkers> p_M_;
  std::array<Eigen::Vector3d, kMaxMarkers> sum_W_{};
  int count_;
  int readings_ = 0;
};

}  // namespace needlesteer::fem
