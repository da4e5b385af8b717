// needlesteerd end to end, as a child process on loopback DDS in a domain of the test's own:
// a trajectory and an insertion driven by needlectl match the offline run; joint commands and
// tip errors arrive at 40 Hz; a refused trajectory; a robot driver's measured joints;
// systemd's notifications (READY, WATCHDOG at the asked rate, STOPPING); a slow step counted as
// overruns and skipped cycles, then FAULT with the last command held; no WATCHDOG while the
// control loop is stalled; a clean stop on SIGTERM.
#include <nlohmann/json.hpp>

#include <catch2/catch.hpp>

#include <unistd.h>

#include <algorithm>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <future>
#include <limits>
#include <optional>
#include <regex>
#include <string>
#include <thread>
#include <vector>

#include "echo_driver.hpp"
#include "ipc/endpoint.hpp"
#include "motion_bounds.hpp"
#include "robot/serial_chain.hpp"
#include "run_program.hpp"
#include "running_daemon.hpp"

using namespace needlesteer;
using namespace std::chrono_literals;
using needlesteer::testing::ChildProcess;
using needlesteer::testing::client_settings;
using needlesteer::testing::EchoDriver;
using needlesteer::testing::kCtl;
using needlesteer::testing::kNodes;
using needlesteer::testing::kTool;
using needlesteer::testing::MotionBounds;
using needlesteer::testing::run_program;
using needlesteer::testing::RunningDaemon;
using needlesteer::testing::TemporaryFolder;
using needlesteer::testing::wait_status;
using needlesteer::testing::write_file;

namespace {

const std::string kRoudi = IOX_ROUDI;

// The waypoints of config/scenarios/simple.toml (the built-in scenario's path), gel frame (m).
const char* const kSimplePathCsv =
    "x_m,y_m,z_m\n0.040,0.030,0.100\n0.041,0.030,0.085\n0.043,0.030,0.070\n"
    "0.046,0.030,0.055\n0.050,0.030,0.040\n0.055,0.030,0.025\n";

double number_after(const std::string& text, const std::string& label) {
  std::smatch match;
  const std::regex pattern(label + " ([0-9.]+)");
  REQUIRE(std::regex_search(text, match, pattern));
  return std::stod(match[1]);
}

}  // namespace

TEST_CASE("needlesteerd: an insertion over DDS as accurate as the offline run, at 40 Hz",
          "[daemon][dds]") {
  const TemporaryFolder folder;
  RunningDaemon daemon(folder, {});
  REQUIRE(daemon.wait_for("READY=1", 60s));
  CHECK(daemon.watchdogs_within(1000ms) >= 5);  // every 100 ms asked (a quarter of 400 ms)

  // The client sends the path (the scenario's own, so the offline run below is the reference).
  const auto sent = run_program(
      daemon.ctl("trajectory " + write_file(folder, "simple.csv", kSimplePathCsv).string()));
  INFO(sent.out << sent.err);
  REQUIRE(sent.status == 0);
  CHECK_THAT(sent.out, Catch::Matchers::Contains("accepted: 6 points, path length 76.8 mm; READY"));

  // The joint commands' rate, counted while needlectl inserts along the whole path at 3.84
  // mm/s (c from 0 to 1 in 20 s over the 76.8 mm path, the scenario's own speed).
  const ipc::Participant participant(client_settings(daemon.domain));
  ipc::Reader<ipc::JointCommand> commands(participant);
  ipc::Reader<ipc::TipError> tips(participant);
  auto insertion = std::async(std::launch::async,
                              [&] { return run_program(daemon.ctl("insert --speed 3.84")); });
  std::this_thread::sleep_for(3s);
  commands.take_each([](const ipc::JointCommand&) {});  // what came before the window
  tips.take_each([](const ipc::TipError&) {});
  int received = 0;
  int tip_errors = 0;
  const auto window_start = std::chrono::steady_clock::now();
  while (std::chrono::steady_clock::now() - window_start < 2s) {
    received += commands.take_each([](const ipc::JointCommand&) {});
    tip_errors += tips.take_each([](const ipc::TipError&) {});
    std::this_thread::sleep_for(10ms);
  }
  // 80 in 2 s at 40 Hz; an overrun skips a deadline (CI's loaded run: 108 in 772 cycles, one in
  // seven), never more than 40 Hz.
  CHECK(received >= 60);
  CHECK(received <= 82);
  CHECK(tip_errors >= 60);  // one per cycle too
  CHECK(tip_errors <= 82);
  const auto result = insertion.get();
  INFO(result.out << result.err);
  REQUIRE(result.status == 0);
  CHECK_THAT(result.out, Catch::Matchers::StartsWith("DONE"));

  // The offline run of the same scenario at the same speed.
  const TemporaryFolder offline;
  const auto reference =
      run_program(kTool + " run --set " + kNodes + " --out " + offline.path().string());
  REQUIRE(reference.status == 0);
  std::ifstream summary_file(offline.path() / "summary.json");
  const nlohmann::json summary = nlohmann::json::parse(summary_file);
  const double offline_mean = summary["target_error_mean_mm"].get<double>();
  const double offline_max = summary["target_error_max_mm"].get<double>();
  const double mean = number_after(result.out, "tip error mean");
  const double max = number_after(result.out, "max");
  INFO("daemon " << mean << " / " << max << " mm, offline " << offline_mean << " / " << offline_max
                 << " mm");
  // The daemon runs the async mode, the offline reference the sync one (the paper's step); its c
  // comes from setpoints on the wall clock and a cycle may be skipped (each skip doubles that
  // step's advance of c): the mean within 30 % and 0.03 mm, the max within 30 % and 0.4 mm
  // (offline 0.196 / 0.524 mm; the sync daemon alone 0.20 / 0.52, under CI's load 0.207 / 0.811
  // with 108 overruns, the max at the path's end; async at 1500 nodes by hand 0.079 / 0.421
  // against 0.073 / 0.480 mm).
  CHECK(std::abs(mean - offline_mean) < 0.3 * offline_mean + 0.03);
  CHECK(std::abs(max - offline_max) < 0.3 * offline_max + 0.4);

  CHECK(daemon.process.terminate() == 0);
  CHECK(daemon.wait_for("STOPPING=1", 1s));
}

TEST_CASE("needlesteerd: a trajectory is validated like a scenario's, refused with the reason",
          "[daemon][dds][trajectory][sanitize]") {
  const TemporaryFolder folder;
  RunningDaemon daemon(folder, {});
  REQUIRE(daemon.wait_for("READY=1", 60s));
  // Its second point lies below the gel's bottom face: refused, the path in use kept.
  const auto refused = run_program(daemon.ctl(
      "trajectory " + write_file(folder, "bad.csv", "0.04,0.03,0.10\n0.04,0.03,-0.02\n").string()));
  CHECK(refused.status == 1);
  CHECK_THAT(refused.err, Catch::Matchers::Contains("trajectory.points_m[1] = [0.04, 0.03, -0.02]: "
                                                    "outside the gel"));
  CHECK_THAT(run_program(daemon.ctl("status")).out,
             Catch::Matchers::Contains("path length 76.8 mm"));
  // A straight 40 mm path is taken: READY on it.
  const auto taken = run_program(
      daemon.ctl("trajectory " +
                 write_file(folder, "straight.csv", "0.04,0.03,0.10\n0.04,0.03,0.06\n").string()));
  INFO(taken.out << taken.err);
  CHECK(taken.status == 0);
  CHECK_THAT(taken.out,
             Catch::Matchers::Contains("accepted: 2 points, path length 40.0 mm; READY"));
  CHECK(daemon.process.terminate() == 0);
}

namespace {

// What a client sees of an insertion started on a daemon that goes to FAULT: every joint command
// for 3 s after the start, and the newest status.
struct FaultedRun {
  std::vector<ipc::JointCommand> received;
  ipc::Status last{};
};

FaultedRun start_until_fault(const RunningDaemon& daemon) {
  const ipc::Participant participant(client_settings(daemon.domain));
  ipc::Writer<ipc::Setpoint> setpoint(participant);
  ipc::Writer<ipc::Command> command(participant);
  ipc::Reader<ipc::JointCommand> commands(participant);
  ipc::Reader<ipc::Status> status(participant);
  const auto until = std::chrono::steady_clock::now() + 5s;
  while (setpoint.matched_readers() == 0 || command.matched_readers() == 0) {
    REQUIRE(std::chrono::steady_clock::now() < until);
    std::this_thread::sleep_for(5ms);
  }
  ipc::Setpoint c{};
  c.progress = 0.02;
  setpoint.write(c);
  ipc::Command start{};
  start.action = static_cast<std::uint8_t>(ipc::Action::start);
  command.write(start);
  FaultedRun run;
  const auto stop = std::chrono::steady_clock::now() + 3s;
  while (std::chrono::steady_clock::now() < stop) {
    commands.take_each([&](const ipc::JointCommand& sample) { run.received.push_back(sample); });
    std::this_thread::sleep_for(10ms);
  }
  REQUIRE(status.wait_newest(run.last, 2s) == 1);
  return run;
}

// Once in FAULT, every command is the last safe one: the same joints, at rest.
void check_held_after_fault(const std::vector<ipc::JointCommand>& received) {
  const auto first_fault = std::find_if(received.begin(), received.end(),
                                        [](const ipc::JointCommand& s) { return s.state == 6; });
  REQUIRE(first_fault != received.end());
  REQUIRE(first_fault != received.begin());
  const ipc::JointCommand& safe = *(first_fault - 1);
  int held = 0;
  for (auto it = first_fault; it != received.end(); ++it, ++held) {
    for (int i = 0; i < 6; ++i) {
      CHECK(it->position_rad[i] == safe.position_rad[i]);
      CHECK(it->velocity_rad_s[i] == 0.0);
    }
  }
  CHECK(held > 20);
}

}  // namespace

TEST_CASE("needlesteerd: slow steps are overruns, cycles are skipped, then FAULT holds the command",
          "[daemon][deadline]") {
  const TemporaryFolder folder;
  // Each step takes 60 ms more than it would (about 80 ms in all against the 25 ms period).
  RunningDaemon daemon(folder, {"daemon.max_consecutive_overruns=5"}, {},
                       testing::kFaultInjectingDaemon, {"--inject-step-delay", "0.06"});
  REQUIRE(daemon.wait_for("READY=1", 60s));
  const FaultedRun run = start_until_fault(daemon);
  CHECK(run.last.state == 6);  // FAULT
  CHECK(std::string(run.last.fault_reason).find("max_consecutive_overruns") != std::string::npos);
  CHECK(run.last.overruns >= 5);
  CHECK(run.last.skipped_cycles >= 10);  // every 80 ms step skips two or three 25 ms deadlines
  check_held_after_fault(run.received);
  CHECK(daemon.process.terminate() == 0);
}

TEST_CASE(
    "needlesteerd: a compliance worker that throws is a FAULT on the status topic, the "
    "command held, the daemon alive",
    "[daemon][fault]") {
  const TemporaryFolder folder;
  RunningDaemon daemon(folder, {}, {}, testing::kFaultInjectingDaemon, {"--inject-worker-throws"});
  REQUIRE(daemon.wait_for("READY=1", 60s));
  const FaultedRun run = start_until_fault(daemon);
  CHECK(run.last.state == 6);  // FAULT
  CHECK_THAT(std::string(run.last.fault_reason),
             Catch::Matchers::Contains("the compliance worker failed: injected fault"));
  check_held_after_fault(run.received);
  CHECK(daemon.process.terminate() == 0);  // it did not die of it: a clean stop
  // Logged off the control thread (by the publisher thread).
  CHECK(testing::wait_for_text(folder.path() / "needlesteerd.log",
                               "FAULT: the compliance worker failed", 1s));
}

TEST_CASE(
    "needlesteerd: with a robot driver the measured joints drive the step, and far off is a FAULT",
    "[daemon][dds][joint_state]") {
  const TemporaryFolder folder;
  RunningDaemon daemon(folder, {});
  REQUIRE(daemon.wait_for("READY=1", 60s));
  EchoDriver driver(daemon.domain);
  // The robot follows (its measured joints are the commands a cycle late): the insertion ends.
  const auto followed = run_program(daemon.ctl("insert --speed 7.68"));
  INFO(followed.out << followed.err);
  CHECK(followed.status == 0);
  CHECK_THAT(followed.out, Catch::Matchers::StartsWith("DONE"));
  CHECK(driver.echoed > 100);
  // A robot 0.1 rad off on joint 1 (the allowed deviation is 0.05 rad): FAULT at the first step.
  REQUIRE(run_program(daemon.ctl("reset")).status == 0);
  driver.offset_rad = 0.1;
  const auto refused = run_program(daemon.ctl("insert --speed 7.68"));
  INFO(refused.out << refused.err);
  CHECK(refused.status == 1);
  CHECK_THAT(refused.out + refused.err,
             Catch::Matchers::Contains("measured joint 1 is 0.1000 rad from the command "
                                       "(daemon.max_joint_deviation_rad = 0.0500)"));
  CHECK(daemon.process.terminate() == 0);
}

TEST_CASE("needlesteerd: no WATCHDOG while the control loop is stalled",
          "[daemon][watchdog][sanitize]") {
  const TemporaryFolder folder;
  RunningDaemon daemon(folder, {"daemon.setpoint_max_age_s=60"}, {}, testing::kFaultInjectingDaemon,
                       {"--inject-step-delay", "3"});
  REQUIRE(daemon.wait_for("READY=1", 60s));
  CHECK(daemon.watchdogs_within(1000ms) >= 5);
  REQUIRE(run_program(daemon.ctl("setpoint 0.01")).status == 0);
  REQUIRE(run_program(daemon.ctl("start")).status == 0);
  // The first step now takes 3 s: the loop is alive again only after it.
  std::this_thread::sleep_for(700ms);
  CHECK(daemon.watchdogs_within(1500ms) == 0);
  CHECK(daemon.process.terminate() == 0);
}

TEST_CASE("needlesteerd: an insertion over shared memory (iceoryx)", "[daemon][dds][shm]") {
  const TemporaryFolder folder;
  const std::string source = NEEDLESTEER_SOURCE_DIR;
  ChildProcess roudi({kRoudi, "-c", source + "/config/dds/roudi.toml"}, {},
                     folder.path() / "roudi.log");
  REQUIRE(testing::wait_for_text(folder.path() / "roudi.log", "RouDi is ready for clients", 10s));
  const std::string shm_config = source + "/config/dds/shared_memory.xml";
  RunningDaemon daemon(folder, {"daemon.dds_config=" + shm_config});
  REQUIRE(daemon.wait_for("READY=1", 60s));

  // The client is needlectl, which says whether its readers go through shared memory
  // (dds_is_shared_memory_available); this process stays out of iceoryx, whose RouDi would send it
  // SIGTERM on stopping.
  const std::string ctl = "--dds-config " + shm_config;
  const auto status = run_program(daemon.ctl(ctl + " status"));
  INFO(status.out << status.err);
  CHECK_THAT(status.out, Catch::Matchers::Contains("DDS transport: shared memory"));
  const auto result = run_program(daemon.ctl(ctl + " insert --speed 7.68"));
  INFO(result.out << result.err);
  REQUIRE(result.status == 0);
  CHECK_THAT(result.out, Catch::Matchers::StartsWith("DONE") &&
                             Catch::Matchers::Contains("over shared memory"));
  CHECK(daemon.process.terminate() == 0);
  CHECK(testing::wait_for_text(folder.path() / "needlesteerd.log", "shared memory", 1s));
  CHECK(roudi.terminate() == 0);
}

namespace {

// A hostile client's samples, each refused at the daemon's reader; false when one was not.
bool send_hostile_samples(const ipc::Participant& attacker) {
  ipc::Writer<ipc::Setpoint> setpoints(attacker);
  ipc::Writer<ipc::JointState> joint_states(attacker);
  ipc::Writer<ipc::Command> commands(attacker);
  ipc::Reader<ipc::Status> statuses(attacker);
  // Matched with the daemon's endpoints before anything is sent: a sample written earlier is lost
  // (a fixed wait was too short on a loaded machine).
  const auto until = std::chrono::steady_clock::now() + 10s;
  while ((setpoints.matched_readers() == 0 || joint_states.matched_readers() == 0 ||
          commands.matched_readers() == 0 || statuses.matched_writers() == 0) &&
         std::chrono::steady_clock::now() < until) {
    std::this_thread::sleep_for(5ms);
  }
  std::uint32_t n = 1000;
  std::uint32_t refused = 0;
  bool each_refused = true;
  // A setpoint's and a joint state's history keeps the newest sample only: the next is sent once
  // this one was judged, or a loaded machine's late reader would see only the later.
  const auto judged = [&] {
    const std::uint32_t count = ++refused;
    const auto counts = [count](const ipc::Status& s) { return s.rejected_sample_count >= count; };
    each_refused = counts(wait_status(statuses, counts, 5s)) && each_refused;
  };
  for (const double c : {std::numeric_limits<double>::infinity(), 2.0, 1e308,
                         std::numeric_limits<double>::quiet_NaN(), -0.5}) {
    ipc::Setpoint setpoint{};
    setpoint.sequence_number = ++n;
    setpoint.progress = c;
    setpoints.write(setpoint);
    judged();
  }
  ipc::JointState state{};
  state.position_rad[3] = std::numeric_limits<double>::quiet_NaN();
  joint_states.write(state);
  judged();
  ipc::Command command{};
  command.action = 9;
  commands.write(command);
  judged();
  for (int k = 0; k < 200; ++k) {  // valid, but jumps to 1: limited to the progress rate
    ipc::Setpoint jump{};
    jump.sequence_number = ++n;
    jump.progress = 1.0;
    setpoints.write(jump);
    std::this_thread::sleep_for(1ms);
  }
  return each_refused;
}

}  // namespace

TEST_CASE(
    "needlesteerd: hostile samples and a new start pose never make a non-finite, out-of-limit "
    "or jumping command",
    "[daemon][dds][safety][sanitize]") {
  const TemporaryFolder folder;
  RunningDaemon daemon(folder, {});
  REQUIRE(daemon.wait_for("READY=1", 60s));
  const ipc::Participant participant(client_settings(daemon.domain));
  ipc::Reader<ipc::JointCommand> commands(participant);
  ipc::Reader<ipc::Status> statuses(participant);
  // Every joint command sent, judged as the daemon's command guard judges them, from the robot
  // standing where the first one puts it.
  MotionBounds monitor(robot::SerialChain::rv1a().limits(), 0.025, std::nullopt);
  const auto drain = [&] { commands.take_each([&](const auto& c) { monitor.add(c); }); };
  // The path moved 20 mm: another start pose, taken in READY, approached at the start.
  const std::string moved_csv =
      "x_m,y_m,z_m\n0.060,0.030,0.100\n0.061,0.030,0.085\n0.063,0.030,0.070\n0.066,0.030,0.055\n";
  REQUIRE(
      run_program(daemon.ctl("trajectory " + write_file(folder, "moved.csv", moved_csv).string()))
          .status == 0);
  auto insertion = std::async(std::launch::async,
                              [&] { return run_program(daemon.ctl("insert --speed 7.68")); });
  auto attack = std::async(std::launch::async, [&] {
    std::this_thread::sleep_for(2s);
    return send_hostile_samples(ipc::Participant(client_settings(daemon.domain)));
  });
  while (insertion.wait_for(10ms) != std::future_status::ready) {
    drain();
  }
  drain();
  const auto result = insertion.get();
  INFO(result.out << result.err);
  CHECK(result.status == 0);
  CHECK_THAT(result.out, Catch::Matchers::StartsWith("DONE"));
  CAPTURE(monitor.received(), monitor.speed_ratio(), monitor.acceleration_ratio(),
          monitor.first_refusal());
  CHECK(monitor.received() > 100);
  CHECK(monitor.refused() == 0);
  CHECK(monitor.speed_ratio() <= 1.0);
  CHECK(monitor.acceleration_ratio() <= 1.0);
  ipc::Status status{};
  REQUIRE(statuses.wait_newest(status, 2s) > 0);
  CHECK(attack.get());                       // each judged before the next was sent
  CHECK(status.rejected_sample_count == 7);  // 5 setpoints, the joint state, the command
  CHECK(status.progress_limited_cycles >= 1);
  CHECK(status.state == 5);  // DONE
  CHECK(daemon.process.terminate() == 0);
  CHECK(testing::wait_for_text(folder.path() / "needlesteerd.log",
                               "setpoint 1001 refused: progress = inf, allowed [0, 1]", 1s));
}

TEST_CASE("needlesteerd: a second controller of the robot on the domain: neither commands",
          "[daemon][dds][safety]") {
  const TemporaryFolder folder;
  RunningDaemon first(folder, {});
  REQUIRE(first.wait_for("READY=1", 60s));
  const ipc::Participant participant(client_settings(first.domain));
  ipc::Reader<ipc::JointCommand> commands(participant);
  {
    const TemporaryFolder second_folder;
    RunningDaemon second(second_folder, {});
    REQUIRE(second.wait_for("READY=1", 60s));
    std::this_thread::sleep_for(1500ms);  // discovery, and the commands on the way drained
    commands.take_each([](const auto&) {});
    std::this_thread::sleep_for(1000ms);
    CHECK(commands.take_each([](const auto&) {}) == 0);  // no joint command from either
    const auto shown = run_program(first.ctl("status"));
    CHECK_THAT(shown.out, Catch::Matchers::Contains("FAULT: another controller commands this "
                                                    "robot: needlesteerd pid "));
    CHECK(second.process.terminate() == 0);
  }
  // Alone again (the other's writer is gone): commands again, and a reset is taken.
  std::this_thread::sleep_for(1500ms);  // the other's disposal discovered
  commands.take_each([](const auto&) {});
  int received = 0;  // over a second, taken often (the reader keeps the last 8)
  for (int k = 0; k < 100; ++k) {
    std::this_thread::sleep_for(10ms);
    received += commands.take_each([](const auto&) {});
  }
  CHECK(received > 30);  // 40 Hz again
  CHECK(run_program(first.ctl("reset")).status == 0);
  // A daemon of another robot (its own namespace) on the same domain is no conflict.
  const TemporaryFolder other_folder;
  RunningDaemon other(other_folder, {"daemon.robot_namespace=arm_2"});
  REQUIRE(other.wait_for("READY=1", 60s));
  std::this_thread::sleep_for(1500ms);
  const auto shown = run_program(first.ctl("status"));
  CHECK_THAT(shown.out, Catch::Matchers::StartsWith("state READY"));
  CHECK(other.process.terminate() == 0);
  CHECK(first.process.terminate() == 0);
}

TEST_CASE("needlectl: a daemon stopped mid-insertion ends the wait with exit 1 at once",
          "[daemon][dds][safety]") {
  const TemporaryFolder folder;
  RunningDaemon daemon(folder, {});
  REQUIRE(daemon.wait_for("READY=1", 60s));
  // The options after the subcommand too, as people type them.
  const std::string insert = kCtl + " insert --speed 1 --domain " + std::to_string(daemon.domain);
  auto insertion = std::async(std::launch::async, [&] { return run_program(insert); });
  std::this_thread::sleep_for(3s);
  const auto stopped = std::chrono::steady_clock::now();
  CHECK(daemon.process.terminate() == 0);
  REQUIRE(insertion.wait_for(10s) == std::future_status::ready);
  const double waited_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - stopped).count();
  const auto result = insertion.get();
  INFO(result.out << result.err);
  CHECK(result.status == 1);
  CHECK_THAT(result.err, Catch::Matchers::Contains("the daemon went away"));
  CHECK(waited_s < 3.0);  // needlectl --timeout 2 s at most
}

namespace {

struct ThreadMask {
  pid_t tid = 0;
  std::string name;
  bool blocks_stop_signals = false;
};

// The threads of process `pid`, and whether each blocks SIGTERM and SIGINT: their SigBlk in
// /proc/PID/task/*/status, a mask in hexadecimal with bit N - 1 for signal N.
std::vector<ThreadMask> thread_masks(pid_t pid) {
  std::vector<ThreadMask> threads;
  for (const auto& task :
       std::filesystem::directory_iterator("/proc/" + std::to_string(pid) + "/task")) {
    ThreadMask thread;
    thread.tid = std::stoi(task.path().filename().string());
    std::getline(std::ifstream(task.path() / "comm"), thread.name);
    std::ifstream status(task.path() / "status");
    for (std::string line; std::getline(status, line);) {
      if (line.rfind("SigBlk:", 0) == 0) {
        const unsigned long long mask = std::stoull(line.substr(7), nullptr, 16);
        const auto bit = [](int signal) { return 1ULL << static_cast<unsigned>(signal - 1); };
        thread.blocks_stop_signals = (mask & bit(SIGTERM)) != 0 && (mask & bit(SIGINT)) != 0;
      }
    }
    threads.push_back(thread);
  }
  return threads;
}

}  // namespace

TEST_CASE(
    "needlesteerd: every thread but the main one blocks SIGTERM and SIGINT, the BLAS's pool too",
    "[daemon][signals]") {
  // The kernel hands a process's signal to any thread that does not block it. needlesteerd's main
  // thread takes them (sigtimedwait); OpenBLAS's pool, which its library constructor starts before
  // main with no signal blocked, is started again from main once they are.
  const TemporaryFolder folder;
  // OpenBLAS has a pool only when it may use more than one thread: this daemon gets two (make test
  // runs the BLAS one thread narrower than the machine, 1 on 2 cores: Makefile).
  RunningDaemon daemon(folder, {}, {}, testing::kDaemon, {}, {{"OPENBLAS_NUM_THREADS", "2"}});
  REQUIRE(daemon.wait_for("READY=1", 60s));
  const pid_t pid = daemon.process.pid();
  const std::vector<ThreadMask> threads = thread_masks(pid);
  // The pool's threads are named as the program (made from main), not as ours (ns-...).
  CHECK(std::count_if(threads.begin(), threads.end(), [pid](const ThreadMask& thread) {
          return thread.tid != pid && thread.name == "needlesteerd";
        }) >= 1);
  for (const ThreadMask& thread : threads) {
    INFO("thread " << thread.tid << " (" << thread.name << ")");
    // The main thread waits for them: sigtimedwait unblocks them while it waits.
    CHECK((thread.blocks_stop_signals || thread.tid == pid));
  }
  CHECK(daemon.process.terminate() == 0);  // a clean stop, not the signal's default action
}
