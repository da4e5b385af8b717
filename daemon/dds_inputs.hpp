#pragma once
// The daemon's DDS input thread (ARCHITECTURE.md section 3), so that the control thread makes no
// DDS call: it waits for setpoints, commands, measured joints and the tip and marker measurements,
// on needlesteer's own topics and the standard ROS 2 ones (docs/DAEMON.md "From ROS 2"), checks
// each sample and hands the accepted ones over through the lock-free mailboxes (trajectories go
// to the session loader).
#include <atomic>
#include <cstdint>
#include <optional>

#include "daemon/joint_state_sources.hpp"
#include "daemon/loop_mailboxes.hpp"
#include "daemon/session_loader.hpp"
#include "ipc/endpoint.hpp"
#include "ipc/publication_monitor.hpp"
#include "ipc/ros2_samples.hpp"

namespace needlesteer::daemon {

/// What the input thread checks a measured joint state against (ipc/sample_checks.hpp).
struct JointStateRules {
  robot::JointLimits limits;
  double tolerance_rad = 0.0;
};

/// The standard ROS 2 inputs' readers (those the scenario's [ros2] turns on) and what their
/// samples are converted with (ipc/ros2_samples.hpp).
struct Ros2Readers {
  Ros2Readers(const ipc::Participant& participant, const config::Scenario& scenario);

  ipc::ros2::JointNames joint_names;
  ipc::ros2::Frames frames;
  std::optional<ipc::Reader<ipc::ros2::JointState>> joint_states;
  std::optional<ipc::Reader<ipc::ros2::PoseStamped>> tip_pose;
  std::optional<ipc::Reader<ipc::ros2::PoseArray>> gel_markers;
  std::optional<ipc::Reader<ipc::ros2::Path>> planned_path;
  std::uint32_t tip_poses_taken = 0;  ///< a tracker's pose has no number: counted here
  std::uint32_t marker_poses_taken = 0;
  /// A path has none either: numbered from kFirstPathNumber, apart from the native trajectories'.
  std::uint32_t paths_taken = 0;
  static constexpr std::uint32_t kFirstPathNumber = 0x80000000U;
};

class DdsInputs {
 public:
  /// Every sample is checked before it is handed over (ipc/sample_checks.hpp); a refused one is
  /// counted, with its reason, for the status. Discovery tells of other joint-command writers.
  /// The measurements' topics are read only when the loop closes on them (the scenario's
  /// feedback.mode): an open-loop daemon needs no grant for them under DDS Security. The
  /// standard ROS 2 inputs are read beside the native ones when the scenario's ros2.enabled.
  DdsInputs(const ipc::Participant& participant, ControlInputs& inputs, SessionLoader& loader,
            const config::Scenario& scenario);
  /// The thread's body: until `stop` (wakes at least every 100 ms to look). A fault boundary:
  /// what a round throws is logged and handed to the control loop (FAULT), and the thread goes on.
  void run(const std::atomic<bool>& stop);

 private:
  /// The input thread wakes when the reader has data (a reader that is off: nothing).
  template <class Reader>
  void attach(const Reader& reader) {
    ipc::checked(dds_waitset_attach(waitset_.get(), reader.get(), reader.get()),
                 "DDS waitset attach");
  }
  template <class Reader>
  void attach(const std::optional<Reader>& reader) {
    if (reader) {
      attach(*reader);
    }
  }
  void take_samples();
  void take_inputs();
  void take_joint_states();
  void take_measurements();
  void take_ros2_measurements();
  void take_ros2_path();
  void deliver_joint_state(const ipc::JointState& joint_state, bool answers_on_path);
  void watch_other_controllers();
  void refuse(const fem::FaultText& reason);
  /// Each sample in arrival order: delivered when accept(sample, reason) says so, else refused.
  template <class Sample, class Accept, class Deliver>
  void take_checked(ipc::Reader<Sample>& reader, const Accept& accept, const Deliver& deliver) {
    reader.take_each([&](const Sample& sample) {
      if (accept(sample, reason_)) {
        deliver(sample);
      } else {
        refuse(reason_);
      }
    });
  }

  ControlInputs& inputs_;
  SessionLoader& loader_;
  JointStateRules joint_state_rules_;
  JointStateSources joint_state_sources_;
  ipc::Reader<ipc::Trajectory> trajectory_;
  ipc::Reader<ipc::Setpoint> setpoint_;
  ipc::Reader<ipc::Command> command_;
  ipc::Reader<ipc::JointState> joint_state_;
  std::optional<ipc::Reader<ipc::TipMeasurement>> tip_measurement_;
  std::optional<ipc::Reader<ipc::MarkerMeasurement>> marker_measurement_;
  std::optional<Ros2Readers> ros2_;
  ipc::JointState converted_joint_state_{};  ///< a ROS 2 sample as the native one
  ipc::TipMeasurement converted_tip_{};
  ipc::MarkerMeasurement converted_markers_{};
  ipc::Trajectory converted_path_{};
  ipc::PublicationMonitor joint_command_writers_;
  /// Another writer of the ROS 2 controller's commands (a teleoperation node) is one too.
  std::optional<ipc::PublicationMonitor> ros2_command_writers_;
  ipc::Entity waitset_;
  SampleRejections rejections_;
  fem::FaultText reason_;
  int others_seen_ = 0;
};

}  // namespace needlesteer::daemon
