#include "daemon/dds_publisher.hpp"

#include <dds/ddsc/dds_loan_api.h>
#include <malloc.h>

#include <algorithm>
#include <chrono>
#include <thread>

#include <spdlog/spdlog.h>

#include "daemon/fault_boundary.hpp"

namespace needlesteer::daemon {

DdsPublisher::DdsPublisher(const ipc::Participant& participant, ControlOutputs& outputs,
                           const config::Scenario& scenario, const fem::TetMesh& gel_mesh,
                           runtime::LatestValue<fem::FaultText>& faults)
    : outputs_(outputs),
      faults_(faults),
      status_period_s_(1.0 / scenario.daemon.status_rate_Hz),
      command_(participant),
      tip_(participant),
      status_(participant) {
  if (scenario.ros2.enabled) {
    ros2_.emplace(participant, scenario, gel_mesh);
  }
}

bool DdsPublisher::shared_memory() const { return dds_is_shared_memory_available(command_.get()); }

void DdsPublisher::drain() {
  CycleSamples samples;
  while (outputs_.cycles.pop(samples)) {
    if (samples.send_command) {
      command_.write(samples.command);
    }
    tip_.write(samples.tip);
    if (ros2_) {
      ros2_->cycle(samples);
    }
  }
}

void DdsPublisher::run(const std::atomic<bool>& stop) {
  next_status_ = std::chrono::steady_clock::now();
  ipc::Status status{};
  bool have_status = false;  // none is published before the control loop has made one
  while (!stop.load(std::memory_order_relaxed)) {
    guarded("DDS publisher", faults_, [&] {
      drain();
      if (ros2_ && outputs_.view.take_new()) {
        ros2_->view(outputs_.view.current());
      }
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
    if (ros2_) {
      ros2_->status(sent, now);
    }
  }
}

}  // namespace needlesteer::daemon
