#pragma once
// When an insertion is DONE (docs/SAFETY.md): the session says the end is reached (c = 1 and the
// tip at t(1), or settled there); DONE also needs the tip within daemon.done_tolerance_m of the
// path's end. A tip that settled farther is given kEndWait_s more to get there, then it is a
// FAULT with the distance, never a DONE off target. Real-time safe.
#include "fem/sim/fault_text.hpp"
#include "runtime/insertion_session.hpp"

namespace needlesteer::daemon {

class EndCheck {
 public:
  /// How long a tip that settled off the path's end gets to reach it, after the settling time.
  static constexpr double kEndWait_s = 10.0;

  enum class Verdict { inserting, done, off_target };

  EndCheck(double done_tolerance_m, double rate_Hz)
      : tolerance_m_(done_tolerance_m), wait_cycles_(static_cast<int>(kEndWait_s * rate_Hz)) {}

  /// After a committed step; off_target comes with the reason.
  Verdict judge(const runtime::CycleResult& result, fem::FaultText& reason);

 private:
  double tolerance_m_;
  int wait_cycles_;
  int cycles_past_end_ = 0;  ///< settled at c = 1, off the end
};

}  // namespace needlesteer::daemon
