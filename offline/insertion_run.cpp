#include "offline/insertion_run.hpp"

#include <chrono>
#include <cmath>
#include <fstream>
#include <iostream>
#include <thread>

#include <spdlog/fmt/fmt.h>
#include <spdlog/spdlog.h>

#include "config/fem_adapter.hpp"
#include "config/knots.hpp"
#include "config/layers.hpp"
#include "config/path_report.hpp"
#include "config/scenario_geometry.hpp"
#include "config/straight_push.hpp"
#include "fem/inverse/inverse_step.hpp"
#include "fem/inverse/joint_scale.hpp"
#include "offline/insertion_trace.hpp"
#include "offline/json_pose.hpp"
#include "offline/plant_coupling.hpp"
#include "offline/scene.hpp"
#include "offline/vtk_writer.hpp"
#include "runtime/insertion_session.hpp"
#include "runtime/progress_limiter.hpp"
#include "runtime/thread_pools.hpp"

namespace needlesteer::offline {

namespace {

Tracking measure(const runtime::InsertionSession& session, const Scene& scene,
                 const runtime::CycleResult& result, double c) {
  const fem::InsertionData& data = session.data();
  Tracking k;
  k.c = c;
  k.p_WTarget = result.p_WTarget;
  k.target_error_m = result.objective.e.norm();
  k.theta1_rad = result.objective.theta1_rad;
  k.theta2_rad = result.objective.theta2_rad;
  k.w2 = result.objective.w2;
  k.wp = result.objective.wp;
  k.path_error_m = session.path().distance(data.needle.tip(), data.x_gel);
  const std::vector<Eigen::Vector3d> vertices = session.path().vertices(data.x_gel);
  for (std::size_t i = 0; i < vertices.size(); ++i) {
    k.path_max_displacement_m =
        std::max(k.path_max_displacement_m, (vertices[i] - scene.path_rest_W[i]).norm());
  }
  const ObstacleClearance obstacles = measure_obstacles(session.model(), data, scene);
  k.obstacle_clearance_m = obstacles.clearance_m;
  k.obstacles_hit_mask = obstacles.hit_mask;
  k.constraint_solves = result.constraint_solves;
  k.wrist_singularity_rad =
      fem::wrist_singularity_angle(session.model().chain.forward_kinematics(result.q_rad));
  return k;
}

void write_frame(const std::filesystem::path& dir, int step, const fem::InsertionModel& model,
                 const fem::InsertionData& data, const fem::NeedleState& needle_rest) {
  const std::string stem = fmt::format("{:05d}", step);
  write_gel_vtu(dir / ("gel_" + stem + ".vtu"), model.gel.mesh, data.x_gel,
                data.x_gel - model.gel_rest_W);
  write_needle_vtu(dir / ("needle_" + stem + ".vtu"), data.needle, needle_rest);
}

// The deformed scene at the end, for the plot script: needle, path, obstacles, and the gel's
// boundary nodes near the path's plane.
nlohmann::json scene_json(const runtime::InsertionSession& session, const Scene& scene) {
  const fem::InsertionModel& model = session.model();
  const fem::InsertionData& data = session.data();
  nlohmann::json needle = nlohmann::json::array();
  for (const fem::BeamNodeState& node : data.needle.nodes) {
    needle.push_back(to_json(node.x));
  }
  nlohmann::json path_rest = nlohmann::json::array();
  for (const Eigen::Vector3d& p : scene.path_rest_W) {
    path_rest.push_back(to_json(p));
  }
  nlohmann::json path = nlohmann::json::array();
  for (const Eigen::Vector3d& p : session.path().vertices(data.x_gel)) {
    path.push_back(to_json(p));
  }
  nlohmann::json obstacles = nlohmann::json::array();
  for (const EmbeddedObstacle& o : scene.obstacles) {
    obstacles.push_back(
        {{"center_m", to_json(fem::anchor_position(model.gel.mesh, data.x_gel, o.center))},
         {"radius_m", o.radius_m}});
  }
  nlohmann::json surface_rest = nlohmann::json::array();
  nlohmann::json surface = nlohmann::json::array();
  for (const fem::NodeIndex n : model.surface.nodes) {
    surface_rest.push_back(to_json(model.gel_rest_W.col(n)));
    surface.push_back(to_json(data.x_gel.col(n)));
  }
  return {{"frame", "world"},        {"needle_m", needle},     {"path_rest_m", path_rest},
          {"path_m", path},          {"obstacles", obstacles}, {"gel_surface_rest_m", surface_rest},
          {"gel_surface_m", surface}};
}

void print_progress(int k, int steps, const StepRecord& record) {
  const int width = 30;
  const int filled = width * k / steps;
  std::cerr << fmt::format(
                   "\r[{}{}] {:3d}% step {}/{}  c {:.2f}  depth {:5.1f} mm  error {:.3f} mm",
                   std::string(static_cast<std::size_t>(filled), '#'),
                   std::string(static_cast<std::size_t>(width - filled), ' '), 100 * k / steps, k,
                   steps, record.tracking.c, record.report.inserted_length_m * 1e3,
                   record.tracking.target_error_m * 1e3)
            << (k == steps ? "\n" : "") << std::flush;
}

// Paced runs (rate > 0) cycle at the control rate, as the daemon does: a free-running compliance
// worker then ages as it does there.
class Pacer {
 public:
  explicit Pacer(double rate_Hz) : rate_Hz_(rate_Hz), start_(std::chrono::steady_clock::now()) {}
  void wait(int cycle) const {
    if (rate_Hz_ > 0.0) {
      std::this_thread::sleep_until(start_ + std::chrono::duration_cast<std::chrono::nanoseconds>(
                                                 std::chrono::duration<double>(cycle / rate_Hz_)));
    }
  }

 private:
  double rate_Hz_;
  std::chrono::steady_clock::time_point start_;
};

// A run held this many cycles per step of its length is a fault (a worker that never catches up).
constexpr int kMaxCyclesPerStep = 100;

int step_count(const RunRequest& request, const robot::JointTrajectory* joints) {
  const double duration_s =
      request.controller == runtime::Controller::replay
          ? joints->duration_s()
          : config::setpoint_end_s(request.scenario.run) + runtime::InsertionSession::kSettle_s;
  return static_cast<int>(std::ceil(duration_s * request.scenario.run.rate_Hz - 1e-9));
}

// The session of one run and what the run measures beside it.
struct Run {
  const RunRequest& request;
  runtime::InsertionSession session;
  std::optional<robot::JointTrajectory> push;  ///< from the session's start pose
  const robot::JointTrajectory* joints = nullptr;
  fem::NeedleState needle_rest;
  Scene scene;
  std::optional<PlantCoupling> plant;

  explicit Run(const RunRequest& r)
      : request(r),
        session(r.scenario, r.controller, nullptr, r.seam),
        push(r.controller == runtime::Controller::replay && !r.joints
                 ? std::optional<robot::JointTrajectory>(
                       config::straight_push(r.scenario, session.start()))
                 : std::nullopt),
        joints(r.joints ? &*r.joints : (push ? &*push : nullptr)),
        needle_rest(session.data().needle),
        scene(embed_scene(r.scenario, session.model())) {
    if (r.plant) {
      plant.emplace(*r.plant, session);
    }
  }

  // The setpoint is the scenario's schedule at the run's time, as a client would publish it; the c
  // the step follows is the progress limiter's, as in needlesteerd: the setpoint's changes limited
  // to run.max_progress_rate_per_s and scaled by the session's progress factor.
  runtime::ProgressLimiter progress{request.scenario.run};
  // The cycles' worth of progress made: one a cycle, less while the compliance worker is behind
  // (the progress factor). The run's length, and a replay's clock: its motion waits with the
  // worker as c does.
  double progressed = 0.0;
  // The schedule's last setpoint, and the cycles in a row c has been there: c lags the schedule
  // where the setpoint changes faster than the limiter lets it, or the controller's pace slows it.
  const double last_setpoint =
      config::setpoint_at(request.scenario.run, config::setpoint_end_s(request.scenario.run));
  const int settle_cycles = static_cast<int>(
      std::ceil(runtime::InsertionSession::kSettle_s * request.scenario.run.rate_Hz - 1e-9));
  int cycles_at_last_setpoint = 0;

  // After `cycles`: the run ends after its cycles' worth of progress (steps) and, when it follows
  // a path, once c has been at the schedule's end for the settling time (a replay's motion has its
  // own length); a run cut to max_steps ends after that many cycles.
  [[nodiscard]] bool finished(int cycles, int steps) const {
    if (request.max_steps > 0 && cycles >= request.max_steps) {
      return true;
    }
    return progressed >= steps - 1e-9 && (request.controller == runtime::Controller::replay ||
                                          cycles_at_last_setpoint >= settle_cycles);
  }

  // One control step and its measurement; false (with the fault) when the step failed.
  bool advance(int k, StepRecord& record, std::string& fault) {
    record.step = k;
    record.t_s = k / request.scenario.run.rate_Hz;
    const double factor = session.progress_factor();
    progressed += factor;
    const double progress_t_s = progressed / request.scenario.run.rate_Hz;
    const double c =
        progress.follow(config::setpoint_at(request.scenario.run, record.t_s), record.t_s, factor);
    cycles_at_last_setpoint = c >= last_setpoint - 1e-12 ? cycles_at_last_setpoint + 1 : 0;
    if (plant) {
      plant->feed(record.t_s, session);
    }
    const runtime::CycleResult result =
        session.cycle(c, joints != nullptr ? joints->at(progress_t_s) : robot::JointVector::Zero());
    record.held = result.hold_reason != nullptr;
    record.waiting_for_worker = result.waiting_for_worker;
    record.linearization = result.linearization;
    record.report = result.step;
    if (!result.ok()) {
      fault = fmt::format("step {} (t = {:.3f} s): {}", k, record.t_s, result.step.fault.c_str());
      return false;
    }
    record.q_rad = result.q_rad;
    record.counted = result.counted;
    record.tracking = measure(session, scene, result, c);
    if (plant) {
      record.plant = plant->follow(record.t_s, result.q_rad, c);
    }
    return true;
  }
};

void complete_summary(const RunRequest& request, const Run& run, RunResult& result) {
  nlohmann::json& s = result.summary;
  const runtime::ErrorStatistics& errors = run.session.report();
  s["target_error_mean_mm"] = errors.mean_m() * 1e3;
  s["target_error_max_mm"] = errors.max_m() * 1e3;
  s["completed"] = result.fault.empty();
  s["reached_target"] = result.fault.empty() && s["final_target_error_mm"].get<double>() <= 1.0;
  s["scenario"] = request.scenario.source;
  s["controller"] = runtime::controller_name(request.controller);
  s["mode"] = request.scenario.compliance.mode == config::ComplianceMode::sync ? "sync" : "async";
  s["refresh_every_steps"] = request.scenario.compliance.refresh_every_steps;
  s["nodes"] = run.session.mesh().node_count();
  s["tets"] = run.session.mesh().tet_count();
  s["puncture_force_N"] = request.scenario.interaction.puncture_force_N;
  const config::PathReport path = config::path_report(request.scenario);
  s["path_max_curvature_per_m"] = path.shape.max_curvature_per_m;
  s["path_turning_deg"] = path.shape.turning_rad * 180.0 / M_PI;
  s["needle_yield_curvature_per_m"] = path.needle_yield_curvature_per_m;
  s["fault"] = result.fault.empty() ? nlohmann::json() : nlohmann::json(result.fault);
  if (run.plant) {
    run.plant->summarize(s, run.session);
  }
}

}  // namespace

RunResult run_insertion(const RunRequest& request) {
  // The factorisations' BLAS as wide as compliance.worker_threads says, in sync mode too, where
  // the step factorises on this thread (wider pools spin: runtime/thread_pools.hpp).
  const runtime::BlasThreadLimit blas(
      runtime::worker_pool_threads(request.scenario.compliance.worker_threads));
  Run run(request);
  std::filesystem::create_directories(request.out_dir);
  if (request.vtk) {
    std::filesystem::create_directories(request.out_dir / "vtk");
  }
  TraceWriter trace(request.out_dir / "trace.csv");
  ConstraintTraceWriter constraints(request.out_dir / "constraints.csv");
  RunStatistics statistics;
  const int whole = step_count(request, run.joints);
  const int steps = request.max_steps > 0 ? std::min(whole, request.max_steps) : whole;
  spdlog::info("{} controller, {} nodes, {} tets; {} steps",
               runtime::controller_name(request.controller), run.session.mesh().node_count(),
               run.session.mesh().tet_count(), steps);
  RunResult result;
  Pacer pacer(request.paced ? request.scenario.run.rate_Hz : 0.0);
  for (int k = 1; !run.finished(k - 1, steps); ++k) {
    if (k > kMaxCyclesPerStep * steps) {
      result.fault = fmt::format("the compliance worker held the run for {} cycles", k - steps);
      break;
    }
    StepRecord record;
    if (!run.advance(k, record, result.fault)) {
      break;
    }
    trace.write(record);
    if (request.on_step) {
      request.on_step(record);
    }
    constraints.write(k, run.session.data());
    statistics.add(record);
    if (request.vtk && (k % request.vtk_every == 0 || k == steps)) {
      write_frame(request.out_dir / "vtk", k, run.session.model(), run.session.data(),
                  run.needle_rest);
    }
    if (request.progress) {
      print_progress(std::min(static_cast<int>(run.progressed), steps), steps, record);
    }
    pacer.wait(k);
  }
  result.summary = statistics.to_json();
  complete_summary(request, run, result);
  std::ofstream(request.out_dir / "summary.json") << result.summary.dump(2) << '\n';
  std::ofstream(request.out_dir / "scene.json")
      << scene_json(run.session, run.scene).dump() << '\n';
  return result;
}

}  // namespace needlesteer::offline
