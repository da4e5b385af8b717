#pragma once
// The daemon's state as the topics carry it (Status::state, JointCommand::state): the wire
// encoding of the state machine in daemon/daemon_state.hpp, shared with every client; and the
// closed loop's mode (Status::feedback_mode).
#include <cstdint>
#include <string_view>

namespace needlesteer::ipc {

/// The values are those of the DDS Status and JointCommand samples (idl/needlesteer_msgs.idl).
enum class State : std::uint8_t {
  idle = 0,
  ready = 1,
  approach = 2,
  inserting = 3,
  hold = 4,
  done = 5,
  fault = 6
};

/// "IDLE", "READY", ... ("?" for a value no state has: a sample from a newer daemon).
std::string_view to_string(State state);

/// Status::feedback_mode: what the controller closes its loop on (feedback.mode).
enum class FeedbackMode : std::uint8_t { none = 0, tip = 1, tip_and_markers = 2 };

/// "none", "tip", "tip_and_markers" (feedback.mode's values; "?" for another).
std::string_view to_string(FeedbackMode mode);

}  // namespace needlesteer::ipc
