#include "daemon/status_encoding.hpp"

#include <algorithm>
#include <array>
#include <cstdio>
#include <cstring>

#include "ipc/stamp.hpp"

namespace needlesteer::daemon {

namespace {

template <std::size_t N>
void copy3(const Eigen::Vector3d& v, double (&out)[N]) {  // NOLINT(modernize-avoid-c-arrays)
  static_assert(N == 3);
  for (int i = 0; i < 3; ++i) {
    out[i] = v[i];
  }
}

// NOLINTNEXTLINE(modernize-avoid-c-arrays): the IDL's fixed-size string fields
template <std::size_t N>
void copy_text(const char* text, char (&out)[N]) {
  std::snprintf(out, N, "%s", text);
}

ipc::FeedbackMode wire_mode(config::FeedbackMode mode) {
  switch (mode) {
    case config::FeedbackMode::none:
      return ipc::FeedbackMode::none;
    case config::FeedbackMode::tip:
      return ipc::FeedbackMode::tip;
    case config::FeedbackMode::tip_and_markers:
      return ipc::FeedbackMode::tip_and_markers;
  }
  return ipc::FeedbackMode::none;
}

// The closed loop's figures, this insertion's (runtime/measurement_feedback.hpp).
void describe_feedback(const runtime::FeedbackStatus& feedback, ipc::Status& status) {
  status.feedback_mode = static_cast<std::uint8_t>(wire_mode(feedback.mode));
  status.measurement_age_s = feedback.tip_age_s;
  status.measurements_accepted = static_cast<std::uint32_t>(feedback.accepted);
  status.measurements_refused = static_cast<std::uint32_t>(feedback.refused);
  copy_text(feedback.last_refusal, status.measurement_refusal_reason);
  status.registration_innovation_m = feedback.innovation_m;
}

void describe_timing(const LoopFacts& facts, const LoopTiming& timing, ipc::Status& status) {
  status.step_time_p50_s = timing.step_times.p50_s;
  status.step_time_p99_s = timing.step_times.p99_s;
  status.step_time_max_s = timing.step_times.max_s;
  status.wakeup_latency_p50_s = timing.wake_latencies.p50_s;
  status.wakeup_latency_p99_s = timing.wake_latencies.p99_s;
  status.wakeup_latency_max_s = timing.wake_latencies.max_s;
  status.cycles = static_cast<std::uint32_t>(facts.counts.cycles);
  status.overruns = static_cast<std::uint32_t>(facts.counts.overruns);
  status.skipped_cycles = static_cast<std::uint32_t>(facts.counts.skipped);
  status.linearization_age_s = facts.result.linearization.age_s;  // 0 in sync: in the step
}

void describe_insertion(const LoopFacts& facts, ipc::Status& status) {
  const runtime::InsertionSession& session = facts.session;
  status.constraint_count = static_cast<std::uint32_t>(facts.result.step.constraint_rows);
  status.path_length_m = session.path_length_m();
  const runtime::ErrorStatistics& errors = session.report();
  status.tracked_cycles = static_cast<std::uint32_t>(errors.count());
  status.target_error_mean_m = errors.mean_m();
  status.target_error_max_m = errors.max_m();
  status.target_error_final_m = errors.final_m();
  status.done_tolerance_m = session.scenario().daemon.done_tolerance_m;
  status.progress = facts.progress;
  status.progress_limited_cycles = facts.progress_limited_cycles;
}

void describe_refusals(const LoopFacts& facts, ipc::Status& status) {
  status.trajectory_sequence_number = facts.session.trajectory_sequence_number();
  status.trajectory_rejected_sequence_number = facts.trajectory_rejection.sequence_number;
  static_assert(sizeof status.trajectory_error == sizeof facts.trajectory_rejection.reason);
  std::memcpy(status.trajectory_error, facts.trajectory_rejection.reason.data(),
              sizeof status.trajectory_error);
  status.rejected_sample_count = facts.sample_rejections.count;
  copy_text(facts.sample_rejections.reason.c_str(), status.rejected_sample_reason);
}

}  // namespace

CycleSamples encode_cycle(const LoopFacts& facts, std::uint32_t sequence_number) {
  const runtime::CycleResult& result = facts.result;
  CycleSamples samples;
  samples.send_command = facts.send_command;
  ipc::JointCommand& command = samples.command;
  command.stamp = ipc::wall_stamp();
  command.sequence_number = sequence_number;
  command.state = static_cast<std::uint8_t>(facts.state);
  command.setpoint_sequence_number = facts.setpoint_sequence_number;
  static_assert(std::size(decltype(command.position_rad){}) == robot::kJointCount);
  for (int i = 0; i < robot::kJointCount; ++i) {
    command.position_rad[i] = result.q_rad[i];
    command.velocity_rad_s[i] = result.qdot_rad_s[i];
  }
  ipc::TipError& tip = samples.tip;
  tip.stamp = command.stamp;
  tip.sequence_number = sequence_number;
  copy3(result.objective.e, tip.error_w_m);
  tip.error_norm_m = result.objective.e.norm();
  tip.theta1_rad = result.objective.theta1_rad;
  tip.theta2_rad = result.objective.theta2_rad;
  tip.blend_weight = result.objective.w2;
  tip.insertion_depth_m = result.inserted_length_m;
  tip.progress = facts.progress;
  copy3(result.p_WTip, tip.tip_w_m);
  copy3(result.p_WTarget, tip.target_w_m);
  return samples;
}

HoldReasons hold_reasons(const StateMachine& machine, const char* measurement_stale,
                         const char* worker_behind) {
  return {.paused = machine.paused() ? "paused by the operator" : nullptr,
          .setpoint_stale =
              machine.setpoint_stale()
                  ? "the setpoint is older than daemon.setpoint_max_age_s (no client drives it)"
                  : nullptr,
          .measurement_stale = machine.measurement_stale() ? measurement_stale : nullptr,
          .worker_behind = machine.worker_behind() ? worker_behind : nullptr};
}

void write_hold_reasons(const HoldReasons& reasons, std::span<char> out) {
  const std::array<const char*, 4> in_order{reasons.paused, reasons.setpoint_stale,
                                            reasons.measurement_stale, reasons.worker_behind};
  std::size_t used = 0;
  out[0] = '\0';
  for (const char* reason : in_order) {
    if (reason != nullptr && used < out.size()) {
      const int n =
          std::snprintf(out.data() + used, out.size() - used, "%s%s", used > 0 ? "; " : "", reason);
      used += n > 0 ? static_cast<std::size_t>(n) : 0;
    }
  }
}

ipc::Status encode_status(const LoopFacts& facts, const LoopTiming& timing) {
  ipc::Status status{};
  status.stamp = ipc::wall_stamp();
  status.state = static_cast<std::uint8_t>(facts.state);
  static_assert(sizeof status.fault_reason == fem::FaultText::kCapacity + 1);
  std::memcpy(status.fault_reason, facts.fault.c_str(), sizeof status.fault_reason);
  describe_timing(facts, timing, status);
  describe_insertion(facts, status);
  describe_refusals(facts, status);
  if (facts.state == State::hold) {
    write_hold_reasons(facts.hold, status.hold_reason);
  } else if (facts.waiting != nullptr) {
    copy_text(facts.waiting, status.hold_reason);
  }
  describe_feedback(facts.session.feedback_status(), status);
  return status;
}

CycleWriter::CycleWriter(ControlOutputs& outputs, int status_every_cycles, int view_every_cycles)
    : outputs_(outputs),
      status_every_cycles_(static_cast<std::uint32_t>(std::max(1, status_every_cycles))),
      view_every_cycles_(static_cast<std::uint32_t>(std::max(0, view_every_cycles))) {}

void CycleWriter::write(const LoopFacts& facts, bool stepping, double step_s) {
  const CycleSamples samples = encode_cycle(facts, sequence_);
  if (!outputs_.cycles.push(samples)) {
    outputs_.dropped.fetch_add(1, std::memory_order_relaxed);
  }
  if (view_every_cycles_ > 0 && sequence_ % view_every_cycles_ == 0) {
    take_view(facts.session, facts.result.p_WTarget, samples.tip.stamp, sequence_,
              outputs_.view.write_slot());
    outputs_.view.publish_written();
  }
  commands_.record(sequence_, facts.result.q_rad);
  ++sequence_;
  if (stepping) {
    step_times_.add(step_s);
  }
  if (sequence_ % status_every_cycles_ == 0 || facts.state != status_state_) {
    status_state_ = facts.state;
    outputs_.status.publish(
        encode_status(facts, {step_times_.summary(), wake_latencies_.summary()}));
  }
}

}  // namespace needlesteer::daemon
