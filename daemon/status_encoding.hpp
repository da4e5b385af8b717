#pragma once
// The control loop's outputs as wire samples (the "write" of read, decide, write): the joint
// command and tip error of every cycle, and the status (docs/DAEMON.md "Status"). Pure functions
// of what the loop decided, tested on their own; each is real-time safe (fixed-size samples, text
// copied or formatted into their fixed fields).
#include <cstdint>
#include <span>

#include "daemon/daemon_state.hpp"
#include "daemon/input_checks.hpp"
#include "daemon/loop_mailboxes.hpp"
#include "daemon/recent_times.hpp"
#include "daemon/session_exchange.hpp"
#include "ipc/topics.hpp"
#include "runtime/cycle_clock.hpp"
#include "runtime/insertion_session.hpp"

namespace needlesteer::daemon {

/// Why the state holds: each reason null when the state does not hold for it.
struct HoldReasons {
  const char* paused = nullptr;
  const char* setpoint_stale = nullptr;
  const char* measurement_stale = nullptr;
  const char* worker_behind = nullptr;
};

/// The state machine's reasons to hold, with the session's texts for a stale measurement and a
/// worker behind.
[[nodiscard]] HoldReasons hold_reasons(const StateMachine& machine, const char* measurement_stale,
                                       const char* worker_behind);

/// The reasons HOLD holds for, in the order they are cleared by (resume, a setpoint, a
/// measurement, a linearisation), "; "-separated, cut at the field's end.
void write_hold_reasons(const HoldReasons& reasons, std::span<char> out);

/// What the loop decided in a cycle, as its samples and the status report it.
struct LoopFacts {
  const runtime::CycleResult& result;  ///< the cycle's
  State state = State::idle;
  const fem::FaultText& fault;  ///< the FAULT's (or abort's) reason
  const runtime::CycleCounts& counts;
  const runtime::InsertionSession& session;
  const TrajectoryRejection& trajectory_rejection;
  const SampleRejections& sample_rejections;
  std::uint32_t setpoint_sequence_number = 0;  ///< of the setpoint the cycle followed
  double progress = 0.0;                       ///< the c it followed
  std::uint32_t progress_limited_cycles = 0;
  bool send_command = true;  ///< false while another controller commands the robot
  HoldReasons hold;          ///< meaningful in HOLD only
  /// Why no command is sent yet (static text; nullptr: none): the status's hold_reason outside
  /// HOLD.
  const char* waiting = nullptr;
};

/// The joint command and tip error of one cycle, stamped with the wall clock as ROS 2 messages are.
[[nodiscard]] CycleSamples encode_cycle(const LoopFacts& facts, std::uint32_t sequence_number);

/// The loop's timing figures over its recent cycles.
struct LoopTiming {
  RecentTimes<512>::Summary step_times;
  RecentTimes<512>::Summary wake_latencies;
};

[[nodiscard]] ipc::Status encode_status(const LoopFacts& facts, const LoopTiming& timing);

/// The write part of a cycle: the samples numbered and queued for the publisher thread, the
/// commands remembered (what a measured joint state answers), the status made at its rate and
/// at once when the state changes. Real-time safe.
class CycleWriter {
 public:
  /// status_every_cycles: the status (its percentiles sort 512 values each) is made every so
  /// many cycles; the controller's view every view_every_cycles (0: never).
  CycleWriter(ControlOutputs& outputs, int status_every_cycles, int view_every_cycles = 0);

  /// How late the thread woke after the cycle's deadline (s).
  void add_wake_latency(double late_s) { wake_latencies_.add(late_s); }
  /// step_s: how long the cycle's decision took (counted while stepping).
  void write(const LoopFacts& facts, bool stepping, double step_s);

  [[nodiscard]] const CommandHistory& commands() const { return commands_; }

 private:
  CommandHistory commands_;
  ControlOutputs& outputs_;
  RecentTimes<512> step_times_;      ///< the inverse steps' durations
  RecentTimes<512> wake_latencies_;  ///< how late the thread woke after each deadline
  std::uint32_t sequence_ = 1;       ///< 0 is "not known" in JointState_
  std::uint32_t status_every_cycles_;
  std::uint32_t view_every_cycles_;
  State status_state_ = State::idle;  ///< the state of the last status made
};

}  // namespace needlesteer::daemon
