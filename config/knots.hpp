#pragma once
// Piecewise-linear functions of time given by knots (scenario keys such as run.setpoint_schedule
// and replay.push).
#include <vector>

#include "config/scenario.hpp"

namespace needlesteer::config {

/// The value at t_s: linear between knots, held before the first and after the last. Knots are
/// non-empty with increasing times (the loader checks).
double interpolate(const std::vector<Knot>& knots, double t_s);

/// The progress setpoint c(t) in [0, 1] of a run: run.setpoint_schedule when given, else
/// run.setpoint_speed_per_s from 0.
double setpoint_at(const RunConfig& run, double t_s);

/// When c first reaches 1 (s).
double setpoint_end_s(const RunConfig& run);

}  // namespace needlesteer::config
