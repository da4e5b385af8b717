#include "daemon/dds_publisher.hpp"

#include <dds/ddsc/dds_loan_api.h>
#include <malloc.h>

#include <algorithm>
#include <chrono>
#include <stdexcept>
#include <thread>

#include <spdlog/spdlog.h>

#include "daemon/fault_boundary.hpp"
#include "daemon/ros2_topic_names.hpp"

namespace needlesteer::daemon {

Ros2Commands::Ros2Commands(const ipc::Participant& participant, const config::Scenario& scenario)
    : samples_(scenario.ros2.joint_names, 1.0 / scenario.run.rate_Hz) {
  const std::string topic = ros2_command_topic_name(scenario);
  switch (scenario.ros2.command_interface) {
    case config::CommandInterface::forward_position:
      forward_position_.emplace(
          participant, ipc::ros2::topic<ipc::ros2::Float64MultiArray>(topic, ipc::ros2::kStream));
      break;
    case config::CommandInterface::joint_trajectory:
      joint_trajectory_.emplace(
          participant, ipc::ros2::topic<ipc::ros2::JointTrajectory>(topic, ipc::ros2::kStream));
      break;
    case config::CommandInterface::none:
      throw std::logic_error("Ros2Commands for command_interface \"none\"");
  }
}

void Ros2Commands::write(const ipc::JointCommand& command) {
  if (forward_position_) {
    forward_position_->write(samples_.forward_position(command));
  } else {
    joint_trajectory_->write(samples_.joint_trajectory(command));
  }
}

DdsPublisher::DdsPublisher(const ipc::Participant& participant, ControlOutputs& outputs,
                           const config::Scenario& scenario,
                           runtime::LatestValue<fem::FaultText>& faults)
    : outputs_(outputs),
      faults_(faults),
      status_period_s_(1.0 / scenario.daemon.status_rate_Hz),
      command_(participant),
      tip_(participant),
      status_(participant) {
  if (scenario.ros2.enabled && scenario.ros2.command_interface != config::CommandInterface::none) {
    ros2_commands_.emplace(participant, scenario);
  }
}

bool DdsPublisher::shared_memory() const { return dds_is_shared_memory_available(command_.get()); }

void DdsPublisher::drain() {
  CycleSamples samples;
  while (outputs_.cycles.pop(samples)) {
    if (samples.send_command) {
      command_.write(samples.command);
      if (ros2_commands_) {
        ros2_commands_->write(samples.command);
      }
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
