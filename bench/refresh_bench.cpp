// The compliance worker's refresh two ways, on the states of a real insertion (the default
// scenario's straight push, sync steps): refactorising the gel's tangent, as the worker does,
// against the conjugate gradient preconditioned with the factor of an older state (so as to
// refactorise only where it pays), for the linearisation's columns G_p = K^-1 B_p^T.
// The older states are those with 5, 20 and 40 mm of the needle in the gel; the newer ones 1, 8
// and 16 steps later (the tip 0.1 to 2 mm further: compliance.hold_distance_m keeps it within
// 2 mm). Both sides after the assembly of K_v, which both need.
// Run: OPENBLAS_NUM_THREADS=1 build/bench/refresh_bench [nodes ...]
//      (Release build; 600, 1800 and 5000 when none; the worker's BLAS is one thread here)
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "bench/timing.hpp"
#include "config/fem_adapter.hpp"
#include "config/scenario_loader.hpp"
#include "config/start_pose.hpp"
#include "config/straight_push.hpp"
#include "fem/sim/gel_linearization.hpp"
#include "fem/sim/insertion_step.hpp"
#include "fem/solve/conjugate_gradient.hpp"

namespace {

using namespace needlesteer;
using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

struct Insertion {
  config::Scenario scenario;
  fem::InsertionModel model;
  fem::InsertionData data;
  robot::JointTrajectory push;
  int k = 0;

  explicit Insertion(int nodes)
      : scenario(
            config::load_scenario(std::nullopt, {"gel.target_nodes=" + std::to_string(nodes)})),
        model(config::make_insertion_model(scenario, config::require_reachable_start(scenario),
                                           config::make_gel_mesh(scenario.gel, ""))),
        data(model),
        push(config::straight_push(scenario, config::require_reachable_start(scenario))) {}

  fem::StepReport step() {
    ++k;
    fem::StepReport report = fem::step(model, data, push.at(k / scenario.run.rate_Hz));
    if (!report.ok) {
      std::fprintf(stderr, "step %d failed: %s\n", k, report.fault.c_str());
      std::exit(1);
    }
    return report;
  }
};

struct PcgCost {
  double ms = 0.0;
  int iterations = 0;      ///< the slowest column's
  double error_max = 0.0;  ///< largest |x - G_p| / |G_p| over the columns
};

// The columns of `reference` (the newer state's, by its own factorisation) solved again as the
// worker does on an older factor: the conjugate gradient on K_new preconditioned with it, every
// column at once, from zero.
PcgCost pcg_columns(const fem::GelTangent& newer, fem::SparseCholesky& older_factor,
                    const Eigen::MatrixXd& reference, double tolerance) {
  fem::CholeskyPreconditioner preconditioner(older_factor);
  fem::CgWorkspace workspace;
  const Eigen::MatrixXd B = newer.K.selfadjointView<Eigen::Lower>() * reference;
  Eigen::MatrixXd X = Eigen::MatrixXd::Zero(B.rows(), B.cols());
  const auto start = Clock::now();
  const fem::CgResult result =
      fem::conjugate_gradient(newer.K, B, X, preconditioner, tolerance, 50, workspace);
  PcgCost cost{.ms = ms_since(start), .iterations = result.iterations};
  for (Eigen::Index j = 0; j < reference.cols(); ++j) {
    cost.error_max =
        std::max(cost.error_max, (X.col(j) - reference.col(j)).norm() / reference.col(j).norm());
  }
  return cost;
}

// The factorisation of K_v at the insertion's current state.
void factorise_here(const Insertion& insertion, fem::GelTangent& tangent) {
  Eigen::VectorXd dx_free;
  fem::FaultText fault;
  if (!tangent.linearize(insertion.model.gel, insertion.data.x_gel,
                         insertion.model.options.gel_tangent, dx_free, fault)) {
    std::fprintf(stderr, "%s\n", fault.c_str());
    std::exit(1);
  }
}

// Rows for an older factor at each depth, the newer states 1, 8 and 16 steps later.
void rows(int nodes) {
  Insertion insertion(nodes);
  const fem::InsertionModel& model = insertion.model;
  fem::GelLinearizer linearizer(model);
  fem::LinearizationRequest request(model);
  fem::GelLinearization newest;
  fem::GelTangent older(model.gel);
  fem::GelTangent newer(model.gel);
  for (const double depth_m : {0.005, 0.02, 0.04}) {
    while (insertion.step().inserted_length_m < depth_m) {
    }
    factorise_here(insertion, older);
    const Eigen::Vector3d p_tip_older = insertion.data.needle.tip();
    const int k_older = insertion.k;
    for (const int ahead : {1, 8, 16}) {
      while (insertion.k < k_older + ahead) {
        insertion.step();
      }
      fem::fill_request(model, insertion.data, 0.0, request);
      linearizer.compute(model, request, newest);  // the columns, by a factorisation
      // The worker's way (after the assembly both need): factorise, solve the columns.
      const auto start = Clock::now();
      factorise_here(insertion, newer);
      const double factor_ms = ms_since(start);
      const Eigen::MatrixXd rhs = newer.K.selfadjointView<Eigen::Lower>() * newest.columns;
      Eigen::MatrixXd solved;
      const auto solve_start = Clock::now();
      newer.factor.solve(rhs, solved);
      const double refactor_ms = factor_ms + ms_since(solve_start);
      const PcgCost pcg = pcg_columns(newer, older.factor, newest.columns, 1e-10);
      std::printf("| %d | %.0f | %d | %.1f | %ld | %.0f | %d | %.0f | %.1e |\n",
                  model.gel.mesh.node_count(), 1e3 * depth_m, ahead,
                  1e3 * (insertion.data.needle.tip() - p_tip_older).norm(),
                  static_cast<long>(newest.columns.cols()), refactor_ms, pcg.iterations, pcg.ms,
                  pcg.error_max);
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  std::printf("Machine: %s\n\n", bench::machine_description().c_str());
  std::printf(
      "| nodes | depth of the older factor's state (mm) | steps since | tip travel (mm) | columns "
      "| refactorise (ms) | PCG iterations to 1e-10 | PCG (ms) | PCG error |\n"
      "|---|---|---|---|---|---|---|---|---|\n");
  std::vector<int> sizes;
  for (int i = 1; i < argc; ++i) {
    sizes.push_back(std::atoi(argv[i]));
  }
  if (sizes.empty()) {
    sizes = {600, 1800, 5000};
  }
  for (const int nodes : sizes) {
    rows(nodes);
  }
  return 0;
}
