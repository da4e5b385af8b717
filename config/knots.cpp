#include "config/knots.hpp"

#include <algorithm>

namespace needlesteer::config {

double interpolate(const std::vector<Knot>& knots, double t_s) {
  if (t_s <= knots.front().t_s) {
    return knots.front().value;
  }
  const auto after = std::upper_bound(knots.begin(), knots.end(), t_s,
                                      [](double t, const Knot& k) { return t < k.t_s; });
  if (after == knots.end()) {
    return knots.back().value;
  }
  const Knot& a = *(after - 1);
  const double s = (t_s - a.t_s) / (after->t_s - a.t_s);
  return a.value + s * (after->value - a.value);
}

double setpoint_at(const RunConfig& run, double t_s) {
  if (!run.setpoint_schedule.empty()) {
    return std::clamp(interpolate(run.setpoint_schedule, t_s), 0.0, 1.0);
  }
  return std::clamp(run.setpoint_speed_per_s * t_s, 0.0, 1.0);
}

double setpoint_end_s(const RunConfig& run) {
  if (run.setpoint_schedule.empty()) {
    return 1.0 / run.setpoint_speed_per_s;
  }
  for (const Knot& knot : run.setpoint_schedule) {
    if (knot.value >= 1.0) {
      return knot.t_s;
    }
  }
  return run.setpoint_schedule.back().t_s;
}

}  // namespace needlesteer::config
