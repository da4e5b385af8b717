#include "daemon/control_loop.hpp"

#include <ctime>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>

namespace needlesteer::daemon {

namespace {

constexpr std::int64_t kSecond_ns = 1'000'000'000;

const fem::FaultText kOverrunFault(
    "the control step overran its period max_consecutive_overruns times in a row");

std::int64_t period_ns(double rate_Hz) {
  return static_cast<std::int64_t>(static_cast<double>(kSecond_ns) / rate_Hz);
}

// Samples carry wall-clock stamps, as ROS 2 messages do.
builtin_interfaces_msg_dds__Time_ wall_stamp() {
  timespec now{};
  clock_gettime(CLOCK_REALTIME, &now);
  return {static_cast<std::int32_t>(now.tv_sec), static_cast<std::uint32_t>(now.tv_nsec)};
}

void sleep_until(std::int64_t deadline_ns) {
  const timespec deadline{static_cast<time_t>(deadline_ns / kSecond_ns),
                          static_cast<long>(deadline_ns % kSecond_ns)};
  while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &deadline, nullptr) == EINTR) {
  }
}

template <std::size_t N>
void copy3(const Eigen::Vector3d& v, double (&out)[N]) {  // NOLINT(modernize-avoid-c-arrays)
  static_assert(N == 3);
  for (int i = 0; i < 3; ++i) {
    out[i] = v[i];
  }
}

}  // namespace

std::int64_t monotonic_ns() {
  timespec now{};
  clock_gettime(CLOCK_MONOTONIC, &now);
  return static_cast<std::int64_t>(now.tv_sec) * kSecond_ns + now.tv_nsec;
}

ControlLoop::ControlLoop(InsertionSession& session, const LoopSettings& settings,
                         ControlInputs& inputs, ControlOutputs& outputs, SessionExchange* exchange)
    : session_(&session),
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
    sleep_until(clock_.deadline_ns());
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
  wake_latencies_.add(
      static_cast<double>(std::max<std::int64_t>(0, now_ns - clock_.deadline_ns())) * 1e-9);
  adopt_offered_session();
  apply_actions();
  check_setpoint(now_ns);
  check_overruns();
  check_joint_state(now_ns);
  check_thread_faults();
  const std::int64_t start_ns = monotonic_ns();
  const CycleResult result = guarded_advance();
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
    if (reset_pending_) {  // the fresh session: DONE or FAULT -> READY
      reset_pending_ = false;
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
        machine_.handle(Event::start);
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

// A reset from DONE or FAULT is a fresh session: the session loader builds it (allocating, and
// linearising the gel at rest, which takes far longer than a period) and the cycle that swaps it
// in enters READY. Until then the state and the held command stay.
void ControlLoop::request_reset() {
  const State state = machine_.state();
  if (exchange_ == nullptr || (state != State::done && state != State::fault)) {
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
  if (inputs_.joint_state.read_new(joint_state_)) {
    have_joint_state_ = true;
  }
  if (!have_joint_state_ || !machine_.stepping()) {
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
      joint_state_.position_rad - (known ? answered : session_->q_rad());
  Eigen::Index joint = 0;
  const double deviation_rad = error_rad.cwiseAbs().maxCoeff(&joint);
  if (age_s > settings_.joint_state_max_age_s) {
    fault_text_.format(
        "the measured joint state is %.3f s old (daemon.joint_state_max_age_s = %.3f s): the "
        "robot driver stopped",
        age_s, settings_.joint_state_max_age_s);
  } else if (deviation_rad > settings_.max_joint_deviation_rad) {
    fault_text_.format(
        "measured joint %d is %.4f rad from the command (daemon.max_joint_deviation_rad = %.4f): "
        "the robot does not follow",
        static_cast<int>(joint) + 1, deviation_rad, settings_.max_joint_deviation_rad);
  } else {
    session_->set_robot_joints(session_->q_rad() + error_rad);
    return;
  }
  fault(fault_text_);
}

void ControlLoop::fault(const fem::FaultText& reason) {
  if (machine_.handle(Event::fault)) {
    fault_ = reason;
  }
}

// The control thread's fault boundary (ARCHITECTURE.md section 5c): an exception from the step (a
// solver wrapper's, bad_alloc, invalid_argument from the path) is a FAULT with its reason, and the
// command holds. Copying the reason allocates nothing (fixed-size text).
CycleResult ControlLoop::guarded_advance() {
  try {
    return advance();
  } catch (const std::exception& error) {
    fault_text_.format("the control step failed: %s", error.what());
  } catch (...) {
    fault_text_ = "the control step failed: an exception of unknown type";
  }
  fault(fault_text_);
  return held();
}

// The command as it is; the last resort (without the errors) should even that throw.
CycleResult ControlLoop::held() const {
  try {
    return session_->hold(std::clamp(setpoint_.progress, 0.0, 1.0));
  } catch (...) {
    CycleResult result;
    result.q_rad = session_->q_rad();
    return result;
  }
}

// Faults the DDS threads caught in their own bodies.
void ControlLoop::check_thread_faults() {
  if (inputs_.input_thread_fault.read_new(fault_text_) ||
      inputs_.publisher_thread_fault.read_new(fault_text_)) {
    fault(fault_text_);
  }
}

CycleResult ControlLoop::advance() {
  const double c = std::clamp(setpoint_.progress, 0.0, 1.0);
  if (!machine_.stepping()) {
    return session_->hold(c);
  }
  if (settings_.test_step_delay_s > 0.0) {  // a slow step, injected by the deadline tests
    sleep_until(monotonic_ns() + static_cast<std::int64_t>(settings_.test_step_delay_s * 1e9));
  }
  CycleResult result = session_->cycle(c);
  if (!result.ok()) {
    fault(result.step.fault);
    return result;
  }
  if (result.in_gel) {
    machine_.handle(Event::entered_gel);
  }
  if (result.reached_end) {
    machine_.handle(Event::reached_end);
  }
  return result;
}

void ControlLoop::publish(const CycleResult& result, double step_s) {
  CycleSamples samples;
  samples.command.stamp = wall_stamp();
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
  tip.progress = setpoint_.progress;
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
  status.stamp = wall_stamp();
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
  outputs_.status.publish(status);
}

}  // namespace needlesteer::daemon
