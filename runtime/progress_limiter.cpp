#include "runtime/progress_limiter.hpp"

#include <algorithm>
#include <cmath>

namespace needlesteer::runtime {

ProgressLimiter::ProgressLimiter(const config::RunConfig& run)
    : max_rate_per_s_(run.max_progress_rate_per_s), period_s_(1.0 / run.rate_Hz) {}

double ProgressLimiter::follow(double setpoint, double now_s, double factor) {
  // In whole periods (at least one): a cycle woken a little late or early may change c by as much
  // as any other, so that the same setpoints give the same c bit for bit however loaded the
  // machine; cycles skipped after an overrun still count.
  const double periods =
      following_ ? std::max(1.0, std::round((now_s - last_s_) / period_s_)) : 1.0;
  const double elapsed_s = periods * period_s_;
  last_s_ = now_s;
  following_ = true;
  const double largest = max_rate_per_s_ * elapsed_s;
  const double change = setpoint - progress_;
  if (std::abs(change) > largest) {
    ++limited_cycles_;
    progress_ += factor * std::copysign(largest, change);
  } else {
    // At full pace c is the setpoint itself (no rounding drift from adding changes). Slowed, c
    // closes a share of the gap each cycle, which never closes it: within kArrived of the
    // setpoint it is the setpoint (else c would stop one rounding short of 1, never at the end).
    const double paced = progress_ + factor * change;
    progress_ = factor == 1.0 || std::abs(setpoint - paced) <= kArrived ? setpoint : paced;
  }
  return progress_;
}

void ProgressLimiter::hold() { following_ = false; }

void ProgressLimiter::restart() {
  progress_ = 0.0;
  following_ = false;
}

}  // namespace needlesteer::runtime
