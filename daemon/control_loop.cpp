#include "daemon/control_loop.hpp"

#include <ctime>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>

#include "ipc/stamp.hpp"
#include "ipc/state.hpp"

namespace needlesteer::daemon {

namespace {

constexpr std::int64_t kSecond_ns = 1'000'000'000;

// How long a tip that settled off the path's end gets to reach it, after the settling time.
constexpr double kEndWait_s = 10.0;

const fem::FaultText kOverrunFault(
    "the control step overran its period max_consecutive_overruns times in a row");

std::int64_t period_ns(double rate_Hz) {
  return static_cast<std::int64_t>(static_cast<double>(kSecond_ns) / rate_Hz);
}

template <std::size_t N>
void copy3(const Eigen::Vector3d& v, double (&out)[N]) {  // NOLINT(modernize-avoid-c-arrays)
  static_assert(N == 3);
  for (int i = 0; i < 3; ++i) {
    out[i] = v[i];
  }
}

}  // namespace

ControlLoop::ControlLoop(InsertionSession& session, const LoopSettings& settings,
                         ControlInputs& inputs, ControlOutputs& outputs, SessionExchange* exchange)
    : guard_(session.model().chain.limits(), 1.0 / settings.rate_Hz, session.q_rad()),
      approach_(session.model().chain.limits(), 1.0 / settings.rate_Hz,
                settings.approach_speed_fraction),
      session_(&session),
      exchange_(exchange),
      inputs_(inputs),
      outputs_(outputs),
      clock_(monotonic_ns(), period_ns(settings.rate_Hz)),
      settings_(settings) {
  machine_.handle(Event::trajectory);  // the scenario's path is loaded
}

void ControlLoop::run(const std::atomic<bool>& stop) {
  clock_ = CycleClock(monotonic_ns(), period_ns(settings_.rate_Hz));
  while (!stop.load(std::memory_order_relaxed)) {
    runtime::sleep_until(clock_.deadline_ns());
    try {
      cycle(monotonic_ns());
    } catch (const std::exception& error) {  // the thread's last boundary (the step has its own)
      fault_text_.format("the control cycle failed: %s", error.what());
      fault(fault_text_);
      outputs_.state.store(machine_.state(), std::memory_order_relaxed);
      clock_.finish_cycle(monotonic_ns());
    }
  }
}

void ControlLoop::cycle(std::int64_t now_ns) {
  now_ns_ = now_ns;
  wake_latencies_.add(
      static_cast<double>(std::max<std::int64_t>(0, now_ns - clock_.deadline_ns())) * 1e-9);
  adopt_offered_session();
  inputs_.rejections.read_new(rejections_);
  check_other_controllers();
  apply_actions();
  check_setpoint(now_ns);
  check_overruns();
  check_joint_state(now_ns);
  check_measurements();
  check_worker();
  check_thread_faults();
  const std::int64_t start_ns = monotonic_ns();
  CycleResult result = guarded_advance(limited_progress(now_ns));
  guard(result);
  const std::int64_t end_ns = monotonic_ns();
  const double step_s = static_cast<double>(end_ns - start_ns) * 1e-9;
  publish(result, step_s);
  outputs_.state.store(machine_.state(), std::memory_order_relaxed);
  outputs_.heartbeat_ns.store(end_ns, std::memory_order_release);
  clock_.finish_cycle(end_ns);
}

// A new trajectory's session replaces the one in use between insertions (the loader frees the old
// one): READY on the new path.
void ControlLoop::adopt_offered_session() {
  if (exchange_ == nullptr) {
    return;
  }
  exchange_->take_rejection(rejection_);
  const State state = machine_.state();
  if (state != State::idle && state != State::ready && !reset_pending_) {
    return;
  }
  if (InsertionSession* const next = exchange_->swap(session_)) {
    session_ = next;
    // The robot stays where it is: START approaches the new start pose (never a jump).
    at_start_ = guard_.last_q_rad() == next->start().ik.q_rad;
    approach_.stop();
    progress_ = 0.0;
    if (reset_pending_) {  // the fresh session: DONE or FAULT -> READY
      reset_pending_ = false;
      anchor_pending_ = true;
      exchange_->cancel_fresh_session_request();
      machine_.handle(Event::reset);
      fault_.clear();
    }
    machine_.handle(Event::trajectory);
  }
}

void ControlLoop::apply_actions() {
  ipc::Action action{};
  while (inputs_.actions.pop(action)) {
    switch (action) {
      case ipc::Action::start:
        start();
        break;
      case ipc::Action::pause:
        machine_.handle(Event::pause);
        break;
      case ipc::Action::resume:
        machine_.handle(Event::resume);
        break;
      case ipc::Action::abort:
        if (machine_.handle(Event::abort)) {
          fault_ = "aborted by the operator";
        }
        break;
      case ipc::Action::reset:
        request_reset();
        break;
    }
  }
}

// An insertion is measured when a robot driver is there at its start: one matched on joint_state,
// or a fresh measurement. Without, the robot is virtual (the command is where it is), however
// many insertions ago a driver last published; with one, a stale measurement is a FAULT.
void ControlLoop::start() {
  if (!machine_.handle(Event::start)) {
    return;
  }
  const double age_s = static_cast<double>(now_ns_ - joint_state_.received_ns) * 1e-9;
  have_joint_state_ = inputs_.joint_state_writers.load(std::memory_order_relaxed) > 0 ||
                      (joint_state_.received_ns != 0 && age_s <= settings_.joint_state_max_age_s);
  progress_ = 0.0;
  progress_ns_ = 0;
}

// A reset from DONE or FAULT is a fresh session: the session loader builds it (allocating, and
// linearising the gel at rest, which takes far longer than a period) and the cycle that swaps it
// in enters READY. Until then the state and the held command stay.
void ControlLoop::request_reset() {
  const State state = machine_.state();
  if (exchange_ == nullptr || (state != State::done && state != State::fault) ||
      others_.count > 0) {  // not while another controller commands the robot
    return;
  }
  exchange_->request_fresh_session();
  reset_pending_ = true;
}

// HOLD while there is no setpoint or the newest is older than its allowed age.
void ControlLoop::check_setpoint(std::int64_t now_ns) {
  if (inputs_.setpoint.read_new(setpoint_)) {
    have_setpoint_ = true;
  }
  const double age_s = static_cast<double>(now_ns - setpoint_.received_ns) * 1e-9;
  const bool stale = !have_setpoint_ || age_s > settings_.setpoint_max_age_s;
  machine_.handle(stale ? Event::setpoint_stale : Event::setpoint_fresh);
}

// The last cycle overran (its work ended after the next deadline): so many in a row is a FAULT.
void ControlLoop::check_overruns() {
  const std::uint64_t overruns = clock_.counts().overruns;
  consecutive_overruns_ = overruns > overruns_seen_ ? consecutive_overruns_ + 1 : 0;
  overruns_seen_ = overruns;
  if (settings_.max_consecutive_overruns > 0 &&
      consecutive_overruns_ >= settings_.max_consecutive_overruns) {
    fault(kOverrunFault);
  }
}

// With a robot driver, the step starts from the joints it measured; a stale or far-off
// measurement is a FAULT (the last command holds).
void ControlLoop::check_joint_state(std::int64_t now_ns) {
  const bool measured = inputs_.joint_state.read_new(joint_state_);
  if (!machine_.stepping()) {
    if (measured && anchor_pending_) {
      follow_measured_robot();
      anchor_pending_ = false;
    }
    return;
  }
  anchor_pending_ = false;
  if (!have_joint_state_) {  // this insertion runs without a driver
    return;
  }
  const double age_s = static_cast<double>(now_ns - joint_state_.received_ns) * 1e-9;
  // The robot's following error against the command it answers (the last one when not known):
  // the state the step starts from is the last command plus that error, so the latency of the
  // measurement does not turn into a delay in the loop.
  const auto& [sequence, answered] =
      recent_commands_[joint_state_.command_sequence_number % recent_commands_.size()];
  const bool known =
      joint_state_.command_sequence_number != 0 && sequence == joint_state_.command_sequence_number;
  const robot::JointVector error_rad =
      joint_state_.position_rad - (known ? answered : guard_.last_q_rad());
  // The largest deviation, a NaN taken as the largest (the reader refuses them; this is the
  // second line).
  int joint = 0;
  double deviation_rad = 0.0;
  for (int i = 0; i < robot::kJointCount && !std::isnan(deviation_rad); ++i) {
    if (!(std::abs(error_rad[i]) <= deviation_rad)) {
      deviation_rad = std::abs(error_rad[i]);
      joint = i;
    }
  }
  if (joint_state_.received_ns == 0) {
    fault_text_ =
        "a robot driver is matched on joint_state but has sent no valid measurement: the robot's "
        "joints are not known";
  } else if (age_s > settings_.joint_state_max_age_s) {
    fault_text_.format(
        "the measured joint state is %.3f s old (daemon.joint_state_max_age_s = %.3f s): the "
        "robot driver stopped",
        age_s, settings_.joint_state_max_age_s);
  } else if (!(deviation_rad <= settings_.max_joint_deviation_rad)) {  // NaN-proof
    fault_text_.format(
        "measured joint %d is %.4f rad from the command (daemon.max_joint_deviation_rad = %.4f): "
        "the robot does not follow",
        joint + 1, deviation_rad, settings_.max_joint_deviation_rad);
  } else {
    if (at_start_) {  // the approach moves the command, not the session's model
      session_->set_robot_joints(guard_.last_q_rad() + error_rad);
    }
    return;
  }
  fault(fault_text_);
}

// Closed loop (feedback.mode): the session's clock is the wall clock the measurements are stamped
// in. The new measurements go to the registration while the insertion runs from its start pose
// (stepping, or holding there); before, the robot is not where the session's model is, and a
// reading would register the model to a robot elsewhere (the newest waits in its mailbox, and the
// start takes it). A HOLD for a stale measurement ends once a fresh one is accepted.
void ControlLoop::check_measurements() {
  session_->set_time(ipc::wall_clock_s());
  if (!registering()) {
    return;
  }
  if (inputs_.tip_measurement.read_new(tip_)) {
    session_->measure_tip(tip_);  // the session counts the refusals, with the reason
  }
  if (inputs_.marker_measurement.read_new(markers_)) {
    session_->measure_markers(markers_);
  }
  if (machine_.measurement_stale() && session_->feedback_hold_reason() == nullptr) {
    machine_.handle(Event::measurement_fresh);
  }
}

// A HOLD for the compliance worker ends once a fresher linearisation arrived.
void ControlLoop::check_worker() {
  if (machine_.worker_behind() && session_->worker_hold_reason() == nullptr) {
    machine_.handle(Event::worker_caught_up);
  }
}

bool ControlLoop::registering() const {
  return at_start_ && (machine_.stepping() || machine_.state() == State::hold);
}

// Not stepping, the command holds where the robot is. A driver that measures it elsewhere when the
// daemon starts or resets (moved by hand, or there before) moves the hold there, which is no
// motion, so that no command pulls the robot back in one cycle and the next approach starts where
// it stands. Once only: a driver with an offset would otherwise walk the hold away.
void ControlLoop::follow_measured_robot() {
  const robot::JointVector measured_rad =
      session_->model().chain.limits().clamp(joint_state_.position_rad);
  if ((measured_rad - guard_.last_q_rad()).cwiseAbs().maxCoeff() >
      settings_.max_joint_deviation_rad) {
    guard_.stand_at(measured_rad);
    approach_.stop();
    at_start_ = measured_rad == session_->start().ik.q_rad;
  }
}

// One controller per robot: while another writes this robot's joint commands, FAULT and send none.
void ControlLoop::check_other_controllers() {
  inputs_.other_controllers.read_new(others_);
  if (others_.count > 0) {
    fault_text_.format(
        "another controller commands this robot: %s. No command is sent until it is gone "
        "(then reset)",
        others_.first.c_str());
    fault(fault_text_);
  }
}

// The setpoint's c, its changes limited to max_progress_rate_per_s over the time since the last
// step (a jump ramps, and is counted) and scaled by the session's progress factor (the compliance
// worker behind: the insertion slows to its pace); it advances only while the controller steps
// from the start.
double ControlLoop::limited_progress(std::int64_t now_ns) {
  if (!machine_.stepping() || !at_start_) {
    progress_ns_ = 0;
    return progress_;
  }
  const double elapsed_s = progress_ns_ == 0 ? 1.0 / settings_.rate_Hz
                                             : static_cast<double>(now_ns - progress_ns_) * 1e-9;
  progress_ns_ = now_ns;
  const double largest = settings_.max_progress_rate_per_s * elapsed_s;
  const double change = setpoint_.progress - progress_;
  const double factor = session_->progress_factor();
  if (std::abs(change) > largest) {
    ++progress_limited_cycles_;
    progress_ += factor * std::copysign(largest, change);
  } else {
    progress_ = factor == 1.0 ? setpoint_.progress : progress_ + factor * change;
  }
  return progress_;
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
  result.q_rad = guard_.last_q_rad();
  result.qdot_rad_s.setZero();
  approach_.stop();
  return result;
}

// Faults the DDS threads caught in their own bodies.
void ControlLoop::check_thread_faults() {
  if (inputs_.input_thread_fault.read_new(fault_text_) ||
      inputs_.publisher_thread_fault.read_new(fault_text_)) {
    fault(fault_text_);
  }
}

CycleResult ControlLoop::advance(double c) {
  if (!machine_.stepping()) {
    return held(c);
  }
  if (!at_start_) {
    return approach_start(c);
  }
  if (settings_.test_step_delay_s > 0.0) {  // a slow step, injected by the deadline tests
    runtime::sleep_until(monotonic_ns() +
                         static_cast<std::int64_t>(settings_.test_step_delay_s * 1e9));
  }
  CycleResult result = session_->cycle(c);
  if (result.hold_reason != nullptr) {  // the session held: no fresh measurement, or worker behind
    if (result.waiting_for_worker) {
      worker_hold_reason_ = result.hold_reason;
      machine_.handle(Event::worker_behind);
    } else {
      measurement_hold_reason_ = result.hold_reason;
      machine_.handle(Event::measurement_stale);
    }
    result.q_rad = guard_.last_q_rad();  // as every HOLD: the last command, standing
    result.qdot_rad_s.setZero();
    return result;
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

// DONE means the tip is at the path's end: one that lags is given kEndWait_s more to get there,
// then it is a FAULT, with the distance.
void ControlLoop::judge_end(const CycleResult& result) {
  if (!result.reached_end) {
    cycles_past_end_ = 0;
    return;
  }
  const double error_m = result.objective.e.norm();
  if (error_m <= settings_.done_tolerance_m) {
    machine_.handle(Event::reached_end);
    return;
  }
  if (++cycles_past_end_ < static_cast<int>(kEndWait_s * settings_.rate_Hz)) {
    return;
  }
  fault_text_.format(
      "the tip settled %.2f mm from the path's end, over daemon.done_tolerance_m = %.2f mm, %.1f s "
      "after c = 1: not DONE",
      error_m * 1e3, settings_.done_tolerance_m * 1e3, kEndWait_s + InsertionSession::kSettle_s);
  fault(fault_text_);
}

// The last check before a command leaves (ARCHITECTURE.md section 5c): one that fails is not
// sent; FAULT, and the last admitted command holds.
void ControlLoop::guard(CycleResult& result) {
  if (guard_.admit(result.q_rad, result.qdot_rad_s, fault_text_)) {
    return;
  }
  fault(fault_text_);
  result.q_rad = guard_.last_q_rad();
  result.qdot_rad_s.setZero();
  approach_.stop();
}

void ControlLoop::publish(const CycleResult& result, double step_s) {
  CycleSamples samples;
  samples.send_command = others_.count == 0;
  samples.command.stamp = ipc::wall_stamp();  // wall-clock stamps, as ROS 2 messages carry
  samples.command.sequence_number = sequence_;
  samples.command.state = static_cast<std::uint8_t>(machine_.state());
  samples.command.setpoint_sequence_number = setpoint_.sequence_number;
  for (int i = 0; i < 6; ++i) {
    samples.command.position_rad[i] = result.q_rad[i];
    samples.command.velocity_rad_s[i] = result.qdot_rad_s[i];
  }
  ipc::TipError& tip = samples.tip;
  tip.stamp = samples.command.stamp;
  tip.sequence_number = sequence_;
  copy3(result.objective.e, tip.error_w_m);
  tip.error_norm_m = result.objective.e.norm();
  tip.theta1_rad = result.objective.theta1_rad;
  tip.theta2_rad = result.objective.theta2_rad;
  tip.blend_weight = result.objective.w2;
  tip.insertion_depth_m = result.inserted_length_m;
  tip.progress = progress_;
  copy3(result.p_WTip, tip.tip_w_m);
  copy3(result.p_WTarget, tip.target_w_m);
  recent_commands_[sequence_ % recent_commands_.size()] = {sequence_, result.q_rad};
  ++sequence_;
  if (!outputs_.cycles.push(samples)) {
    outputs_.dropped.fetch_add(1, std::memory_order_relaxed);
  }
  if (machine_.stepping()) {
    step_times_.add(step_s);
  }
  if (sequence_ % static_cast<std::uint32_t>(std::max(1, settings_.status_every_cycles)) == 0 ||
      machine_.state() != status_state_) {
    update_status(result);
  }
}

void ControlLoop::update_status(const CycleResult& result) {
  ipc::Status status{};
  status.stamp = ipc::wall_stamp();
  status.state = static_cast<std::uint8_t>(machine_.state());
  status_state_ = machine_.state();
  static_assert(sizeof status.fault_reason == fem::FaultText::kCapacity + 1);
  std::memcpy(status.fault_reason, fault_.c_str(), sizeof status.fault_reason);
  const auto steps = step_times_.summary();
  status.step_time_p50_s = steps.p50_s;
  status.step_time_p99_s = steps.p99_s;
  status.step_time_max_s = steps.max_s;
  const auto wake = wake_latencies_.summary();
  status.wakeup_latency_p50_s = wake.p50_s;
  status.wakeup_latency_p99_s = wake.p99_s;
  status.wakeup_latency_max_s = wake.max_s;
  status.cycles = static_cast<std::uint32_t>(clock_.counts().cycles);
  status.overruns = static_cast<std::uint32_t>(clock_.counts().overruns);
  status.skipped_cycles = static_cast<std::uint32_t>(clock_.counts().skipped);
  status.linearization_age_s = result.linearization.age_s;  // 0 in sync: linearised in the step
  status.constraint_count = static_cast<std::uint32_t>(result.step.constraint_rows);
  status.path_length_m = session_->path_length_m();
  const runtime::ErrorStatistics& errors = session_->report();
  status.tracked_cycles = static_cast<std::uint32_t>(errors.count());
  status.target_error_mean_m = errors.mean_m();
  status.target_error_max_m = errors.max_m();
  status.target_error_final_m = errors.final_m();
  status.trajectory_sequence_number = session_->trajectory_sequence_number();
  status.trajectory_rejected_sequence_number = rejection_.sequence_number;
  static_assert(sizeof status.trajectory_error == sizeof rejection_.reason);
  std::memcpy(status.trajectory_error, rejection_.reason.data(), sizeof status.trajectory_error);
  status.progress = progress_;
  status.progress_limited_cycles = progress_limited_cycles_;
  status.rejected_sample_count = rejections_.count;
  std::memcpy(status.rejected_sample_reason, rejections_.reason.c_str(),
              sizeof status.rejected_sample_reason);
  describe_hold(status);
  describe_feedback(status);
  outputs_.status.publish(status);
}

// Every reason the state holds for, in the order they are cleared by (resume, a setpoint, a
// measurement, a linearisation), cut at the field's end.
void ControlLoop::describe_hold(ipc::Status& status) const {
  if (machine_.state() != State::hold) {
    return;
  }
  const std::array<const char*, 4> reasons{
      machine_.paused() ? "paused by the operator" : nullptr,
      machine_.setpoint_stale()
          ? "the setpoint is older than daemon.setpoint_max_age_s (no client drives it)"
          : nullptr,
      machine_.measurement_stale() ? measurement_hold_reason_ : nullptr,
      machine_.worker_behind() ? worker_hold_reason_ : nullptr};
  std::size_t used = 0;
  for (const char* reason : reasons) {
    if (reason != nullptr && used < sizeof status.hold_reason) {
      const int n = std::snprintf(status.hold_reason + used, sizeof status.hold_reason - used,
                                  "%s%s", used > 0 ? "; " : "", reason);
      used += n > 0 ? static_cast<std::size_t>(n) : 0;
    }
  }
}

// The closed loop's figures, this insertion's (runtime/measurement_feedback.hpp).
void ControlLoop::describe_feedback(ipc::Status& status) const {
  const runtime::FeedbackStatus feedback = session_->feedback_status();
  switch (feedback.mode) {
    case config::FeedbackMode::none:
      status.feedback_mode = static_cast<std::uint8_t>(ipc::FeedbackMode::none);
      break;
    case config::FeedbackMode::tip:
      status.feedback_mode = static_cast<std::uint8_t>(ipc::FeedbackMode::tip);
      break;
    case config::FeedbackMode::tip_and_markers:
      status.feedback_mode = static_cast<std::uint8_t>(ipc::FeedbackMode::tip_and_markers);
      break;
  }
  status.measurement_age_s = feedback.tip_age_s;
  status.measurements_accepted = static_cast<std::uint32_t>(feedback.accepted);
  status.measurements_refused = static_cast<std::uint32_t>(feedback.refused);
  std::snprintf(status.measurement_refusal_reason, sizeof status.measurement_refusal_reason, "%s",
                feedback.last_refusal);
  status.registration_innovation_m = feedback.innovation_m;
}

}  // namespace needlesteer::daemon
