#include "daemon/dds_inputs.hpp"

#include <spdlog/spdlog.h>

#include "daemon/fault_boundary.hpp"
#include "daemon/ros2_topic_names.hpp"
#include "ipc/measurement_samples.hpp"
#include "ipc/sample_checks.hpp"
#include "runtime/cycle_clock.hpp"

namespace needlesteer::daemon {

using runtime::monotonic_ns;

namespace {

// A standard input's reader on the topic, or none when the topic is off ("").
template <class Sample>
void read_ros2(std::optional<ipc::Reader<Sample>>& reader, const ipc::Participant& participant,
               const std::string& name, const config::Scenario& scenario,
               const ipc::TopicQos& qos = ipc::ros2::kSubscription) {
  if (!name.empty()) {
    reader.emplace(participant, ipc::ros2::topic<Sample>(ros2_topic_name(name, scenario), qos));
  }
}

}  // namespace

Ros2Readers::Ros2Readers(const ipc::Participant& participant, const config::Scenario& scenario)
    : joint_names(scenario.ros2.joint_names),
      frames{scenario.ros2.frames.world, scenario.ros2.frames.gel, scenario.gel.X_WG} {
  const config::Ros2Topics& topics = scenario.ros2.topics;
  read_ros2(joint_states, participant, topics.joint_states, scenario);
  read_ros2(planned_path, participant, topics.planned_path, scenario, ipc::ros2::kPathSubscription);
  if (scenario.feedback.mode != config::FeedbackMode::none) {
    read_ros2(tip_pose, participant, topics.tip_pose, scenario);
  }
  if (scenario.feedback.mode == config::FeedbackMode::tip_and_markers) {
    read_ros2(gel_markers, participant, topics.gel_markers, scenario);
  }
}

DdsInputs::DdsInputs(const ipc::Participant& participant, ControlInputs& inputs,
                     SessionLoader& loader, const config::Scenario& scenario)
    : inputs_(inputs),
      loader_(loader),
      joint_state_rules_{scenario.robot.chain.limits(), scenario.daemon.max_joint_deviation_rad},
      joint_state_sources_(scenario.daemon.joint_state_max_age_s,
                           participant.topic_name(ipc::Topic<ipc::JointState>::name),
                           ros2_joint_states_name(scenario)),
      trajectory_(participant),
      setpoint_(participant),
      command_(participant),
      joint_state_(participant),
      joint_command_writers_(participant,
                             participant.topic_name(ipc::Topic<ipc::JointCommand>::name)),
      waitset_(ipc::checked(dds_create_waitset(participant.get()), "DDS waitset")) {
  attach(setpoint_);
  attach(command_);
  attach(trajectory_);
  attach(joint_state_);
  attach(joint_command_writers_);
  if (const std::string topic = ros2_command_topic_name(scenario); !topic.empty()) {
    ros2_command_writers_.emplace(participant, topic);
    attach(*ros2_command_writers_);
  }
  const config::FeedbackMode feedback = scenario.feedback.mode;
  if (feedback != config::FeedbackMode::none) {
    tip_measurement_.emplace(participant);
    attach(*tip_measurement_);
  }
  if (feedback == config::FeedbackMode::tip_and_markers) {
    marker_measurement_.emplace(participant);
    attach(*marker_measurement_);
  }
  if (scenario.ros2.enabled) {
    ros2_.emplace(participant, scenario);
    attach(ros2_->joint_states);
    attach(ros2_->tip_pose);
    attach(ros2_->gel_markers);
    attach(ros2_->planned_path);
  }
}

void DdsInputs::run(const std::atomic<bool>& stop) {
  while (!stop.load(std::memory_order_relaxed)) {
    guarded("DDS input", inputs_.input_thread_fault, [this] { take_samples(); });
  }
}

void DdsInputs::take_samples() {
  dds_waitset_wait(waitset_.get(), nullptr, 0, DDS_MSECS(100));
  take_inputs();
  watch_other_controllers();
  const bool ros2_joint_states = ros2_ && ros2_->joint_states;
  inputs_.joint_state_writers.store(
      joint_state_.matched_writers() +
          (ros2_joint_states ? ros2_->joint_states->matched_writers() : 0),
      std::memory_order_relaxed);
}

// Each sample in arrival order, checked: a refused one is dropped (the last accepted stays).
void DdsInputs::take_inputs() {
  // A trajectory's checks are the loader's (its verdict goes to the status's trajectory_error).
  trajectory_.take_each([&](const ipc::Trajectory& trajectory) { loader_.submit(trajectory); });
  if (ros2_ && ros2_->planned_path) {
    take_ros2_path();
  }
  take_joint_states();
  take_measurements();
  take_checked(setpoint_, ipc::accept_setpoint, [&](const ipc::Setpoint& setpoint) {
    inputs_.setpoint.publish({setpoint.progress, setpoint.sequence_number, monotonic_ns()});
  });
  take_checked(command_, ipc::accept_command, [&](const ipc::Command& command) {
    inputs_.actions.push(static_cast<ipc::Action>(command.action));
  });
}

// The robot's state, from the native topic or the standard one (one of them at a time), checked.
void DdsInputs::take_joint_states() {
  const JointStateRules& rules = joint_state_rules_;
  take_checked(
      joint_state_,
      [&](const ipc::JointState& sample, fem::FaultText& reason) {
        return joint_state_sources_.accept(JointStateSources::native, monotonic_ns(), reason) &&
               ipc::accept_joint_state(sample, rules.limits, rules.tolerance_rad, reason);
      },
      [&](const ipc::JointState& sample) { deliver_joint_state(sample, false); });
  if (!ros2_ || !ros2_->joint_states) {
    return;
  }
  take_checked(
      *ros2_->joint_states,
      [&](const ipc::ros2::JointState& sample, fem::FaultText& reason) {
        return joint_state_sources_.accept(JointStateSources::ros2, monotonic_ns(), reason) &&
               ipc::ros2::joint_state_from(sample, ros2_->joint_names, converted_joint_state_,
                                           reason) &&
               ipc::accept_joint_state(converted_joint_state_, rules.limits, rules.tolerance_rad,
                                       reason, "joint_states");
      },
      [&](const ipc::ros2::JointState&) { deliver_joint_state(converted_joint_state_, true); });
}

void DdsInputs::deliver_joint_state(const ipc::JointState& joint_state, bool answers_on_path) {
  inputs_.joint_state.publish({Eigen::Map<const robot::JointVector>(joint_state.position_rad),
                               joint_state.command_sequence_number, monotonic_ns(),
                               answers_on_path});
}

// The closed loop's measurements, checked: their stamps are the wall-clock times they describe,
// whose age the registration judges against its own clock (the reader's checks are of the bytes
// alone).
void DdsInputs::take_measurements() {
  if (tip_measurement_) {
    const auto accept = [](const ipc::TipMeasurement& tip, fem::FaultText& reason) {
      return ipc::accept_tip_measurement(tip, reason);
    };
    take_checked(*tip_measurement_, accept, [&](const ipc::TipMeasurement& tip) {
      inputs_.tip_measurement.publish(ipc::from_sample(tip));
    });
  }
  if (marker_measurement_) {
    const auto accept = [](const ipc::MarkerMeasurement& markers, fem::FaultText& reason) {
      return ipc::accept_marker_measurement(markers, reason);
    };
    take_checked(*marker_measurement_, accept, [&](const ipc::MarkerMeasurement& markers) {
      inputs_.marker_measurement.publish(ipc::from_sample(markers));
    });
  }
  if (ros2_) {
    take_ros2_measurements();
  }
}

// A tracker's standard messages, as the native measurements, then checked as those are.
void DdsInputs::take_ros2_measurements() {
  Ros2Readers& ros2 = *ros2_;
  if (ros2.tip_pose) {
    take_checked(
        *ros2.tip_pose,
        [&](const ipc::ros2::PoseStamped& sample, fem::FaultText& reason) {
          constexpr const char* kTopic = "tip_pose";
          return ipc::ros2::tip_measurement_from(sample, ros2.frames, kTopic,
                                                 ++ros2.tip_poses_taken, converted_tip_, reason) &&
                 ipc::accept_tip_measurement(converted_tip_, reason, kTopic);
        },
        [&](const ipc::ros2::PoseStamped&) {
          inputs_.tip_measurement.publish(ipc::from_sample(converted_tip_));
        });
  }
  if (ros2.gel_markers) {
    take_checked(
        *ros2.gel_markers,
        [&](const ipc::ros2::PoseArray& sample, fem::FaultText& reason) {
          constexpr const char* kTopic = "gel_markers";
          return ipc::ros2::marker_measurement_from(sample, ros2.frames, kTopic,
                                                    ++ros2.marker_poses_taken, converted_markers_,
                                                    reason) &&
                 ipc::accept_marker_measurement(converted_markers_, reason, kTopic);
        },
        [&](const ipc::ros2::PoseArray&) {
          inputs_.marker_measurement.publish(ipc::from_sample(converted_markers_));
        });
  }
}

// A path in the gel frame, as the native trajectory: its points checked here, the path the
// loader's to judge.
void DdsInputs::take_ros2_path() {
  Ros2Readers& ros2 = *ros2_;
  take_checked(
      *ros2.planned_path,
      [&](const ipc::ros2::Path& sample, fem::FaultText& reason) {
        const std::uint32_t number = Ros2Readers::kFirstPathNumber + ros2.paths_taken++;
        return ipc::ros2::trajectory_from(sample, ros2.frames, "planned_path", number,
                                          converted_path_, reason);
      },
      [&](const ipc::ros2::Path&) { loader_.submit(converted_path_); });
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
  int others = joint_command_writers_.others();
  std::string first = joint_command_writers_.first_other();
  if (ros2_command_writers_) {
    ros2_command_writers_->update();
    others += ros2_command_writers_->others();
    if (first.empty()) {
      first = ros2_command_writers_->first_other();
    }
  }
  if (others == others_seen_) {
    return;
  }
  OtherControllers& slot = inputs_.other_controllers.write_slot();
  slot.count = others;
  slot.first = first.c_str();
  inputs_.other_controllers.publish_written();
  if (others > 0) {
    spdlog::error("another controller commands this robot: {}", slot.first.c_str());
  } else {
    spdlog::info("no other controller of this robot on the domain any more");
  }
  others_seen_ = others;
}

}  // namespace needlesteer::daemon
