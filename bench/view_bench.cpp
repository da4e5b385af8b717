// What the live view costs the control thread (docs/DAEMON.md "From ROS 2"): the median time of
// taking the controller's view (daemon/controller_view.hpp: the needle's nodes and the path as the
// gel carries it, into the fixed-size slot) against the median control cycle it rides on (the
// inverse step on an asynchronous linearisation, refreshed in lock-step every 8 steps so that each
// cycle steps), mid-insertion, at the given mesh sizes.
// Run: OPENBLAS_NUM_THREADS=1 build/bench/view_bench [target_nodes...]   (Release build)
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include "bench/timing.hpp"
#include "config/scenario_loader.hpp"
#include "daemon/controller_view.hpp"

namespace {

using namespace needlesteer;

void row(int target_nodes) {
  const config::Scenario scenario = config::load_scenario(
      std::nullopt, {"gel.target_nodes=" + std::to_string(target_nodes), "compliance.mode=async",
                     "compliance.refresh_every_steps=8"});
  runtime::InsertionSession session(scenario);
  // Into the gel: 40 % of the path, at the default scenario's pace (0.25 % a cycle).
  runtime::CycleResult result;
  double c = 0.0;
  while (c < 0.4) {
    c += 0.0025;
    result = session.cycle(c);
  }
  const auto view = std::make_unique<daemon::ControllerView>();
  std::uint32_t sequence = 0;
  const double view_ns = bench::median_ns_per_call(
      [&] { daemon::take_view(session, result.p_WTarget, {}, ++sequence, *view); });
  const double cycle_ns = bench::median_ns_per_call([&] { session.cycle(c); }, 161, 1);
  std::printf("| %6d | %5d | %5d | %8.2f | %9.1f | %7.4f |\n", session.mesh().node_count(),
              view->needle_node_count, view->path_point_count, view_ns / 1e3, cycle_ns / 1e3,
              view_ns / cycle_ns);
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<int> sizes{600, 1500, 5000};
  if (argc > 1) {
    sizes.clear();
    for (int i = 1; i < argc; ++i) {
      sizes.push_back(std::atoi(argv[i]));
    }
  }
  std::printf("%s\n\n", bench::machine_description().c_str());
  std::printf("| gel nodes | needle nodes | path points | view (us) | cycle (us) | ratio |\n");
  std::printf("|---|---|---|---|---|---|\n");
  for (const int nodes : sizes) {
    row(nodes);
  }
  return 0;
}
