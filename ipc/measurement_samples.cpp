#include "ipc/measurement_samples.hpp"

#include <algorithm>

#include "ipc/stamp.hpp"

namespace needlesteer::ipc {

static_assert(kMaxMarkers == fem::kMaxMarkers, "MarkerMeasurement_ carries fem's markers");

TipMeasurement to_sample(const fem::TipMeasurement& tip, std::uint32_t sequence_number) {
  TipMeasurement sample{};
  sample.stamp = to_stamp(tip.t_s);
  sample.sequence_number = sequence_number;
  Eigen::Map<Eigen::Vector3d>(sample.position_w_m) = tip.p_WTip;
  Eigen::Map<Eigen::Vector3d>(sample.direction_w) = tip.u_WTip;
  return sample;
}

MarkerMeasurement to_sample(const fem::MarkerMeasurement& markers, std::uint32_t sequence_number) {
  MarkerMeasurement sample{};
  sample.stamp = to_stamp(markers.t_s);
  sample.sequence_number = sequence_number;
  sample.count = static_cast<std::uint32_t>(std::clamp(markers.count, 0, kMaxMarkers));
  for (std::uint32_t i = 0; i < sample.count; ++i) {
    Eigen::Map<Eigen::Vector3d>(&sample.positions_w_m[3 * i]) = markers.p_W[i];
  }
  return sample;
}

fem::TipMeasurement from_sample(const TipMeasurement& sample) {
  return {stamp_s(sample.stamp), Eigen::Map<const Eigen::Vector3d>(sample.position_w_m),
          Eigen::Map<const Eigen::Vector3d>(sample.direction_w)};
}

fem::MarkerMeasurement from_sample(const MarkerMeasurement& sample) {
  fem::MarkerMeasurement markers;
  markers.t_s = stamp_s(sample.stamp);
  markers.count = static_cast<int>(std::min<std::uint32_t>(sample.count, kMaxMarkers));
  for (int i = 0; i < markers.count; ++i) {
    markers.p_W[static_cast<std::size_t>(i)] =
        Eigen::Map<const Eigen::Vector3d>(&sample.positions_w_m[3 * i]);
  }
  return markers;
}

}  // namespace needlesteer::ipc
