// The BLAS width of the daemon's sessions (daemon/session_loader.cpp): in the sync and lock-step
// modes the control thread factorises on one BLAS thread (its commands then do not depend on the
// machine's load, nor wait on the pool); a free-running worker sets its own width.
#include <chrono>
#include <thread>

#include <catch2/catch.hpp>

#include "config/scenario_loader.hpp"
#include "daemon/session_loader.hpp"
#include "runtime/thread_pools.hpp"

using namespace needlesteer;

namespace {

std::unique_ptr<runtime::InsertionSession> session(const std::vector<std::string>& compliance) {
  std::vector<std::string> overrides = {"gel.target_nodes=300"};
  overrides.insert(overrides.end(), compliance.begin(), compliance.end());
  return daemon::daemon_session(config::load_scenario(std::nullopt, overrides), nullptr);
}

}  // namespace

TEST_CASE("needlesteerd's sessions: one BLAS thread when the control thread factorises",
          "[daemon][blas]") {
  const int width_before = runtime::blas_threads();
  REQUIRE(width_before > 0);  // OpenBLAS, the project's BLAS (scripts/install-deps)
  const int wide = 2;         // a pool of 2, whatever the machine: the setting must bring it to 1
  SECTION("sync") {
    runtime::limit_blas_threads(wide);
    const auto s = session({"compliance.mode=sync"});
    CHECK(runtime::blas_threads() == 1);
  }
  SECTION("lock-step") {
    runtime::limit_blas_threads(wide);
    const auto s = session({"compliance.mode=async", "compliance.refresh_every_steps=1"});
    CHECK(runtime::blas_threads() == 1);
  }
  SECTION("a free-running worker: its own width") {
    runtime::limit_blas_threads(1);
    const auto s = session({"compliance.mode=async", "compliance.refresh_every_steps=0",
                            "compliance.worker_threads=3"});
    const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(10);
    while (runtime::blas_threads() != 3 && std::chrono::steady_clock::now() < until) {
      std::this_thread::sleep_for(std::chrono::milliseconds(5));  // the worker sets it as it starts
    }
    CHECK(runtime::blas_threads() == 3);
  }
  runtime::limit_blas_threads(width_before);
}
