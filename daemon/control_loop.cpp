#include "daemon/control_loop.hpp"

#include <algorithm>

#include "ipc/stamp.hpp"

namespace needlesteer::daemon {

namespace {

const fem::FaultText kOverrunFault(
    "the control step overran its period max_consecutive_overruns times in a row");
const fem::FaultText kOutsideLimitsFault(
    "the robot driver measures the robot outside its joint limits: no command can hold it there");
const fem::FaultText kNeedleInGelFault(
    "the robot stands with the needle in the gel (an insertion interrupted?): it is not resumed, "
    "and no approach drags the needle out; withdraw it from the gel, then reset");

std::int64_t period_ns(double rate_Hz) { return static_cast<std::int64_t>(1e9 / rate_Hz); }

}  // namespace

LoopSettings loop_settings(const config::Scenario& scenario) {
  return {.rate_Hz = scenario.run.rate_Hz,
          .setpoint_max_age_s = scenario.daemon.setpoint_max_age_s,
          .joint_state_max_age_s = scenario.daemon.joint_state_max_age_s,
          .max_joint_deviation_rad = scenario.daemon.max_joint_deviation_rad,
          .max_consecutive_overruns = scenario.daemon.max_consecutive_overruns,
          .approach_speed_fraction = scenario.daemon.approach_speed_fraction,
          .done_tolerance_m = scenario.daemon.done_tolerance_m,
          .expect_robot_driver = scenario.daemon.expect_robot_driver,
          .discovery_wait_s = scenario.daemon.discovery_wait_s,
          .status_every_cycles = std::max(
              1, static_cast<int>(scenario.run.rate_Hz / (2.0 * scenario.daemon.status_rate_Hz)))};
}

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
      settings_(settings),
      writer_(outputs, settings.status_every_cycles),
      progress_(session.scenario().run),
      overruns_(settings.max_consecutive_overruns),
      end_(settings.done_tolerance_m, settings.rate_Hz),
      robot_({settings.joint_state_max_age_s, settings.max_joint_deviation_rad}) {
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
  writer_.add_wake_latency(std::max(0.0, seconds_since(clock_.deadline_ns(), now_ns)));
  // read
  adopt_offered_session();
  inputs_.rejections.read_new(rejections_);
  check_other_controllers();
  if (discovery_end_ns_ == 0) {
    discovery_end_ns_ = now_ns + static_cast<std::int64_t>(settings_.discovery_wait_s * 1e9);
  }
  if (now_ns >= discovery_end_ns_) {  // until then the operator's actions wait in their queue
    apply_actions();
  }
  check_setpoint(now_ns);
  if (overruns_.exceeded(clock_.counts().overruns)) {
    fault(kOverrunFault);
  }
  check_joint_state(now_ns);
  check_measurements();
  check_worker();
  check_thread_faults();
  // decide
  const std::int64_t start_ns = monotonic_ns();
  CycleResult result = guarded_advance(next_progress(now_ns));
  guard(result);
  const std::int64_t end_ns = monotonic_ns();
  // write
  write(result, seconds_since(start_ns, end_ns));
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
  if (reset_pending_ && exchange_->take_fresh_session_failure(reset_failure_)) {
    reset_pending_ = false;  // FAULT, with the reset's reason
    machine_.handle(Event::fault);
    fault_.format("the reset failed: %s", reset_failure_.reason.data());
    return;
  }
  const State state = machine_.state();
  if (state != State::idle && state != State::ready && !reset_pending_) {
    return;
  }
  if (InsertionSession* const next = exchange_->swap(session_)) {
    session_ = next;
    // The robot stays where it is: START approaches the new start pose (never a jump).
    at_start_ = guard_.last_q_rad() == next->start().ik.q_rad;
    approach_.stop();
    progress_.restart();
    if (reset_pending_) {  // the fresh session: DONE or FAULT -> READY
      reset_pending_ = false;
      robot_.expect_anchor();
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

// With a robot driver expected, START waits for its pose (the status says so: waiting_reason).
void ControlLoop::start() {
  if (settings_.expect_robot_driver && !robot_.pose_known()) {
    return;
  }
  if (machine_.handle(Event::start)) {
    robot_.start(now_ns_, inputs_.joint_state_writers.load(std::memory_order_relaxed) > 0);
    progress_.restart();
  }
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

void ControlLoop::check_setpoint(std::int64_t now_ns) {
  if (inputs_.setpoint.read_new(setpoint_)) {
    have_setpoint_ = true;
  }
  const bool stale =
      setpoint_stale(have_setpoint_, setpoint_, now_ns, settings_.setpoint_max_age_s);
  machine_.handle(stale ? Event::setpoint_stale : Event::setpoint_fresh);
}

// With a robot driver, the step starts from the joints it measured: the last command plus the
// robot's following error against the command the measurement answers, so that the latency of
// the measurement does not turn into a delay in the loop.
void ControlLoop::check_joint_state(std::int64_t now_ns) {
  robot::JointVector error_rad;
  switch (robot_.read(inputs_.joint_state, machine_.stepping(), now_ns, writer_.commands(),
                      guard_.last_q_rad(), error_rad, fault_text_)) {
    case MeasuredRobot::Reading::none:
      break;
    case MeasuredRobot::Reading::anchor:
      follow_measured_robot();
      break;
    case MeasuredRobot::Reading::following:
      if (at_start_) {  // the approach moves the command, not the session's model
        session_->set_robot_joints(guard_.last_q_rad() + error_rad);
      }
      break;
    case MeasuredRobot::Reading::fault:
      fault(fault_text_);
      break;
  }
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
// it stands; before the first command is sent the hold is the measured pose itself. Once only: a
// driver with an offset would otherwise walk the hold away. A pose outside the joint limits, or
// with the needle in the gel (an insertion interrupted by a restart), is a FAULT: no command can
// hold it, and no approach may drag the needle through the tissue (docs/SAFETY.md rule 9).
void ControlLoop::follow_measured_robot() {
  const robot::JointVector& measured_rad = robot_.position_rad();
  if (session_->model().chain.limits().clamp(measured_rad) != measured_rad) {
    fault(kOutsideLimitsFault);
    return;
  }
  if (!commanded_ || (measured_rad - guard_.last_q_rad()).cwiseAbs().maxCoeff() >
                         settings_.max_joint_deviation_rad) {
    guard_.stand_at(measured_rad);
    approach_.stop();
    at_start_ = measured_rad == session_->start().ik.q_rad;
  }
  if (session_->needle_in_gel(measured_rad)) {
    fault(kNeedleInGelFault);
  }
}

// Commands leave once discovery had its time and, with a driver expected, the robot's pose is
// known; never while another controller commands the robot.
bool ControlLoop::commanding() const {
  return others_.count == 0 && now_ns_ >= discovery_end_ns_ &&
         (!settings_.expect_robot_driver || robot_.pose_known());
}

// Why the daemon does not command the robot yet (static text), or nullptr.
const char* ControlLoop::waiting_reason() const {
  if (now_ns_ < discovery_end_ns_) {
    return "waiting daemon.discovery_wait_s for DDS discovery to show any other controller of this "
           "robot: no joint command yet, actions wait";
  }
  if (settings_.expect_robot_driver && !robot_.pose_known()) {
    return "waiting for the robot driver's joint states to agree on the robot's pose "
           "(daemon.expect_robot_driver): no joint command yet, START refused";
  }
  return nullptr;
}

// One controller per robot: while another writes this robot's joint commands, FAULT and send none.
void ControlLoop::check_other_controllers() {
  inputs_.other_controllers.read_new(others_);
  if (another_controller(others_, fault_text_)) {
    fault(fault_text_);
  }
}

// Faults the DDS threads caught in their own bodies.
void ControlLoop::check_thread_faults() {
  if (inputs_.input_thread_fault.read_new(fault_text_) ||
      inputs_.publisher_thread_fault.read_new(fault_text_)) {
    fault(fault_text_);
  }
}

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
  commanded_ = commanded_ || commanding();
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
                 .send_command = commanding(),
                 .hold = hold_reasons(machine_, measurement_hold_reason_, worker_hold_reason_),
                 .waiting = waiting_reason()},
                machine_.stepping(), step_s);
}

}  // namespace needlesteer::daemon
