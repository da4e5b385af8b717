#pragma once
// The daemon's state as the topics carry it (Status::state, JointCommand::state): the wire
// encoding of the state machine in daemon/daemon_state.hpp, shared with every client.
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

}  // namespace needlesteer::ipc
