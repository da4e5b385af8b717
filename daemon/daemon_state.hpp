#pragma once
// The daemon's state machine (ARCHITECTURE.md section 3):
//   IDLE (no trajectory) -> READY (trajectory loaded) -> APPROACH (start: the tip outside the
//   gel) -> INSERTING (the tip in the gel) -> DONE (the end of the path reached);
//   HOLD: paused by the operator, the setpoint older than its allowed age, (closed loop) the tip
//   measurement older than its allowed age, or the compliance worker behind (the tip
//   compliance.hold_distance_m from the linearised state); the robot holds its last command, and
//   the state returns to APPROACH or INSERTING on resume, a fresh setpoint, a fresh measurement,
//   a fresh linearisation (all needed when several caused it);
//   FAULT: a numerical failure, a limit, a stale linearisation, or abort: the robot holds its
//   last safe command and the reason is published; only reset leaves it.
// Reset returns to READY (IDLE without a trajectory): the controller restarts from the start pose.
// Pure: the daemon feeds it events and acts on the state; real-time safe.
#include <cstdint>
#include <string_view>
#include <utility>

#include "ipc/state.hpp"

namespace needlesteer::daemon {

/// The states are the wire encoding of ipc/state.hpp.
using ipc::State;

enum class Event : std::uint8_t {
  trajectory,         ///< a valid trajectory was received
  start,              ///< operator: start the insertion
  pause,              ///< operator
  resume,             ///< operator
  abort,              ///< operator: stop here, FAULT until reset
  reset,              ///< operator: back to READY from DONE or FAULT
  setpoint_stale,     ///< the newest setpoint is older than its allowed age
  setpoint_fresh,     ///< a setpoint within its allowed age again
  measurement_stale,  ///< closed loop: the step held, its tip measurement too old (or none yet)
  measurement_fresh,  ///< closed loop: a tip measurement within its allowed age again
  worker_behind,      ///< the step held: the tip too far from the linearised state's
  worker_caught_up,   ///< a fresher linearisation arrived
  entered_gel,        ///< the controller's step punctured the surface
  reached_end,        ///< c = 1 and the step's target reached
  fault               ///< the controller's step failed (the reason travels separately)
};

using ipc::to_string;
std::string_view to_string(Event event);

class StateMachine {
 public:
  [[nodiscard]] State state() const { return state_; }
  /// Whether the controller steps in this state (APPROACH, INSERTING); otherwise the command holds.
  [[nodiscard]] bool stepping() const {
    return state_ == State::approach || state_ == State::inserting;
  }
  /// Applies the event; true when it was accepted (changed the state or its hold reasons),
  /// false when it has no meaning in this state (a start without trajectory, a resume unpaused).
  bool handle(Event event);

  // Why it holds (each reason stays until its own event clears it).
  [[nodiscard]] bool paused() const { return paused_; }
  [[nodiscard]] bool setpoint_stale() const { return stale_; }
  [[nodiscard]] bool measurement_stale() const { return measurement_stale_; }
  [[nodiscard]] bool worker_behind() const { return worker_behind_; }

 private:
  bool handle_hold_reason(Event event);
  /// The flag an event sets (true) or clears (false): puncture's, or a reason to hold; nullptr for
  /// another event.
  std::pair<bool*, bool> flag_of(Event event);
  void leave_hold_if_clear();

  State state_ = State::idle;
  bool in_gel_ = false;  ///< where HOLD returns to
  bool paused_ = false;
  bool stale_ = false;
  bool measurement_stale_ = false;
  bool worker_behind_ = false;
};

}  // namespace needlesteer::daemon
