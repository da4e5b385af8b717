#include "daemon/dds_bridge.hpp"

#include <dds/ddsc/dds_loan_api.h>

#include <algorithm>
#include <chrono>
#include <thread>

#include <spdlog/spdlog.h>

namespace needlesteer::daemon {

DdsInputs::DdsInputs(const ipc::Participant& participant, ControlInputs& inputs,
                     SessionLoader& loader)
    : inputs_(inputs),
      loader_(loader),
      trajectory_(participant),
      setpoint_(participant),
      command_(participant),
      joint_state_(participant),
      waitset_(ipc::checked(dds_create_waitset(participant.get()), "DDS waitset")) {
  ipc::checked(dds_waitset_attach(waitset_.get(), setpoint_.get(), 0), "DDS waitset attach");
  ipc::checked(dds_waitset_attach(waitset_.get(), command_.get(), 1), "DDS waitset attach");
  ipc::checked(dds_waitset_attach(waitset_.get(), trajectory_.get(), 2), "DDS waitset attach");
  ipc::checked(dds_waitset_attach(waitset_.get(), joint_state_.get(), 3), "DDS waitset attach");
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
  ipc::Trajectory trajectory{};
  if (trajectory_.take_newest(trajectory) > 0) {
    loader_.submit(trajectory);
  }
  ipc::JointState joint_state{};
  if (joint_state_.take_newest(joint_state) > 0) {
    inputs_.joint_state.publish({Eigen::Map<const robot::JointVector>(joint_state.position_rad),
                                 joint_state.command_sequence_number, monotonic_ns()});
  }
  ipc::Setpoint setpoint{};
  if (setpoint_.take_newest(setpoint) > 0) {
    inputs_.setpoint.publish({setpoint.progress, setpoint.sequence_number, monotonic_ns()});
  }
  command_.take_each([&](const ipc::Command& command) {
    if (command.action >= 1 && command.action <= 5) {
      inputs_.actions.push(static_cast<ipc::Action>(command.action));
    }
  });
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
    command_.write(samples.command);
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
    status_.write(status);
    // On schedule, but never a burst to catch up after a stall.
    const auto period = std::chrono::duration<double>(status_period_s_);
    next_status_ =
        std::max(next_status_ + std::chrono::duration_cast<Clock::duration>(period), now);
  }
}

}  // namespace needlesteer::daemon
