// The one progress rule (runtime/progress_limiter.hpp): the setpoint followed, its changes
// limited to run.max_progress_rate_per_s over the time since the last cycle and scaled by the
// session's progress factor.
#include <catch2/catch.hpp>

#include "runtime/progress_limiter.hpp"

using needlesteer::runtime::ProgressLimiter;

namespace {

// 40 Hz, at most 0.1 per second: 0.0025 a period.
ProgressLimiter limiter() {
  needlesteer::config::RunConfig run;
  run.rate_Hz = 40.0;
  run.max_progress_rate_per_s = 0.1;
  return ProgressLimiter(run);
}

constexpr double kPeriod_s = 0.025;

}  // namespace

TEST_CASE("ProgressLimiter: a setpoint within the rate is followed exactly", "[runtime]") {
  ProgressLimiter progress = limiter();
  double t_s = 100.0;
  for (int k = 1; k <= 40; ++k) {
    t_s += kPeriod_s;
    CHECK(progress.follow(0.05 * k * kPeriod_s, t_s, 1.0) == 0.05 * k * kPeriod_s);
  }
  CHECK(progress.limited_cycles() == 0);
}

TEST_CASE("ProgressLimiter: a jump ramps at the rate over the elapsed time, and is counted",
          "[runtime]") {
  ProgressLimiter progress = limiter();
  CHECK(progress.follow(1.0, 10.0, 1.0) == Approx(0.0025).margin(1e-15));  // one period
  CHECK(progress.follow(1.0, 10.1, 1.0) == Approx(0.0125).margin(1e-12));  // 0.1 s later
  CHECK(progress.follow(0.0, 10.125, 1.0) == Approx(0.01).margin(1e-12));  // back down, limited
  CHECK(progress.limited_cycles() == 3);
  CHECK(progress.follow(0.009, 10.15, 1.0) == 0.009);  // within the rate again: exact
  CHECK(progress.limited_cycles() == 3);
}

TEST_CASE("ProgressLimiter: the progress factor scales the change, and 0 holds", "[runtime]") {
  ProgressLimiter progress = limiter();
  CHECK(progress.follow(0.002, 1.0, 0.5) == Approx(0.001).margin(1e-15));
  CHECK(progress.follow(1.0, 1.025, 0.5) == Approx(0.001 + 0.5 * 0.0025).margin(1e-15));
  const double held = progress.progress();
  CHECK(progress.follow(1.0, 1.05, 0.0) == held);
}

TEST_CASE("ProgressLimiter: slowed, c still reaches its setpoint exactly, in finite time",
          "[runtime]") {
  // A quarter of the gap a cycle never closes it: without the snap c stopped one rounding below 1
  // and the insertion never reached its end.
  needlesteer::config::RunConfig run;
  run.rate_Hz = 40.0;
  run.max_progress_rate_per_s = 100.0;  // no rate limit here: the gap alone
  ProgressLimiter progress(run);
  REQUIRE(progress.follow(0.999, 1.0, 1.0) == 0.999);
  double c = 0.0;
  int cycles = 0;
  for (; cycles < 200 && c != 1.0; ++cycles) {
    c = progress.follow(1.0, 1.0 + 0.025 * (cycles + 1), 0.25);
  }
  CHECK(c == 1.0);
  CHECK(cycles < 100);  // 0.001 * 0.75^k falls below 1e-9 at k = 49
}

TEST_CASE("ProgressLimiter: time held is no licence to jump, and a restart is c = 0", "[runtime]") {
  ProgressLimiter progress = limiter();
  progress.follow(0.0025, 1.0, 1.0);
  progress.hold();  // 60 s of HOLD, then a setpoint far ahead: one period's change only
  CHECK(progress.follow(1.0, 61.0, 1.0) == Approx(0.005).margin(1e-15));
  progress.restart();
  CHECK(progress.progress() == 0.0);
  CHECK(progress.follow(1.0, 62.0, 1.0) == Approx(0.0025).margin(1e-15));
}
