// The paper's timing table (validation.md section 3) for our sync step: median time of each
// phase (FM free motion, CD collision detection, CC compliance, SC constraint solve and
// corrective motion) over a straight insertion of the default scenario, at the paper's mesh sizes.
// Run: OPENBLAS_NUM_THREADS=1 build/bench/insertion_bench [steps]   (Release build)
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <utility>
#include <vector>

#include "bench/timing.hpp"
#include "config/fem_adapter.hpp"
#include "config/scenario_loader.hpp"
#include "config/start_pose.hpp"
#include "config/straight_push.hpp"
#include "fem/sim/insertion_step.hpp"
#include "runtime/percentiles.hpp"

namespace {

using namespace needlesteer;

double median(std::vector<double> values) { return runtime::quantile(std::move(values), 0.5); }

void row(int target_nodes, int steps) {
  const config::Scenario scenario =
      config::load_scenario(std::nullopt, {"gel.target_nodes=" + std::to_string(target_nodes)});
  const fem::InsertionModel model = config::make_insertion_model(
      scenario, config::require_reachable_start(scenario), config::make_gel_mesh(scenario.gel, ""));
  fem::InsertionData data(model);
  const robot::JointTrajectory push =
      config::straight_push(scenario, config::require_reachable_start(scenario));
  std::vector<double> fm, cd, cc, sc, total;
  int rows = 0;
  for (int k = 1; k <= steps; ++k) {
    const fem::StepReport r = fem::step(model, data, push.at(k / scenario.run.rate_Hz));
    if (!r.ok) {
      std::printf("step %d failed: %s\n", k, r.fault.c_str());
      return;
    }
    fm.push_back(r.times.fm_ms);
    cd.push_back(r.times.cd_ms);
    cc.push_back(r.times.cc_ms);
    sc.push_back(r.times.sc_ms);
    total.push_back(r.times.total_ms());
    rows = std::max(rows, r.constraint_rows);
  }
  const double t = median(total);
  std::printf("| %d | %.1f | %.1f | %.1f | %.1f | %.2f | %d |\n", model.gel.mesh.node_count(),
              100.0 * median(fm) / t, 100.0 * median(cd) / t, 100.0 * median(cc) / t,
              100.0 * median(sc) / t, t, rows);
}

}  // namespace

int main(int argc, char** argv) {
  const int steps = argc > 1 ? std::atoi(argv[1]) : 400;
  std::printf("Machine: %s; %d steps of the default scenario's straight push\n\n",
              bench::machine_description().c_str(), steps);
  std::printf("| nodes | FM %% | CD %% | CC %% | SC %% | total (ms, median) | rows (max) |\n");
  std::printf("|---|---|---|---|---|---|---|\n");
  for (const int nodes : {600, 1100, 1500, 1800}) {
    row(nodes, steps);
  }
  return 0;
}
