// The daemon's pure parts: the state machine of ARCHITECTURE.md section 3, the control cycle's
// schedule on absolute deadlines (overruns counted, missed deadlines skipped), and the
// percentiles of its status.
#include <vector>

#include <catch2/catch.hpp>

#include "daemon/daemon_state.hpp"
#include "daemon/recent_times.hpp"
#include "runtime/cycle_clock.hpp"
#include "runtime/percentiles.hpp"

using needlesteer::daemon::Event;
using needlesteer::daemon::State;
using needlesteer::daemon::StateMachine;
using needlesteer::runtime::CycleClock;

TEST_CASE("State machine: an insertion from IDLE to DONE", "[daemon]") {
  StateMachine machine;
  CHECK(machine.state() == State::idle);
  CHECK_FALSE(machine.handle(Event::start));  // nothing to insert along yet
  CHECK(machine.handle(Event::trajectory));
  CHECK(machine.state() == State::ready);
  CHECK(machine.handle(Event::trajectory));  // replaced before the start
  CHECK_FALSE(machine.stepping());
  CHECK(machine.handle(Event::start));
  CHECK(machine.state() == State::approach);
  CHECK(machine.stepping());
  CHECK_FALSE(machine.handle(Event::trajectory));  // not while inserting
  CHECK(machine.handle(Event::entered_gel));
  CHECK(machine.state() == State::inserting);
  CHECK(machine.handle(Event::reached_end));
  CHECK(machine.state() == State::done);
  CHECK_FALSE(machine.stepping());
  CHECK(machine.handle(Event::reset));
  CHECK(machine.state() == State::ready);
}

TEST_CASE("State machine: HOLD until every reason to hold is gone", "[daemon]") {
  StateMachine machine;
  machine.handle(Event::trajectory);
  machine.handle(Event::start);
  CHECK(machine.handle(Event::pause));
  CHECK(machine.state() == State::hold);
  CHECK_FALSE(machine.stepping());
  CHECK_FALSE(machine.handle(Event::pause));
  CHECK(machine.handle(Event::setpoint_stale));
  CHECK(machine.handle(Event::resume));
  CHECK(machine.state() == State::hold);  // the setpoint is still stale
  CHECK(machine.handle(Event::setpoint_fresh));
  CHECK(machine.state() == State::approach);  // back where it held: outside the gel

  machine.handle(Event::entered_gel);
  CHECK(machine.handle(Event::setpoint_stale));
  CHECK(machine.state() == State::hold);
  CHECK_FALSE(machine.handle(Event::resume));  // not paused
  CHECK(machine.handle(Event::setpoint_fresh));
  CHECK(machine.state() == State::inserting);
}

TEST_CASE("State machine: a stale measurement holds with the others, until a fresh one",
          "[daemon]") {
  StateMachine machine;
  machine.handle(Event::trajectory);
  CHECK_FALSE(machine.handle(Event::measurement_stale));  // nothing runs in READY
  machine.handle(Event::start);
  machine.handle(Event::entered_gel);
  CHECK(machine.handle(Event::measurement_stale));
  CHECK(machine.state() == State::hold);
  CHECK(machine.measurement_stale());
  CHECK_FALSE(machine.handle(Event::measurement_stale));  // already
  CHECK(machine.handle(Event::setpoint_stale));
  CHECK(machine.handle(Event::measurement_fresh));
  CHECK(machine.state() == State::hold);  // the setpoint still stale
  CHECK_FALSE(machine.measurement_stale());
  CHECK(machine.setpoint_stale());
  CHECK(machine.handle(Event::setpoint_fresh));
  CHECK(machine.state() == State::inserting);
  CHECK_FALSE(machine.handle(Event::measurement_fresh));  // not held for it
  // A new start clears every reason: an abort in a measurement HOLD, then reset and start.
  machine.handle(Event::measurement_stale);
  CHECK(machine.handle(Event::abort));
  machine.handle(Event::reset);
  machine.handle(Event::start);
  CHECK(machine.state() == State::approach);
  CHECK_FALSE(machine.measurement_stale());
  CHECK(to_string(Event::measurement_fresh) == "measurement_fresh");
  CHECK(to_string(Event::fault) == "fault");
}

TEST_CASE("State machine: a compliance worker behind holds, with the others, until it caught up",
          "[daemon]") {
  StateMachine machine;
  machine.handle(Event::trajectory);
  machine.handle(Event::start);
  CHECK(machine.handle(Event::worker_behind));  // in APPROACH too
  CHECK(machine.state() == State::hold);
  CHECK(machine.worker_behind());
  CHECK_FALSE(machine.handle(Event::worker_behind));  // already
  CHECK(machine.handle(Event::pause));
  CHECK(machine.handle(Event::worker_caught_up));
  CHECK(machine.state() == State::hold);  // still paused
  CHECK(machine.handle(Event::resume));
  CHECK(machine.state() == State::approach);
  machine.handle(Event::entered_gel);
  machine.handle(Event::worker_behind);
  CHECK(machine.handle(Event::worker_caught_up));
  CHECK(machine.state() == State::inserting);
  CHECK_FALSE(machine.handle(Event::worker_caught_up));  // not held for it
  machine.handle(Event::worker_behind);
  machine.handle(Event::abort);
  machine.handle(Event::reset);
  machine.handle(Event::start);
  CHECK_FALSE(machine.worker_behind());  // a new start clears it
  CHECK(to_string(Event::worker_caught_up) == "worker_caught_up");
  CHECK(to_string(Event::fault) == "fault");
}

TEST_CASE("State machine: FAULT and abort hold until reset", "[daemon]") {
  StateMachine machine;
  CHECK_FALSE(machine.handle(Event::abort));  // nothing to abort in IDLE
  machine.handle(Event::trajectory);
  machine.handle(Event::start);
  machine.handle(Event::entered_gel);
  CHECK(machine.handle(Event::fault));
  CHECK(machine.state() == State::fault);
  CHECK_FALSE(machine.handle(Event::resume));
  CHECK_FALSE(machine.handle(Event::start));
  CHECK_FALSE(machine.handle(Event::setpoint_fresh));
  CHECK(machine.handle(Event::reset));
  CHECK(machine.state() == State::ready);
  machine.handle(Event::start);
  CHECK(machine.state() == State::approach);  // a fresh start: outside the gel, not paused
  machine.handle(Event::pause);
  CHECK(machine.handle(Event::abort));  // from HOLD as well
  CHECK(machine.state() == State::fault);
  CHECK(to_string(machine.state()) == "FAULT");
}

TEST_CASE("Cycle clock: absolute deadlines, overruns counted, missed cycles skipped", "[daemon]") {
  constexpr std::int64_t kMs = 1'000'000;
  CycleClock clock(1000 * kMs, 25 * kMs);  // 40 Hz from t = 1 s
  CHECK(clock.deadline_ns() == 1000 * kMs);
  // Work of 5 ms: the next deadline is 25 ms after the last one, not after the work.
  CHECK(clock.finish_cycle(1005 * kMs) == 1025 * kMs);
  CHECK(clock.finish_cycle(1049 * kMs) == 1050 * kMs);
  // Ending exactly on the next deadline is still in time.
  CHECK(clock.finish_cycle(1075 * kMs) == 1075 * kMs);
  CHECK(clock.counts().overruns == 0);
  // A cycle of 90 ms (1075 to 1165): the deadlines 1100, 1125 and 1150 are skipped, the next
  // cycle starts at 1175, on the grid.
  CHECK(clock.finish_cycle(1165 * kMs) == 1175 * kMs);
  CHECK(clock.counts().overruns == 1);
  CHECK(clock.counts().skipped == 3);
  // A cycle of 30 ms: one overrun, one deadline (1200) skipped.
  CHECK(clock.finish_cycle(1205 * kMs) == 1225 * kMs);
  CHECK(clock.counts().overruns == 2);
  CHECK(clock.counts().skipped == 4);
  CHECK(clock.counts().cycles == 5);
}

TEST_CASE("RecentTimes: percentiles of the last N values", "[daemon]") {
  needlesteer::daemon::RecentTimes<512> times;
  CHECK(times.summary().max_s == 0.0);
  for (int i = 1; i <= 100; ++i) {
    times.add(i * 1e-3);
  }
  auto s = times.summary();
  CHECK(s.p50_s == 50e-3);  // the value at rank floor(0.5 (n - 1)) of the sorted values
  CHECK(s.p99_s == 99e-3);
  CHECK(s.max_s == 100e-3);
  for (int i = 0; i < 600; ++i) {  // the ring keeps the last 512: all 7 ms now
    times.add(7e-3);
  }
  s = times.summary();
  CHECK(s.p50_s == 7e-3);
  CHECK(s.max_s == 7e-3);
}

TEST_CASE("Percentiles: the value at rank floor(q (n - 1)), one that was measured", "[daemon]") {
  using needlesteer::runtime::quantile;
  CHECK(quantile({}, 0.5) == 0.0);
  CHECK(quantile({3.0}, 0.99) == 3.0);
  CHECK(quantile({4.0, 1.0, 3.0, 2.0}, 0.5) == 2.0);  // of an even count, the lower middle one
  CHECK(quantile({4.0, 1.0, 3.0, 2.0}, 1.0) == 4.0);
  CHECK(quantile({5.0, 1.0, 4.0, 2.0, 3.0}, 0.5) == 3.0);
  CHECK(quantile({5.0, 1.0, 4.0, 2.0, 3.0}, 0.74) == 3.0);  // rank 2.96: 2, no interpolation
  std::vector<double> values{0.3, 0.1, 0.2};
  const needlesteer::runtime::Percentiles p = needlesteer::runtime::percentiles_in_place(values);
  CHECK(p.p50 == 0.2);
  CHECK(p.p99 == 0.2);  // rank floor(1.98) = 1
  CHECK(p.max == 0.3);
  // The selections give what a full sort would, whatever the order.
  std::vector<double> many(512);
  for (std::size_t i = 0; i < many.size(); ++i) {
    many[i] = static_cast<double>((i * 389) % 512);  // a permutation of 0 .. 511
  }
  const needlesteer::runtime::Percentiles q = needlesteer::runtime::percentiles_in_place(many);
  CHECK(q.p50 == 255.0);  // rank floor(0.5 * 511)
  CHECK(q.p99 == 505.0);  // rank floor(0.99 * 511)
  CHECK(q.max == 511.0);
}
