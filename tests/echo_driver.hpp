#pragma once
// A robot driver and a tip tracker in an end-to-end test, on the daemon's own model: each joint
// command received is published back as the measured joint state (joint 1 shifted by offset_rad),
// and, while `tracking`, each tip error's tip as the tip tracker's reading, stamped when received
// on the wall clock (a tracker of the model itself: the registration's innovation stays near 0).
#include <algorithm>
#include <atomic>
#include <chrono>
#include <iterator>
#include <mutex>
#include <thread>

#include <Eigen/Core>

#include "ipc/endpoint.hpp"
#include "ipc/measurement_samples.hpp"
#include "ipc/stamp.hpp"
#include "running_daemon.hpp"

namespace needlesteer::testing {

class EchoDriver {
 public:
  explicit EchoDriver(std::uint32_t domain)
      : participant_(client_settings(domain)),
        commands_(participant_),
        tip_errors_(participant_),
        states_(participant_),
        tips_(participant_),
        thread_([this] { run(); }) {}
  ~EchoDriver() {
    stop_ = true;
    thread_.join();
  }
  EchoDriver(const EchoDriver&) = delete;
  EchoDriver& operator=(const EchoDriver&) = delete;

  std::atomic<double> offset_rad{0.0};
  std::atomic<int> echoed{0};
  std::atomic<bool> tracking{false};  ///< publish tip measurements
  std::atomic<int> tracked{0};        ///< tip measurements published

  /// The newest tip error's tip (W, m).
  Eigen::Vector3d last_tip() {
    const std::lock_guard<std::mutex> lock(mutex_);
    return last_tip_;
  }

 private:
  void run() {
    while (!stop_) {
      commands_.take_each([this](const ipc::JointCommand& command) { echo(command); });
      tip_errors_.take_each([this](const ipc::TipError& tip) { track(tip); });
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
  }

  void echo(const ipc::JointCommand& command) {
    ipc::JointState state{};
    state.stamp = command.stamp;
    state.command_sequence_number = command.sequence_number;
    std::copy(std::begin(command.position_rad), std::end(command.position_rad),
              std::begin(state.position_rad));
    state.position_rad[0] += offset_rad.load();
    states_.write(state);
    ++echoed;
  }

  void track(const ipc::TipError& tip) {
    const Eigen::Vector3d p_WTip = Eigen::Map<const Eigen::Vector3d>(tip.tip_w_m);
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      last_tip_ = p_WTip;
    }
    if (tracking) {
      tips_.write(ipc::to_sample({ipc::wall_clock_s(), p_WTip, Eigen::Vector3d::UnitZ()},
                                 static_cast<std::uint32_t>(++tracked)));
    }
  }

  ipc::Participant participant_;
  ipc::Reader<ipc::JointCommand> commands_;
  ipc::Reader<ipc::TipError> tip_errors_;
  ipc::Writer<ipc::JointState> states_;
  ipc::Writer<ipc::TipMeasurement> tips_;
  std::mutex mutex_;
  Eigen::Vector3d last_tip_ = Eigen::Vector3d::Zero();
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

}  // namespace needlesteer::testing
