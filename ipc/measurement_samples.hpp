#pragma once
// The closed loop's measurements (fem/inverse/registration.hpp) as DDS samples and back: the tip
// tracker's reading on rt/needlesteer/tip_measurement, the gel markers' on
// rt/needlesteer/marker_measurement. Times are wall-clock seconds (ipc/stamp.hpp). Real-time safe
// (fixed-size copies).
#include <cstdint>

#include "fem/inverse/registration.hpp"
#include "ipc/topics.hpp"

namespace needlesteer::ipc {

TipMeasurement to_sample(const fem::TipMeasurement& tip, std::uint32_t sequence_number);
MarkerMeasurement to_sample(const fem::MarkerMeasurement& markers, std::uint32_t sequence_number);

/// A sample the reader accepted (ipc/sample_checks.hpp) as the registration takes it.
fem::TipMeasurement from_sample(const TipMeasurement& sample);
fem::MarkerMeasurement from_sample(const MarkerMeasurement& sample);

}  // namespace needlesteer::ipc
