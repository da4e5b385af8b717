#include "daemon/end_check.hpp"

namespace needlesteer::daemon {

EndCheck::Verdict EndCheck::judge(const runtime::CycleResult& result, fem::FaultText& reason) {
  if (!result.reached_end) {
    cycles_past_end_ = 0;
    return Verdict::inserting;
  }
  const double error_m = result.objective.e.norm();
  if (error_m <= tolerance_m_) {
    return Verdict::done;
  }
  if (++cycles_past_end_ < wait_cycles_) {
    return Verdict::inserting;
  }
  reason.format(
      "the tip settled %.2f mm from the path's end, over daemon.done_tolerance_m = %.2f mm, %.1f s "
      "after c = 1: not DONE",
      error_m * 1e3, tolerance_m_ * 1e3, kEndWait_s + runtime::InsertionSession::kSettle_s);
  return Verdict::off_target;
}

}  // namespace needlesteer::daemon
