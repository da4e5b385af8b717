// A ros2_control robot cell played by eProsima Fast DDS (ROS 2's default middleware) from the
// standard messages' upstream IDL (idl/ros2/, types by fastddsgen): what needlesteerd meets in a
// ROS 2 cell, with none of the project's own DDS code. Loopback only.
//
//   ros2_cell DOMAIN forward_position|joint_trajectory|native Q1,...,Q6
//
// It plays, at ros2_control's 100 Hz update rate, until SIGTERM or SIGINT:
// - a joint_state_broadcaster: sensor_msgs/JointState on rt/joint_states, its own joints' order
//   and a seventh joint (a gripper) the daemon must ignore;
// - the robot (starting at Q, rad) behind a forward_position_controller (each Float64MultiArray
//   on rt/forward_position_controller/commands reached a control period, 25 ms, after it came) or
//   a joint_trajectory_controller (each JointTrajectory on
//   rt/joint_trajectory_controller/joint_trajectory followed from where the robot is, linearly, to
//   its point at the point's time from start);
// - a tip tracker: geometry_msgs/PoseStamped on rt/needlesteer/tip_pose, frame "world", one a
//   control cycle: the tip where that cycle's tip_error says the model has it, plus 0.3 mm RMS of
//   noise drawn for the cycle, the pose's z axis along the tip's motion.
// "native" plays the same robot and tracker on needlesteer's own topics (joint_command in,
// joint_state and tip_measurement out): the same insertion without the standard interfaces.
// On the signal it prints a JSON summary: the commands received and the intervals between their
// source stamps, and whether each of the daemon's native joint commands
// (rt/needlesteer/joint_command) came on the standard topic too.
#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdint>
#include <deque>
#include <iostream>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "fastdds_participant.hpp"
#include "geometry_msgs/msg/PoseStamped_PubSubTypes.h"
#include "needlesteer_msgsPubSubTypes.h"
#include "runtime/percentiles.hpp"
#include "sensor_msgs/msg/JointState_PubSubTypes.h"
#include "std_msgs/msg/Float64MultiArray_PubSubTypes.h"
#include "trajectory_msgs/msg/JointTrajectory_PubSubTypes.h"

namespace fdds = eprosima::fastdds::dds;
using fastdds_test::take_each;
using fastdds_test::TopicQos;
using Clock = std::chrono::steady_clock;
using Joints = std::array<double, 6>;
using namespace std::chrono_literals;

namespace {

constexpr auto kUpdatePeriod = 10ms;    // the controller manager's 100 Hz
constexpr auto kCommandLatency = 25ms;  // a forward command is reached a control period later
constexpr double kTipNoiseRms_m = 0.3e-3;
// The broadcaster's order: not the robot's, and a joint that is not the arm's.
const std::vector<std::string> kBroadcastNames{"joint_3", "gripper_joint", "joint_1", "joint_6",
                                               "joint_2", "joint_5",       "joint_4"};
constexpr std::array<int, 7> kBroadcastJoint{2, -1, 0, 5, 1, 4, 3};  // index in Q; -1: gripper

// rclcpp's defaults where the cell's nodes use them: a joint_state_broadcaster's publisher and a
// controller's subscription (reliable, volatile, keep last 10), a tracker's sensor data (best
// effort, keep last 5); needlesteer's own topics as the daemon has them.
constexpr TopicQos kRclcppDefault{true, false, 10};
constexpr TopicQos kSensorData{false, false, 5};
constexpr TopicQos kNeedlesteerStream{true, false, 64};

std::atomic<bool> stopping{false};

builtin_interfaces::msg::dds_::Time_ wall_stamp() {
  const auto since_epoch = std::chrono::system_clock::now().time_since_epoch();
  const auto ns = std::chrono::duration_cast<std::chrono::nanoseconds>(since_epoch).count();
  builtin_interfaces::msg::dds_::Time_ stamp;
  stamp.sec_(static_cast<std::int32_t>(ns / 1'000'000'000));
  stamp.nanosec_(static_cast<std::uint32_t>(ns % 1'000'000'000));
  return stamp;
}

Joints joints_of(const std::vector<double>& values) {
  Joints q{};
  for (std::size_t i = 0; i < q.size() && i < values.size(); ++i) {
    q[i] = values[i];
  }
  return q;
}

// The robot behind its controller: where it is at each update.
class Robot {
 public:
  Robot(bool trajectory_controller, const Joints& start)
      : trajectory_controller_(trajectory_controller), q_(start) {}

  void forward_command(const Joints& q, Clock::time_point now, std::uint32_t sequence_number = 0) {
    pending_.push_back({now + kCommandLatency, {q, sequence_number}});
  }
  /// The native command it stands at (0: none yet, or not a native one).
  [[nodiscard]] std::uint32_t reached_sequence_number() const { return reached_; }
  void trajectory(const Joints& goal, Clock::duration time_from_start, Clock::time_point now) {
    from_ = q_;
    goal_ = goal;
    begin_ = now;
    duration_ = time_from_start;
    following_ = true;
  }
  const Joints& update(Clock::time_point now) {
    if (trajectory_controller_) {
      follow_trajectory(now);
    } else {
      while (!pending_.empty() && pending_.front().first <= now) {
        q_ = pending_.front().second.first;
        reached_ = pending_.front().second.second;
        pending_.pop_front();
      }
    }
    return q_;
  }

 private:
  void follow_trajectory(Clock::time_point now) {
    if (!following_) {
      return;
    }
    const double s = duration_.count() <= 0
                         ? 1.0
                         : std::min(1.0, std::chrono::duration<double>(now - begin_).count() /
                                             std::chrono::duration<double>(duration_).count());
    for (std::size_t i = 0; i < q_.size(); ++i) {
      q_[i] = from_[i] + s * (goal_[i] - from_[i]);
    }
    following_ = s < 1.0;
  }

  bool trajectory_controller_;
  Joints q_;
  std::deque<std::pair<Clock::time_point, std::pair<Joints, std::uint32_t>>> pending_;
  std::uint32_t reached_ = 0;
  Joints from_{};
  Joints goal_{};
  Clock::time_point begin_;
  Clock::duration duration_{};
  bool following_ = false;
};

enum class Mode { forward_position, joint_trajectory, native };

// What the cell received, for the summary.
struct Received {
  std::vector<double> command_stamps_s;  // the writer's source stamps
  std::map<Joints, int> commands;        // each standard command's positions, counted
  std::map<std::uint32_t, Joints> native_commands;
  std::vector<std::string> problems;  // a command the cell could not take as it is
};

double seconds_of(const eprosima::fastrtps::rtps::Time_t& time) {
  return time.seconds() + 1e-9 * time.nanosec();
}

class Cell {
 public:
  Cell(int domain, Mode mode, const Joints& start)
      : participant_(domain, fastdds_test::loopback_qos()),
        mode_(mode),
        robot_(mode == Mode::joint_trajectory, start),
        native_commands_(participant_.reader<needlesteer_msgs::msg::dds_::JointCommand_PubSubType>(
            "rt/needlesteer/joint_command", kNeedlesteerStream)),
        tip_errors_(participant_.reader<needlesteer_msgs::msg::dds_::TipError_PubSubType>(
            "rt/needlesteer/tip_error", kNeedlesteerStream)) {
    switch (mode) {
      case Mode::forward_position:
        commands_ = participant_.reader<std_msgs::msg::dds_::Float64MultiArray_PubSubType>(
            "rt/forward_position_controller/commands", kRclcppDefault);
        break;
      case Mode::joint_trajectory:
        commands_ = participant_.reader<trajectory_msgs::msg::dds_::JointTrajectory_PubSubType>(
            "rt/joint_trajectory_controller/joint_trajectory", kRclcppDefault);
        break;
      case Mode::native:
        break;
    }
    if (mode == Mode::native) {
      joint_states_ = participant_.writer<needlesteer_msgs::msg::dds_::JointState_PubSubType>(
          "rt/needlesteer/joint_state", kSensorData);
      tip_poses_ = participant_.writer<needlesteer_msgs::msg::dds_::TipMeasurement_PubSubType>(
          "rt/needlesteer/tip_measurement", kSensorData);
    } else {
      joint_states_ = participant_.writer<sensor_msgs::msg::dds_::JointState_PubSubType>(
          "rt/joint_states", kRclcppDefault);
      tip_poses_ = participant_.writer<geometry_msgs::msg::dds_::PoseStamped_PubSubType>(
          "rt/needlesteer/tip_pose", kSensorData);
    }
  }

  void run() {
    auto next_update = Clock::now();
    while (!stopping.load()) {
      const auto now = Clock::now();
      take_commands(now);
      publish_joint_state(robot_.update(now));
      announce_anchored();
      next_update += kUpdatePeriod;
      std::this_thread::sleep_until(next_update);
    }
    take_commands(Clock::now());
  }

  [[nodiscard]] nlohmann::json summary() {
    int matched = 0;
    for (const auto& [sequence_number, q] : received_.native_commands) {
      matched += received_.commands.contains(q) ? 1 : 0;
    }
    std::vector<double> intervals;
    for (std::size_t k = 1; k < received_.command_stamps_s.size(); ++k) {
      intervals.push_back(received_.command_stamps_s[k] - received_.command_stamps_s[k - 1]);
    }
    return {{"commands_received", received_.command_stamps_s.size()},
            {"native_commands", received_.native_commands.size()},
            {"native_commands_on_the_standard_topic", matched},
            {"median_interval_s", needlesteer::runtime::quantile(intervals, 0.5)},
            {"max_interval_s",
             intervals.empty() ? 0.0 : *std::max_element(intervals.begin(), intervals.end())},
            {"joint_states_sent", joint_states_sent_},
            {"tip_poses_sent", tip_poses_sent_},
            {"final_q_rad", robot_.update(Clock::now())},
            {"problems", received_.problems}};
  }

 private:
  void take_commands(Clock::time_point now) {
    if (mode_ == Mode::joint_trajectory) {
      take_each<trajectory_msgs::msg::dds_::JointTrajectory_>(
          commands_, [&](const trajectory_msgs::msg::dds_::JointTrajectory_& trajectory,
                         const fdds::SampleInfo& info) { take_trajectory(trajectory, info, now); });
    } else if (mode_ == Mode::forward_position) {
      take_each<std_msgs::msg::dds_::Float64MultiArray_>(
          commands_, [&](const std_msgs::msg::dds_::Float64MultiArray_& command,
                         const fdds::SampleInfo& info) {
            if (command.data_().size() != 6) {
              received_.problems.emplace_back("a command of " +
                                              std::to_string(command.data_().size()) + " values");
              return;
            }
            record(joints_of(command.data_()), info);
            robot_.forward_command(joints_of(command.data_()), now);
          });
    }
    take_each<needlesteer_msgs::msg::dds_::JointCommand_>(
        native_commands_, [&](const needlesteer_msgs::msg::dds_::JointCommand_& command,
                              const fdds::SampleInfo& info) {
          Joints q{};
          std::copy(command.position_rad().begin(), command.position_rad().end(), q.begin());
          received_.native_commands[command.sequence_number()] = q;
          if (mode_ == Mode::native) {
            record(q, info);
            robot_.forward_command(q, now, command.sequence_number());
          }
        });
    take_each<needlesteer_msgs::msg::dds_::TipError_>(
        tip_errors_, [&](const needlesteer_msgs::msg::dds_::TipError_& tip) {
          track(tip);
          publish_tip(tip.sequence_number());
        });
  }

  // Once: the controller holds the robot where it stands (its command is the robot's pose),
  // so that a START now steps from there.
  void announce_anchored() {
    if (anchored_ || received_.commands.empty()) {
      return;
    }
    const Joints& q = robot_.update(Clock::now());
    const Joints& command = last_command_;
    double largest_rad = 0.0;
    for (std::size_t i = 0; i < q.size(); ++i) {
      largest_rad = std::max(largest_rad, std::abs(q[i] - command[i]));
    }
    if (largest_rad < 1e-6) {
      anchored_ = true;
      std::cout << "ros2_cell: the controller holds the robot where it stands" << std::endl;
    }
  }

  // The tracked tip: where the model has it; its axis where it goes.
  void track(const needlesteer_msgs::msg::dds_::TipError_& tip) {
    const std::array<double, 3>& p = tip.tip_w_m();
    if (tip_poses_sent_ > 0) {
      const std::array<double, 3> d{p[0] - tip_[0], p[1] - tip_[1], p[2] - tip_[2]};
      const double length = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
      if (length > 1e-6) {
        axis_ = {d[0] / length, d[1] / length, d[2] / length};
      }
    }
    tip_ = p;
  }

  void take_trajectory(const trajectory_msgs::msg::dds_::JointTrajectory_& trajectory,
                       const fdds::SampleInfo& info, Clock::time_point now) {
    if (trajectory.points_().size() != 1 || trajectory.joint_names_().size() != 6 ||
        trajectory.points_()[0].positions_().size() != 6) {
      received_.problems.emplace_back("a trajectory not of one point of six joints");
      return;
    }
    // The controller orders the joints by name, as its `joints` parameter does.
    Joints goal{};
    const auto& point = trajectory.points_()[0];
    for (std::size_t k = 0; k < 6; ++k) {
      const std::string& name = trajectory.joint_names_()[k];
      if (name.size() != 7 || name.rfind("joint_", 0) != 0 || name[6] < '1' || name[6] > '6') {
        received_.problems.emplace_back("a trajectory for joint '" + name + "'");
        return;
      }
      goal[static_cast<std::size_t>(name[6] - '1')] = point.positions_()[k];
    }
    record(goal, info);
    const auto& from_start = point.time_from_start_();
    robot_.trajectory(
        goal,
        std::chrono::seconds(from_start.sec_()) + std::chrono::nanoseconds(from_start.nanosec_()),
        now);
  }

  void record(const Joints& q, const fdds::SampleInfo& info) {
    received_.command_stamps_s.push_back(seconds_of(info.source_timestamp));
    ++received_.commands[q];
    last_command_ = q;
  }

  void publish_joint_state(const Joints& q) {
    if (mode_ == Mode::native) {
      needlesteer_msgs::msg::dds_::JointState_ state;
      state.stamp(wall_stamp());
      state.command_sequence_number(robot_.reached_sequence_number());
      std::copy(q.begin(), q.end(), state.position_rad().begin());
      joint_states_->write(&state);
    } else {
      sensor_msgs::msg::dds_::JointState_ state;
      state.header_().stamp_(wall_stamp());
      state.name_(kBroadcastNames);
      for (const int joint : kBroadcastJoint) {
        state.position_().push_back(joint < 0 ? 0.02 : q[static_cast<std::size_t>(joint)]);
        state.velocity_().push_back(0.0);
      }
      joint_states_->write(&state);
    }
    ++joint_states_sent_;
  }

  // One reading a control cycle, its noise drawn for that cycle (the same in every run).
  void publish_tip(std::uint32_t cycle) {
    std::mt19937_64 random(cycle);
    std::normal_distribution<double> noise(0.0, kTipNoiseRms_m / std::sqrt(3.0));
    const std::array<double, 3> p{tip_[0] + noise(random), tip_[1] + noise(random),
                                  tip_[2] + noise(random)};
    if (mode_ == Mode::native) {
      needlesteer_msgs::msg::dds_::TipMeasurement_ tip;
      tip.stamp(wall_stamp());
      tip.sequence_number(static_cast<std::uint32_t>(tip_poses_sent_ + 1));
      tip.position_w_m(p);
      tip.direction_w(axis_);
      tip_poses_->write(&tip);
    } else {
      geometry_msgs::msg::dds_::PoseStamped_ pose;
      pose.header_().stamp_(wall_stamp());
      pose.header_().frame_id_("world");
      pose.pose_().position_().x_(p[0]);
      pose.pose_().position_().y_(p[1]);
      pose.pose_().position_().z_(p[2]);
      pose.pose_().orientation_(z_onto(axis_));
      tip_poses_->write(&pose);
    }
    ++tip_poses_sent_;
  }

  // The rotation that turns z onto the unit vector `axis`: about z x axis, by their angle.
  static geometry_msgs::msg::dds_::Quaternion_ z_onto(const std::array<double, 3>& axis) {
    geometry_msgs::msg::dds_::Quaternion_ q;
    const double w = std::sqrt(std::max(0.0, (1.0 + axis[2]) / 2.0));
    if (w <= 1e-9) {  // -z: half a turn about x
      q.x_(1.0);
      q.w_(0.0);
      return q;
    }
    q.x_(-axis[1] / (2.0 * w));
    q.y_(axis[0] / (2.0 * w));
    q.z_(0.0);
    q.w_(w);
    return q;
  }

  fastdds_test::Participant participant_;
  Mode mode_;
  Robot robot_;
  fdds::DataReader* native_commands_;
  fdds::DataReader* tip_errors_;
  fdds::DataReader* commands_ = nullptr;
  fdds::DataWriter* joint_states_ = nullptr;
  fdds::DataWriter* tip_poses_ = nullptr;
  Received received_;
  std::array<double, 3> tip_{};
  std::array<double, 3> axis_{0.0, 0.0, -1.0};
  Joints last_command_{};
  bool anchored_ = false;
  int joint_states_sent_ = 0;
  int tip_poses_sent_ = 0;
};

Joints parse_joints(const std::string& text) {
  Joints q{};
  std::istringstream in(text);
  char comma = 0;
  for (std::size_t i = 0; i < q.size(); ++i) {
    if (!(in >> q[i]) || (i + 1 < q.size() && !(in >> comma))) {
      throw std::invalid_argument("Q: six numbers separated by commas, not '" + text + "'");
    }
  }
  return q;
}

}  // namespace

int main(int argc, char** argv) {
  const std::vector<std::string> arguments(argv + 1, argv + argc);
  const std::map<std::string, Mode> modes{{"forward_position", Mode::forward_position},
                                          {"joint_trajectory", Mode::joint_trajectory},
                                          {"native", Mode::native}};
  if (arguments.size() != 3 || !modes.contains(arguments[1])) {
    std::cerr << "usage: ros2_cell DOMAIN forward_position|joint_trajectory|native Q1,...,Q6\n";
    return 2;
  }
  try {
    std::signal(SIGTERM, [](int) { stopping = true; });
    std::signal(SIGINT, [](int) { stopping = true; });
    Cell cell(std::stoi(arguments[0]), modes.at(arguments[1]), parse_joints(arguments[2]));
    std::cout << "ros2_cell ready: waiting for the controller to hold the robot" << std::endl;
    cell.run();
    std::cout << cell.summary().dump(1) << '\n';
  } catch (const std::exception& error) {
    std::cerr << "ros2_cell: " << error.what() << '\n';
    return 2;
  }
  return 0;
}
