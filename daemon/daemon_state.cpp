#include "daemon/daemon_state.hpp"

#include <array>

namespace needlesteer::daemon {

std::string_view to_string(Event event) {
  static constexpr std::array<std::string_view, 15> kNames = {"trajectory",
                                                              "start",
                                                              "pause",
                                                              "resume",
                                                              "abort",
                                                              "reset",
                                                              "setpoint_stale",
                                                              "setpoint_fresh",
                                                              "measurement_stale",
                                                              "measurement_fresh",
                                                              "worker_behind",
                                                              "worker_caught_up",
                                                              "entered_gel",
                                                              "reached_end",
                                                              "fault"};
  return kNames.at(static_cast<std::size_t>(event));
}

bool StateMachine::handle(Event event) {
  if (event == Event::abort || event == Event::fault) {
    if (state_ == State::idle || state_ == State::fault) {
      return false;
    }
    state_ = State::fault;
    return true;
  }
  switch (state_) {
    case State::idle:
    case State::ready:
      if (event == Event::trajectory) {
        state_ = State::ready;
        return true;
      }
      if (event == Event::start && state_ == State::ready) {
        state_ = State::approach;
        in_gel_ = paused_ = stale_ = measurement_stale_ = worker_behind_ = false;
        return true;
      }
      return false;
    case State::approach:
    case State::inserting:
    case State::hold:
      return handle_hold_reason(event);
    case State::done:
    case State::fault:
      if (event == Event::reset) {
        state_ = State::ready;
        return true;
      }
      return false;
  }
  return false;
}

namespace {

// Sets a hold reason's flag; false when it had that value already (the event changes nothing).
bool set_flag(bool& flag, bool value) {
  if (flag == value) {
    return false;
  }
  flag = value;
  return true;
}

}  // namespace

std::pair<bool*, bool> StateMachine::flag_of(Event event) {
  switch (event) {
    case Event::entered_gel:
      return {&in_gel_, true};
    case Event::pause:
      return {&paused_, true};
    case Event::resume:
      return {&paused_, false};
    case Event::setpoint_stale:
      return {&stale_, true};
    case Event::setpoint_fresh:
      return {&stale_, false};
    case Event::measurement_stale:
      return {&measurement_stale_, true};
    case Event::measurement_fresh:
      return {&measurement_stale_, false};
    case Event::worker_behind:
      return {&worker_behind_, true};
    case Event::worker_caught_up:
      return {&worker_behind_, false};
    default:
      return {nullptr, false};
  }
}

// The running states: puncture, the end, and the four reasons to hold.
bool StateMachine::handle_hold_reason(Event event) {
  if (event == Event::reached_end) {
    state_ = State::done;
    return true;
  }
  const auto [flag, value] = flag_of(event);
  if (flag == nullptr || !set_flag(*flag, value)) {
    return false;
  }
  leave_hold_if_clear();
  return true;
}

void StateMachine::leave_hold_if_clear() {
  if (paused_ || stale_ || measurement_stale_ || worker_behind_) {
    state_ = State::hold;
  } else {
    state_ = in_gel_ ? State::inserting : State::approach;
  }
}

}  // namespace needlesteer::daemon
