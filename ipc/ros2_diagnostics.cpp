#include "ipc/ros2_diagnostics.hpp"

#include <array>
#include <cstdio>

#include "ipc/state.hpp"

namespace needlesteer::ipc::ros2 {

namespace {

// A figure with three decimals.
std::string fixed(double value) {
  std::array<char, 32> text{};
  std::snprintf(text.data(), text.size(), "%.3f", value);
  return text.data();
}

std::string milliseconds(double seconds) { return fixed(seconds * 1e3); }

}  // namespace

DiagnosticsSample::DiagnosticsSample(std::string hardware_id)
    : hardware_id_(std::move(hardware_id)) {
  array_.header_.frame_id_ = frame_.data();
  array_.status_ = {1, 1, &status_, false};
}

std::uint8_t DiagnosticsSample::level_of(std::uint8_t state) {
  switch (static_cast<State>(state)) {
    case State::fault:
      return diagnostic_msgs_msg_dds__DiagnosticStatus_Constants_ERROR_;
    case State::hold:
      return diagnostic_msgs_msg_dds__DiagnosticStatus_Constants_WARN_;
    default:
      return diagnostic_msgs_msg_dds__DiagnosticStatus_Constants_OK_;
  }
}

void DiagnosticsSample::add(const char* key, std::string value) {
  texts_.emplace_back(key, std::move(value));
}

const DiagnosticArray& DiagnosticsSample::of(const Status& s, const Time& stamp) {
  const auto state = static_cast<State>(s.state);
  message_ = std::string(to_string(state));
  if (state == State::fault) {
    message_ += std::string(": ") + s.fault_reason;
  } else if (state == State::hold) {
    message_ += std::string(": ") + s.hold_reason;
  }
  texts_.clear();
  add("state", std::string(to_string(state)));
  add("cycles", std::to_string(s.cycles));
  add("overruns", std::to_string(s.overruns));
  add("skipped cycles", std::to_string(s.skipped_cycles));
  add("step time p50 (ms)", milliseconds(s.step_time_p50_s));
  add("step time p99 (ms)", milliseconds(s.step_time_p99_s));
  add("step time max (ms)", milliseconds(s.step_time_max_s));
  add("wake-up latency p99 (ms)", milliseconds(s.wakeup_latency_p99_s));
  add("linearisation age (s)", fixed(s.linearization_age_s));
  add("progress", fixed(s.progress));
  add("tip error mean (mm)", fixed(s.target_error_mean_m * 1e3));
  add("refused samples", std::to_string(s.rejected_sample_count));
  add("last refusal", s.rejected_sample_reason);
  add("hold reason", s.hold_reason);
  add("fault reason", s.fault_reason);
  add("feedback", std::string(to_string(static_cast<FeedbackMode>(s.feedback_mode))));
  add("measurement age (s)", fixed(s.measurement_age_s));
  values_.resize(texts_.size());
  for (std::size_t i = 0; i < texts_.size(); ++i) {
    values_[i] = {texts_[i].first.data(), texts_[i].second.data()};
  }
  status_.level_ = level_of(s.state);
  status_.name_ = name_.data();
  status_.message_ = message_.data();
  status_.hardware_id_ = hardware_id_.data();
  const auto count = static_cast<std::uint32_t>(values_.size());
  status_.values_ = {count, count, values_.data(), false};
  array_.header_.stamp_ = stamp;
  return array_;
}

}  // namespace needlesteer::ipc::ros2
