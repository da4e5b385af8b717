// The decide and write parts of the control cycle (control_loop.hpp): the progress the step
// follows, the step or the approach or the held command, the end judged, the command's last check,
// and the cycle's samples and status handed to the publisher thread.
#include "daemon/control_loop.hpp"

namespace needlesteer::daemon {

// The c the step follows (runtime/progress_limiter.hpp); it advances only while the controller
// steps from the start pose.
double ControlLoop::next_progress(std::int64_t now_ns) {
  if (!machine_.stepping() || !at_start_) {
    progress_.hold();
    return progress_.progress();
  }
  return progress_.follow(setpoint_.progress, static_cast<double>(now_ns) * 1e-9,
                          session_->progress_factor());
}

void ControlLoop::fault(const fem::FaultText& reason) {
  if (machine_.handle(Event::fault)) {
    fault_ = reason;
  }
}

// The control thread's fault boundary (ARCHITECTURE.md section 5c): an exception from the step (a
// solver wrapper's, bad_alloc, invalid_argument from the path) is a FAULT with its reason, and the
// command holds. Copying the reason allocates nothing (fixed-size text).
CycleResult ControlLoop::guarded_advance(double c) {
  try {
    return advance(c);
  } catch (const std::exception& error) {
    fault_text_.format("the control step failed: %s", error.what());
  } catch (...) {
    fault_text_ = "the control step failed: an exception of unknown type";
  }
  fault(fault_text_);
  return held(c);
}

// The last command again, standing (the errors without it, should even they throw).
CycleResult ControlLoop::held(double c) {
  CycleResult result;
  try {
    result = session_->hold(c);
  } catch (...) {
    result = CycleResult{};
  }
  stand(result);
  return result;
}

// The last admitted command again, standing; an approach under way stops.
void ControlLoop::stand(CycleResult& result) {
  result.q_rad = guard_.last_q_rad();
  result.qdot_rad_s.setZero();
  approach_.stop();
}

CycleResult ControlLoop::advance(double c) {
  if (!machine_.stepping()) {
    return held(c);
  }
  if (!at_start_) {
    return approach_start(c);
  }
  CycleResult result = session_->cycle(c);
  if (result.hold_reason != nullptr) {
    return held_by_session(result);
  }
  if (!result.ok()) {
    fault(result.step.fault);
    return result;
  }
  if (result.in_gel) {
    machine_.handle(Event::entered_gel);
  }
  judge_end(result);
  return result;
}

// The session held (no fresh measurement, or the worker behind): HOLD with its reason, and as
// every HOLD the last command, standing (no approach is under way: the start pose is reached).
CycleResult ControlLoop::held_by_session(CycleResult result) {
  if (result.waiting_for_worker) {
    worker_hold_reason_ = result.hold_reason;
    machine_.handle(Event::worker_behind);
  } else {
    measurement_hold_reason_ = result.hold_reason;
    machine_.handle(Event::measurement_stale);
  }
  stand(result);
  return result;
}

// APPROACH before the start pose is reached: the limited-speed joint move to it
// (runtime/joint_approach.hpp); the inverse steps start from the start pose.
CycleResult ControlLoop::approach_start(double c) {
  CycleResult result = session_->hold(c);
  const robot::JointVector& start_rad = session_->start().ik.q_rad;
  result.q_rad = approach_.next(guard_.last_q_rad(), start_rad);
  result.qdot_rad_s = (result.q_rad - guard_.last_q_rad()) * settings_.rate_Hz;
  at_start_ = result.q_rad == start_rad;
  return result;
}

void ControlLoop::judge_end(const CycleResult& result) {
  switch (end_.judge(result, fault_text_)) {
    case EndCheck::Verdict::inserting:
      break;
    case EndCheck::Verdict::done:
      machine_.handle(Event::reached_end);
      break;
    case EndCheck::Verdict::off_target:
      fault(fault_text_);
      break;
  }
}

// The last check before a command leaves (ARCHITECTURE.md section 5c): one that fails is not
// sent; FAULT, and the last admitted command holds.
void ControlLoop::guard(CycleResult& result) {
  if (guard_.admit(result.q_rad, result.qdot_rad_s, fault_text_)) {
    return;
  }
  fault(fault_text_);
  stand(result);
}

void ControlLoop::write(const CycleResult& result, double step_s) {
  const bool commanding = gate_.commanding(robot_.pose_known(), others_.count);
  gate_.sent(commanding);
  writer_.write({.result = result,
                 .state = machine_.state(),
                 .fault = fault_,
                 .counts = clock_.counts(),
                 .session = *session_,
                 .trajectory_rejection = rejection_,
                 .sample_rejections = rejections_,
                 .setpoint_sequence_number = setpoint_.sequence_number,
                 .progress = progress_.progress(),
                 .progress_limited_cycles = progress_.limited_cycles(),
                 .send_command = commanding,
                 .hold = hold_reasons(machine_, measurement_hold_reason_, worker_hold_reason_),
                 .waiting = gate_.waiting_reason(robot_.pose_known())},
                machine_.stepping(), step_s);
}

}  // namespace needlesteer::daemon
