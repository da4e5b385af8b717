#include "tools/needlesteer/plant_node.hpp"

#include <algorithm>
#include <bit>
#include <cmath>

#include <spdlog/fmt/fmt.h>
#include <spdlog/spdlog.h>

#include "ipc/measurement_samples.hpp"
#include "ipc/stamp.hpp"
#include "ipc/state.hpp"

namespace needlesteer::tools {

namespace {

constexpr double kNanosecond_s = 1e-9;

// The controller steps (APPROACH, INSERTING): the cycles whose true errors count, as the
// controller's own statistics count its steps.
bool controller_stepping(std::uint8_t state) {
  return state == static_cast<std::uint8_t>(ipc::State::approach) ||
         state == static_cast<std::uint8_t>(ipc::State::inserting);
}

// Why a joint command is not followed ("" when it is): a driver refuses what its robot cannot do.
std::string command_error(const ipc::JointCommand& command, const robot::JointLimits& limits) {
  for (int i = 0; i < robot::kJointCount; ++i) {
    const double q = command.position_rad[i];
    if (!std::isfinite(q) || q < limits.lower_rad[i] || q > limits.upper_rad[i]) {
      return fmt::format("joint_command {} refused: joint {} = {} rad, allowed [{:.5f}, {:.5f}]",
                         command.sequence_number, i + 1, q, limits.lower_rad[i],
                         limits.upper_rad[i]);
    }
  }
  return "";
}

}  // namespace

PlantNode::PlantNode(const config::Scenario& scenario, const ipc::DdsSettings& settings)
    : plant_(scenario),
      scene_(offline::embed_scene(scenario, plant_.session().model())),
      limits_(scenario.robot.chain.limits()),
      participant_(settings),
      commands_(participant_),
      tip_errors_(participant_),
      joint_state_(participant_),
      tip_(participant_),
      markers_(participant_),
      period_s_(1.0 / scenario.run.rate_Hz),
      q_command_rad_(plant_.q_rad()) {}

void PlantNode::run(const volatile std::sig_atomic_t& stop) {
  const auto period_ns = static_cast<std::int64_t>(std::llround(period_s_ * 1e9));
  const std::int64_t start_ns = runtime::monotonic_ns();
  runtime::CycleClock clock(start_ns, period_ns);
  while (stop == 0) {
    runtime::sleep_until(clock.deadline_ns());
    // The plant's time (from its start) and the wall clock at one instant: the readings' stamps.
    const std::int64_t now_ns = runtime::monotonic_ns();
    cycle(static_cast<double>(now_ns - start_ns) * kNanosecond_s, ipc::wall_clock_s());
    clock.finish_cycle(runtime::monotonic_ns());
    counts_ = clock.counts();
  }
}

// The robot reaches each command one period after the controller sent it (its stamp), as the
// controller's model has it (a driver that interpolates the command over the period; a lag of
// plant.joint_lag_s on top): the simulation steps to the command for that time, ahead of now by
// up to a period, and the sensors report each time's state when its time comes. Without a new
// command the robot stands, and the simulation steps for now.
void PlantNode::cycle(double t_s, double wall_s) {
  take_inputs();
  const double t_reached_s = std::max(t_s, command_reached_wall_s_ - (wall_s - t_s));
  const runtime::CycleResult& result = plant_.follow(t_reached_s, q_command_rad_, c_);
  if (!result.ok() && faults_++ == 0) {
    first_fault_ = result.step.fault.c_str();
    spdlog::error("the plant's simulation step failed (its state kept): {}", first_fault_);
  }
  errors_.add(result.counted && controller_steps_, result.objective.e.norm());
  const fem::InsertionModel& model = plant_.session().model();
  hits_ |= offline::measure_obstacles(model, plant_.session().data(), scene_).hit_mask;
  publish(plant_.sense(t_s), t_s, wall_s);
}

void PlantNode::take_inputs() {
  commands_.take_each([&](const ipc::JointCommand& command) {
    if (const std::string error = command_error(command, limits_); !error.empty()) {
      refuse(error);
      return;
    }
    q_command_rad_ = Eigen::Map<const robot::JointVector>(command.position_rad);
    command_sequence_ = command.sequence_number;
    command_reached_wall_s_ = ipc::stamp_s(command.stamp) + period_s_;
    controller_steps_ = controller_stepping(command.state);
  });
  tip_errors_.take_each([&](const ipc::TipError& tip) {
    if (std::isfinite(tip.progress) && tip.progress >= 0.0 && tip.progress <= 1.0) {
      c_ = tip.progress;
    } else {
      refuse(fmt::format("tip_error {} refused: progress = {}, allowed [0, 1]", tip.sequence_number,
                         tip.progress));
    }
  });
}

// Each reading stamped with the wall-clock time it describes: the plant's time t_s is wall_s.
void PlantNode::publish(const plant::PlantReadings& readings, double t_s, double wall_s) {
  const auto wall_time_of = [&](double reading_t_s) { return wall_s - (t_s - reading_t_s); };
  ipc::JointState state{};
  state.stamp = ipc::to_stamp(wall_s);
  state.command_sequence_number = command_sequence_;
  Eigen::Map<robot::JointVector>(state.position_rad) = readings.q_rad;
  joint_state_.write(state);
  // A reading of a state already read is nothing new (the simulation's state of that time was
  // read last cycle: the latency fell between two of its steps): a tracker would not repeat it.
  if (readings.tip && readings.tip->t_s > last_tip_t_s_) {
    last_tip_t_s_ = readings.tip->t_s;
    fem::TipMeasurement tip = *readings.tip;
    tip.t_s = wall_time_of(tip.t_s);
    tip_.write(ipc::to_sample(tip, ++tip_sequence_));
  }
  if (readings.markers && readings.markers->t_s > last_markers_t_s_) {
    last_markers_t_s_ = readings.markers->t_s;
    fem::MarkerMeasurement markers = *readings.markers;
    markers.t_s = wall_time_of(markers.t_s);
    markers_.write(ipc::to_sample(markers, ++marker_sequence_));
  }
}

void PlantNode::refuse(const std::string& what) {
  ++refused_;
  if ((refused_ & (refused_ - 1)) == 0) {  // 1, 2, 4, ...: no log flood
    spdlog::warn("{} ({} inputs refused so far)", what, refused_);
  }
}

nlohmann::json PlantNode::summary() const {
  return {
      {"plant_scenario", plant_.session().scenario().source},
      {"plant_target_error_mean_mm", errors_.mean_m() * 1e3},
      {"plant_target_error_max_mm", errors_.max_m() * 1e3},
      {"plant_final_target_error_mm", errors_.final_m() * 1e3},
      {"plant_obstacle_hits", std::popcount(hits_)},
      {"cycles_counted", errors_.count()},
      {"steps", counts_.cycles},
      {"overruns", counts_.overruns},
      {"skipped_cycles", counts_.skipped},
      {"faults", faults_},
      {"first_fault", first_fault_.empty() ? nlohmann::json() : nlohmann::json(first_fault_)},
      {"refused_inputs", refused_},
  };
}

std::string PlantNode::describe() const {
  return fmt::format(
      "plant (true): target error mean {:.3f} mm, max {:.3f} mm, final {:.3f} mm ({} cycles "
      "counted); obstacle hits {}; {} steps ({} overruns, {} deadlines skipped), {} faults",
      errors_.mean_m() * 1e3, errors_.max_m() * 1e3, errors_.final_m() * 1e3, errors_.count(),
      std::popcount(hits_), counts_.cycles, counts_.overruns, counts_.skipped, faults_);
}

}  // namespace needlesteer::tools
