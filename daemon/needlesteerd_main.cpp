#include "daemon/needlesteerd_main.hpp"

#include <string>

#include "app/logging.hpp"
#include "app/run_cli.hpp"
#include "app/scenario_options.hpp"
#include "daemon/daemon.hpp"
#include "runtime/thread_pools.hpp"

namespace needlesteer::daemon {

int needlesteerd_main(int argc, char** argv, const std::function<void(CLI::App&)>& add_options,
                      runtime::SessionSeam* seam) {
  // Before any thread of ours: the main thread takes the stop signals, and the BLAS's pool,
  // started again from here, blocks them as well; the threads main then finds are the pool's.
  block_stop_signals();
  runtime::restart_blas_pool();
  runtime::note_blas_pool_threads();
  CLI::App app{"needlesteerd: the real-time needle-insertion controller, over DDS", "needlesteerd"};
  app::ScenarioOptions scenario_options;
  // The daemon's default is the async compliance mode with a free-running worker (ARCHITECTURE.md
  // section 2); a scenario file or --set may still choose sync or lock-step.
  scenario_options.program_defaults = {"compliance.mode=async", "compliance.refresh_every_steps=0"};
  scenario_options.add_to(app);
  std::string log_level = "info";
  app::add_log_level_option(app, log_level);
  if (add_options) {
    add_options(app);
  }
  int status = app::kExitOk;
  const app::Command serve{&app, [&] {
                             const config::Scenario scenario = scenario_options.load();
                             Daemon daemon(
                                 scenario,
                                 [&](const std::string& layer, const std::string& name) {
                                   return scenario_options.load_with(layer, name);
                                 },
                                 seam);
                             status = daemon.run();
                           }};
  const int cli_status =
      app::run_cli(app, {serve}, argc, argv, [&] { app::setup_logging(log_level); });
  return cli_status != app::kExitOk ? cli_status : status;
}

}  // namespace needlesteer::daemon
