#pragma once
// How fast an insertion may progress: the one rule for every program that drives a session
// (needlesteerd from its setpoint topic, `needlesteer run` from the scenario's schedule). The
// controller follows the setpoint's c, its changes limited to run.max_progress_rate_per_s (a jump
// ramps instead, and the cycles so limited are counted), and scaled by the session's progress
// factor, so that a compliance worker behind slows the insertion to its pace (0 holds it).
#include <cstdint>

#include "config/scenario.hpp"

namespace needlesteer::runtime {

class ProgressLimiter {
 public:
  /// A slowed c this close to its setpoint takes it (75 nm on a 75 mm path).
  static constexpr double kArrived = 1e-9;

  /// run: its max_progress_rate_per_s and rate_Hz (the cycle's period).
  explicit ProgressLimiter(const config::RunConfig& run);

  /// The c to follow after a cycle that ends at now_s (any monotonic clock, s), toward the
  /// setpoint; factor in [0, 1] is the session's progress factor. The time since the previous
  /// follow(), in whole periods (at least one; one after a hold or a restart), bounds the change.
  /// Real-time safe.
  double follow(double setpoint, double now_s, double factor);
  /// The insertion does not step this cycle: c stays, and the next follow() counts one period
  /// (the time held is no licence to jump). Real-time safe.
  void hold();
  /// A new insertion: c = 0. Real-time safe.
  void restart();

  [[nodiscard]] double progress() const { return progress_; }
  /// The cycles whose change was cut to the rate limit.
  [[nodiscard]] std::uint32_t limited_cycles() const { return limited_cycles_; }

 private:
  double max_rate_per_s_;
  double period_s_;
  double progress_ = 0.0;
  double last_s_ = 0.0;
  bool following_ = false;  ///< last_s_ is the previous follow()'s time
  std::uint32_t limited_cycles_ = 0;
};

}  // namespace needlesteer::runtime
