#include "daemon/dds_bridge.hpp"

#include <dds/ddsc/dds_loan_api.h>
#include <malloc.h>

#include <algorithm>
#include <chrono>
#include <thread>

#include <spdlog/spdlog.h>

#include "ipc/measurement_samples.hpp"
#include "ipc/sample_checks.hpp"

namespace needlesteer::daemon {

DdsInputs::DdsInputs(const ipc::Participant& participant, ControlInputs& inputs,
                     SessionLoader& loader, JointStateRules joint_state_rules,
                     config::FeedbackMode feedback)
    : inputs_(inputs),
      loader_(loader),
      joint_state_rules_(std::move(joint_state_rules)),
      trajectory_(participant),
      setpoint_(participant),
      command_(participant),
      joint_state_(participant),
      joint_command_writers_(participant,
                             participant.topic_name(ipc::Topic<ipc::JointCommand>::name)),
      waitset_(ipc::checked(dds_create_waitset(participant.get()), "DDS waitset")) {
  ipc::checked(dds_waitset_attach(waitset_.get(), setpoint_.get(), 0), "DDS waitset attach");
  ipc::checked(dds_waitset_attach(waitset_.get(), command_.get(), 1), "DDS waitset attach");
  ipc::checked(dds_waitset_attach(waitset_.get(), trajectory_.get(), 2), "DDS waitset attach");
  ipc::checked(dds_waitset_attach(waitset_.get(), joint_state_.get(), 3), "DDS waitset attach");
  ipc::checked(dds_waitset_attach(waitset_.get(), joint_command_writers_.get(), 4),
               "DDS waitset attach");
  if (feedback != config::FeedbackMode::none) {
    tip_measurement_.emplace(participant);
    ipc::checked(dds_waitset_attach(waitset_.get(), tip_measurement_->get(), 5),
                 "DDS waitset attach");
  }
  if (feedback == config::FeedbackMode::tip_and_markers) {
    marker_measurement_.emplace(participant);
    ipc::checked(dds_waitset_attach(waitset_.get(), marker_measurement_->get(), 6),
                 "DDS waitset attach");
  }
}

namespace {

// A thread's fault boundary: runs one round of its work; what it throws is logged here and handed
// to the control loop, which goes to FAULT with the reason.
template <class Round>
void guarded(const char* thread, runtime::LatestValue<fem::FaultText>& faults, const Round& round) {
  try {
    round();
  } catch (const std::exception& error) {
    spdlog::error("{} thread: {}", thread, error.what());
    fem::FaultText& reason = faults.write_slot();
    reason.format("the %s thread failed: %s", thread, error.what());
    faults.publish_written();
    std::this_thread::sleep_for(std::chrono::milliseconds(100));  // no flood of a lasting failure
  }
}

}  // namespace

void DdsInputs::run(const std::atomic<bool>& stop) {
  while (!stop.load(std::memory_order_relaxed)) {
    guarded("DDS input", inputs_.input_thread_fault, [this] { take_samples(); });
  }
}

void DdsInputs::take_samples() {
  dds_waitset_wait(waitset_.get(), nullptr, 0, DDS_MSECS(100));
  take_inputs();
  watch_other_controllers();
  inputs_.joint_state_writers.store(joint_state_.matched_writers(), std::memory_order_relaxed);
}

// Each sample in arrival order, checked: a refused one is dropped (the last accepted stays).
void DdsInputs::take_inputs() {
  // A trajectory's checks are the loader's (its verdict goes to the status's trajectory_error).
  trajectory_.take_each([&](const ipc::Trajectory& trajectory) { loader_.submit(trajectory); });
  const JointStateRules& rules = joint_state_rules_;
  const auto accept_joint_state = [&rules](const ipc::JointState& sample, fem::FaultText& reason) {
    return ipc::accept_joint_state(sample, rules.limits, rules.tolerance_rad, reason);
  };
  take_checked(joint_state_, accept_joint_state, [&](const ipc::JointState& joint_state) {
    inputs_.joint_state.publish({Eigen::Map<const robot::JointVector>(joint_state.position_rad),
                                 joint_state.command_sequence_number, monotonic_ns()});
  });
  take_measurements();
  take_checked(setpoint_, ipc::accept_setpoint, [&](const ipc::Setpoint& setpoint) {
    inputs_.setpoint.publish({setpoint.progress, setpoint.sequence_number, monotonic_ns()});
  });
  take_checked(command_, ipc::accept_command, [&](const ipc::Command& command) {
    inputs_.actions.push(static_cast<ipc::Action>(command.action));
  });
}

// The closed loop's measurements, checked: their stamps are the wall-clock times they describe,
// whose age the registration judges against its own clock (the reader's checks are of the bytes
// alone).
void DdsInputs::take_measurements() {
  if (tip_measurement_) {
    take_checked(*tip_measurement_, ipc::accept_tip_measurement,
                 [&](const ipc::TipMeasurement& tip) {
                   inputs_.tip_measurement.publish(ipc::from_sample(tip));
                 });
  }
  if (marker_measurement_) {
    take_checked(*marker_measurement_, ipc::accept_marker_measurement,
                 [&](const ipc::MarkerMeasurement& markers) {
                   inputs_.marker_measurement.publish(ipc::from_sample(markers));
                 });
  }
}

void DdsInputs::refuse(const fem::FaultText& reason) {
  ++rejections_.count;
  rejections_.reason = reason;
  inputs_.rejections.publish(rejections_);
  if ((rejections_.count & (rejections_.count - 1)) == 0) {  // 1, 2, 4, ...: no log flood
    spdlog::warn("{} ({} samples refused so far)", reason.c_str(), rejections_.count);
  }
}

// Discovery: another participant's writer of this robot's joint commands is another controller.
void DdsInputs::watch_other_controllers() {
  joint_command_writers_.update();
  const int others = joint_command_writers_.others();
  if (others == others_seen_) {
    return;
  }
  OtherControllers& slot = inputs_.other_controllers.write_slot();
  slot.count = others;
  slot.first = joint_command_writers_.first_other().c_str();
  inputs_.other_controllers.publish_written();
  if (others > 0) {
    spdlog::error("another controller commands this robot: {}", slot.first.c_str());
  } else {
    spdlog::info("no other controller of this robot on the domain any more");
  }
  others_seen_ = others;
}

DdsPublisher::DdsPublisher(const ipc::Participant& participant, ControlOutputs& outputs,
                           double status_rate_Hz, runtime::LatestValue<fem::FaultText>& faults)
    : outputs_(outputs),
      faults_(faults),
      status_period_s_(1.0 / status_rate_Hz),
      command_(participant),
      tip_(participant),
      status_(participant) {}

bool DdsPublisher::shared_memory() const { return dds_is_shared_memory_available(command_.get()); }

void DdsPublisher::drain() {
  CycleSamples samples;
  while (outputs_.cycles.pop(samples)) {
    if (samples.send_command) {
      command_.write(samples.command);
    }
    tip_.write(samples.tip);
  }
}

void DdsPublisher::run(const std::atomic<bool>& stop) {
  next_status_ = std::chrono::steady_clock::now();
  ipc::Status status{};
  bool have_status = false;  // none is published before the control loop has made one
  while (!stop.load(std::memory_order_relaxed)) {
    guarded("DDS publisher", faults_, [&] {
      drain();
      have_status = outputs_.status.read_new(status) || have_status;
      if (have_status) {
        publish_status(status);
      }
    });
    // Polled: a cycle's samples leave within a millisecond of the control thread's push.
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  guarded("DDS publisher", faults_, [&] {
    drain();
    if (outputs_.status.read_new(status)) {
      status_.write(status);
    }
  });
}

void DdsPublisher::publish_status(const ipc::Status& status) {
  using Clock = std::chrono::steady_clock;
  if (status.state == static_cast<std::uint8_t>(ipc::State::fault) &&
      logged_state_ != status.state) {
    spdlog::error("FAULT: {}", status.fault_reason);
  }
  logged_state_ = status.state;
  if (const auto now = Clock::now(); now >= next_status_) {
    ipc::Status sent = status;
    sent.heap_in_use_bytes = mallinfo2().uordblks;  // off the control thread: it takes a lock
    status_.write(sent);
    // On schedule, but never a burst to catch up after a stall.
    const auto period = std::chrono::duration<double>(status_period_s_);
    next_status_ =
        std::max(next_status_ + std::chrono::duration_cast<Clock::duration>(period), now);
  }
}

}  // namespace needlesteer::daemon
