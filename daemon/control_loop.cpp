#include "daemon/control_loop.hpp"

#include <algorithm>
#include <cmath>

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
              1, static_cast<int>(scenario.run.rate_Hz / (2.0 * scenario.daemon.status_rate_Hz))),
          .view_every_cycles =
              draws_view(scenario.ros2)
                  ? std::max(1, static_cast<int>(
                                    std::lround(scenario.run.rate_Hz / ControllerView::kRate_Hz)))
                  : 0};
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
      writer_(outputs, settings.status_every_cycles, settings.view_every_cycles),
      progress_(session.scenario().run),
      overruns_(settings.max_consecutive_overruns),
      end_(settings.done_tolerance_m, settings.rate_Hz),
      robot_({settings.joint_state_max_age_s, settings.max_joint_deviation_rad}),
      gate_(settings.discovery_wait_s, settings.expect_robot_driver) {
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
  gate_.begin_cycle(now_ns);
  if (gate_.discovery_over()) {  // until then the operator's actions wait in their queue
    apply_actions();
    outputs_.taking_actions.store(true, std::memory_order_relaxed);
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
  outputs_.cycle_count.store(clock_.counts().cycles, std::memory_order_relaxed);
  outputs_.overrun_count.store(clock_.counts().overruns, std::memory_order_relaxed);
}

// A new trajectory's session replaces the one in use between insertions (the loader frees the old
// one): READY on the new path.
void ControlLoop::adopt_offered_session() {
  if (exchange_ == nullptr) {
    return;
  }
  exchange_->take_rejection(rejection_);
  if (reset_pending_ && exchange_->take_fresh_session_failure(fault_text_)) {
    reset_pending_ = false;  // FAULT, with the reset's reason
    machine_.handle(Event::fault);
    fault_.format("the reset failed: %s", fault_text_.c_str());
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

// With a robot driver expected, START waits for its pose (the status says why).
void ControlLoop::start() {
  if (!gate_.may_start(robot_.pose_known())) {
    return;
  }
  if (machine_.handle(Event::start)) {
    gate_.started();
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

// A HOLD for the compliance worker ends once a fresher linearisation arrived, and in FAULT when
// the worker stopped.
void ControlLoop::check_worker() {
  if (!machine_.worker_behind()) {
    return;
  }
  if (const char* failure = session_->worker_failure()) {
    fault_text_ = failure;
    fault(fault_text_);
  } else if (session_->worker_hold_reason() == nullptr) {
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
// with the needle in the gel before this daemon started an insertion (one interrupted by a
// restart), is a FAULT: no command can hold it, and no approach may drag the needle through the
// tissue (docs/SAFETY.md rule 9).
void ControlLoop::follow_measured_robot() {
  const robot::JointVector& measured_rad = robot_.position_rad();
  if (session_->model().chain.limits().clamp(measured_rad) != measured_rad) {
    fault(kOutsideLimitsFault);
    return;
  }
  if (!gate_.commanded() || (measured_rad - guard_.last_q_rad()).cwiseAbs().maxCoeff() >
                                settings_.max_joint_deviation_rad) {
    guard_.stand_at(measured_rad);
    approach_.stop();
    at_start_ = measured_rad == session_->start().ik.q_rad;
  }
  if (gate_.pose_inherited() && session_->needle_in_gel(measured_rad)) {
    fault(kNeedleInGelFault);
  }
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

}  // namespace needlesteer::daemon
