// The closed loop end to end (ARCHITECTURE.md section 5b, docs/DAEMON.md "Closed loop"), as child
// processes on loopback DDS in a domain of the test's own: `needlesteer plant` in place of the
// robot cell, needlesteerd closing its loop on the plant's tip tracker, needlectl inserting. A
// matched plant and one whose gel is 30 % softer than the model both reach DONE; a tracker that
// stops is HOLD with the reason and the insertion resumes when it is back; bad measurements
// (not finite, unstamped, from the future, stale, an outlier) are refused with their reason and
// do not disturb the insertion. And a daemon killed mid-insertion and started again against the
// plant does not move it and refuses to resume (docs/SAFETY.md rule 9).
#include <nlohmann/json.hpp>

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <csignal>
#include <fstream>
#include <functional>
#include <future>
#include <limits>
#include <memory>
#include <thread>
#include <vector>

#include "echo_driver.hpp"
#include "ipc/endpoint.hpp"
#include "ipc/measurement_samples.hpp"
#include "ipc/stamp.hpp"
#include "ipc/state.hpp"
#include "run_program.hpp"
#include "running_daemon.hpp"

using namespace needlesteer;
using namespace std::chrono_literals;
using Catch::Matchers::Contains;
using needlesteer::testing::ChildProcess;
using needlesteer::testing::client_settings;
using needlesteer::testing::EchoDriver;
using needlesteer::testing::kNodes;
using needlesteer::testing::kTool;
using needlesteer::testing::run_program;
using needlesteer::testing::RunningDaemon;
using needlesteer::testing::TemporaryFolder;
using needlesteer::testing::wait_status;

namespace {

// The daemon closed on the tip. The robot driver's measurements may be half a second old before it
// is called stopped (0.1 s by default), and the gel's linearisation two seconds (0.5 s): the
// plant and the compliance worker share the test machine's two cores, and under load the plant's
// steps overrun and the worker falls behind; the measurements' own age is what these tests are
// about.
const std::vector<std::string> kClosedLoop{"feedback.mode=tip", "daemon.joint_state_max_age_s=0.5",
                                           "compliance.max_age_s=2"};

// `needlesteer plant` on the daemon's domain, its true errors written to plant.json at the end.
struct RunningPlant {
  RunningPlant(const TemporaryFolder& folder, std::uint32_t domain,
               const std::vector<std::string>& sets)
      : log(folder.path() / "plant.log"),
        summary(folder.path() / "plant.json"),
        process(arguments(domain, sets, summary), {}, log) {}

  static std::vector<std::string> arguments(std::uint32_t domain,
                                            const std::vector<std::string>& sets,
                                            const std::filesystem::path& summary) {
    std::vector<std::string> argv{
        kTool,       "--log-level",   "info",  "plant",
        "--set",     kNodes,          "--set", "daemon.dds_domain=" + std::to_string(domain),
        "--summary", summary.string()};
    for (const std::string& set : sets) {
      argv.insert(argv.end(), {"--set", set});
    }
    return argv;
  }

  [[nodiscard]] bool ready() const { return testing::wait_for_text(log, "plant ready", 60s); }

  // SIGTERM: a clean stop (exit 0), then its summary.
  nlohmann::json stop() {
    REQUIRE(process.terminate() == 0);
    std::ifstream in(summary);
    return nlohmann::json::parse(in);
  }

  std::filesystem::path log;
  std::filesystem::path summary;
  ChildProcess process;
};

bool in_state(const ipc::Status& status, ipc::State state) {
  return status.state == static_cast<std::uint8_t>(state);
}

// An insertion driven by needlectl against a plant process: needlectl's output and summary (the
// daemon's figures), and the plant's (the true ones).
struct PlantRun {
  testing::ProgramResult insert;
  nlohmann::json daemon;
  nlohmann::json plant;
};

nlohmann::json read_json(const std::filesystem::path& file) {
  std::ifstream in(file);
  return nlohmann::json::parse(in);
}

PlantRun insert_against_plant(const std::vector<std::string>& plant_sets) {
  const TemporaryFolder folder;
  RunningDaemon daemon(folder, kClosedLoop);
  RunningPlant plant(folder, daemon.domain, plant_sets);
  REQUIRE(daemon.wait_for("READY=1", 60s));
  REQUIRE(plant.ready());
  PlantRun run;
  run.insert = run_program(daemon.ctl("insert --speed 7.68 --out " + folder.path().string()));
  run.daemon = read_json(folder.path() / "summary.json");
  run.plant = plant.stop();
  CHECK(daemon.process.terminate() == 0);
  return run;
}

}  // namespace

TEST_CASE("needlesteerd closed on a plant process's tip tracker: an insertion to DONE",
          "[daemon][dds][closed_loop]") {
  // The plant is the model's own scenario: its true error is the daemon's own.
  const PlantRun run = insert_against_plant({});
  INFO(run.insert.out << run.insert.err << run.plant.dump(2));
  REQUIRE(run.insert.status == 0);
  CHECK_THAT(run.insert.out, Catch::Matchers::StartsWith("DONE"));
  CHECK_THAT(run.insert.out, Contains("feedback tip: measurement "));
  CHECK(run.plant["faults"] == 0);
  CHECK(run.plant["refused_inputs"] == 0);
  CHECK(run.plant["plant_obstacle_hits"] == 0);
  CHECK(run.plant["cycles_counted"].get<int>() > 200);  // 10 s in the gel at 7.68 mm/s
  // A matched plant's true error is the daemon's own figure: within 30 % and 0.1 mm (the cycles
  // counted differ: the plant's own puncture, its skipped deadlines). Measured here under load:
  // 1.01 mm true against 0.99 believed, with 38 overruns in 394 cycles (the offline sync run at
  // 300 nodes: 0.196 mm; the daemon's overruns cost both alike).
  const double daemon_mean = run.daemon["target_error_mean_mm"].get<double>();
  const double true_mean = run.plant["plant_target_error_mean_mm"].get<double>();
  CHECK(std::abs(true_mean - daemon_mean) < 0.3 * daemon_mean + 0.1);
  CHECK(true_mean < 3.0);
  CHECK(run.plant["plant_final_target_error_mm"].get<double>() < 5.0);  // daemon.done_tolerance_m
}

TEST_CASE("needlesteerd closed on the tip of a plant whose gel is 30 % softer: DONE",
          "[daemon][dds][closed_loop]") {
  const PlantRun run = insert_against_plant({"gel.young_modulus_Pa=14e3"});
  INFO(run.insert.out << run.insert.err << run.plant.dump(2));
  REQUIRE(run.insert.status == 0);
  CHECK_THAT(run.insert.out, Catch::Matchers::StartsWith("DONE"));
  CHECK(run.plant["faults"] == 0);
  CHECK(run.plant["plant_obstacle_hits"] == 0);
  CHECK(run.plant["cycles_counted"].get<int>() > 200);
  CHECK(run.daemon["measurements_accepted"].get<int>() > 200);
  // Closed on the tip, the true error stays near what the model believes (open loop the two part:
  // docs/EVALUATION.md "Closed loop"): within 1 mm of it on average, which holds with overruns
  // (a loaded machine) as without.
  CHECK(run.plant["plant_target_error_mean_mm"].get<double>() <
        run.daemon["target_error_mean_mm"].get<double>() + 1.0);
  CHECK(run.plant["plant_final_target_error_mm"].get<double>() < 5.0);
}

TEST_CASE("needlesteerd: a tip tracker that stops is HOLD with the reason, and back it resumes",
          "[daemon][dds][closed_loop]") {
  const TemporaryFolder folder;
  RunningDaemon daemon(folder, kClosedLoop);  // feedback.max_age_s = 0.2
  REQUIRE(daemon.wait_for("READY=1", 60s));
  EchoDriver tracker(daemon.domain);
  tracker.tracking = true;
  const ipc::Participant participant(client_settings(daemon.domain));
  ipc::Reader<ipc::Status> statuses(participant);
  ipc::Reader<ipc::JointCommand> commands(participant);
  auto insertion = std::async(std::launch::async,
                              [&] { return run_program(daemon.ctl("insert --speed 7.68")); });
  const ipc::Status inserting = wait_status(
      statuses, [](const ipc::Status& s) { return in_state(s, ipc::State::inserting); }, 20s);
  REQUIRE(in_state(inserting, ipc::State::inserting));
  CHECK(inserting.measurements_accepted > 0);

  tracker.tracking = false;  // the tracker stops; the joints go on
  const ipc::Status held = wait_status(
      statuses, [](const ipc::Status& s) { return in_state(s, ipc::State::hold); }, 2s);
  REQUIRE(in_state(held, ipc::State::hold));
  CHECK(std::string(held.hold_reason) ==
        "closed loop: the tip measurement is stale (older than feedback.max_age_s)");
  CHECK(held.measurement_age_s > 0.2);
  CHECK_THAT(run_program(daemon.ctl("status")).out,
             Contains("state HOLD: closed loop: the tip measurement is stale") &&
                 Contains("feedback tip: measurement "));
  // Held: the commands stand still.
  std::this_thread::sleep_for(200ms);
  commands.take_each([](const ipc::JointCommand&) {});
  std::this_thread::sleep_for(300ms);
  int moving = 0;
  int received = 0;
  commands.take_each([&](const ipc::JointCommand& command) {
    ++received;
    moving += Eigen::Map<const robot::JointVector>(command.velocity_rad_s).isZero() ? 0 : 1;
  });
  CHECK(received >= 5);
  CHECK(moving == 0);

  tracker.tracking = true;  // back: INSERTING again, and on to DONE
  const ipc::Status resumed = wait_status(
      statuses, [](const ipc::Status& s) { return in_state(s, ipc::State::inserting); }, 2s);
  CHECK(in_state(resumed, ipc::State::inserting));
  CHECK(std::string(resumed.hold_reason).empty());
  const auto result = insertion.get();
  INFO(result.out << result.err);
  CHECK(result.status == 0);
  CHECK_THAT(result.out, Catch::Matchers::StartsWith("DONE"));
  CHECK(daemon.process.terminate() == 0);
}

namespace {

// A measurement the daemon must refuse, sent while the tracker is quiet (so that its own next
// reading does not take the refused one's place in the reader or the mailbox), and the status
// that shows the refusal.
struct Attacker {
  explicit Attacker(std::uint32_t domain)
      : participant(client_settings(domain)), tips(participant), markers(participant) {
    std::this_thread::sleep_for(500ms);  // matched
  }

  template <class Sample, class Writer>
  ipc::Status send(EchoDriver& tracker, Writer& writer, const Sample& sample,
                   ipc::Reader<ipc::Status>& statuses,
                   const std::function<bool(const ipc::Status&)>& shows) {
    tracker.tracking = false;
    std::this_thread::sleep_for(30ms);
    writer.write(sample);
    // Quiet until the refusal shows: on a loaded machine the reader can be late, and a sensor
    // topic keeps the newest sample only.
    const ipc::Status shown = wait_status(statuses, shows, 2s);
    tracker.tracking = true;
    return shown;
  }

  ipc::TipMeasurement tip_now(const Eigen::Vector3d& p_WTip) {
    return ipc::to_sample({ipc::wall_clock_s(), p_WTip, Eigen::Vector3d::UnitZ()}, ++sent);
  }

  ipc::Participant participant;
  ipc::Writer<ipc::TipMeasurement> tips;
  ipc::Writer<ipc::MarkerMeasurement> markers;
  std::uint32_t sent = 1000;
};

}  // namespace

TEST_CASE("needlesteerd: bad measurements are refused with the reason, the insertion undisturbed",
          "[daemon][dds][closed_loop][safety]") {
  const TemporaryFolder folder;
  // With markers, so that the daemon reads their topic too (the registration gets none).
  std::vector<std::string> sets = kClosedLoop;
  sets.emplace_back("feedback.mode=tip_and_markers");
  RunningDaemon daemon(folder, sets);
  REQUIRE(daemon.wait_for("READY=1", 60s));
  EchoDriver tracker(daemon.domain);
  tracker.tracking = true;
  const ipc::Participant participant(client_settings(daemon.domain));
  ipc::Reader<ipc::Status> statuses(participant);
  auto insertion = std::async(std::launch::async,
                              [&] { return run_program(daemon.ctl("insert --speed 3.84")); });
  REQUIRE(in_state(
      wait_status(
          statuses, [](const ipc::Status& s) { return in_state(s, ipc::State::inserting); }, 20s),
      ipc::State::inserting));
  Attacker attacker(daemon.domain);
  const auto reader_refused = [](const char* reason) {
    return [reason](const ipc::Status& s) {
      return std::string(s.rejected_sample_reason).find(reason) != std::string::npos;
    };
  };
  // The reader's refusals (rejected_sample_reason): not finite, unstamped, not a unit axis, too
  // many markers.
  ipc::TipMeasurement bad = attacker.tip_now(tracker.last_tip());
  bad.position_w_m[0] = std::numeric_limits<double>::quiet_NaN();
  ipc::Status s = attacker.send(tracker, attacker.tips, bad, statuses,
                                reader_refused("position's x = nan m, not finite"));
  CHECK_THAT(std::string(s.rejected_sample_reason),
             Contains("tip_measurement 1001 refused: position's x = nan m, not finite"));
  bad = attacker.tip_now(tracker.last_tip());
  bad.position_w_m[2] = std::numeric_limits<double>::infinity();
  s = attacker.send(tracker, attacker.tips, bad, statuses,
                    reader_refused("position's z = inf m, not finite"));
  CHECK_THAT(std::string(s.rejected_sample_reason), Contains("position's z = inf m"));
  bad = attacker.tip_now(tracker.last_tip());
  bad.stamp = {};
  s = attacker.send(tracker, attacker.tips, bad, statuses,
                    reader_refused("stamp = 0 s 0 ns, not a wall-clock time"));
  CHECK_THAT(std::string(s.rejected_sample_reason), Contains("not a wall-clock time"));
  bad = attacker.tip_now(tracker.last_tip());
  bad.direction_w[2] = 2.0;
  s = attacker.send(tracker, attacker.tips, bad, statuses, reader_refused("allowed a unit vector"));
  CHECK_THAT(std::string(s.rejected_sample_reason), Contains("length 2, allowed a unit vector"));
  ipc::MarkerMeasurement markers{};
  markers.stamp = ipc::wall_stamp();
  markers.sequence_number = 7;
  markers.count = 9;
  s = attacker.send(tracker, attacker.markers, markers, statuses,
                    reader_refused("count = 9, allowed 0 to 8"));
  CHECK_THAT(std::string(s.rejected_sample_reason),
             Contains("marker_measurement 7 refused: count = 9"));
  CHECK(s.rejected_sample_count == 5);

  // The registration's refusals (measurement_refusal_reason): valid samples that are from the
  // future, stale, or jump 20 mm from where the model has the tip.
  const auto registration_refused = [](const char* reason, std::uint32_t count) {
    return [reason, count](const ipc::Status& status) {
      return status.measurements_refused >= count &&
             std::string(status.measurement_refusal_reason) == reason;
    };
  };
  ipc::TipMeasurement future = attacker.tip_now(tracker.last_tip());
  future.stamp = ipc::to_stamp(ipc::wall_clock_s() + 5.0);
  s = attacker.send(tracker, attacker.tips, future, statuses,
                    registration_refused("time stamp in the future", 1));
  CHECK(std::string(s.measurement_refusal_reason) == "time stamp in the future");
  ipc::TipMeasurement stale = attacker.tip_now(tracker.last_tip());
  stale.stamp = ipc::to_stamp(ipc::wall_clock_s() - 1.0);
  s = attacker.send(tracker, attacker.tips, stale, statuses,
                    registration_refused("stale time stamp", 2));
  CHECK(std::string(s.measurement_refusal_reason) == "stale time stamp");
  const ipc::TipMeasurement outlier =
      attacker.tip_now(tracker.last_tip() + Eigen::Vector3d(0.02, 0.0, 0.0));
  s = attacker.send(tracker, attacker.tips, outlier, statuses,
                    registration_refused("outlier: a jump the model's motion does not explain", 3));
  CHECK(std::string(s.measurement_refusal_reason) ==
        "outlier: a jump the model's motion does not explain");
  CHECK(s.measurements_refused >= 3);         // and the tracker's own, should one come late
  CHECK(s.registration_innovation_m < 1e-3);  // the outlier was not taken

  const auto result = insertion.get();
  INFO(result.out << result.err);
  CHECK(result.status == 0);
  CHECK_THAT(result.out, Catch::Matchers::StartsWith("DONE"));
  CHECK_THAT(result.out, Contains("refused (last: outlier"));
  // The insertion as accurate as an undisturbed one at 300 nodes (0.2 / 0.6 mm, the e2e test of
  // daemon_e2e_test.cpp).
  CHECK(s.target_error_max_m < 2e-3);
  CHECK(daemon.process.terminate() == 0);
}

TEST_CASE(
    "needlesteerd killed mid-insertion and started again: no motion, the insertion not resumed, "
    "the reason in its status",
    "[daemon][dds][safety][sanitize]") {
  // As systemd's Restart= would: SIGKILL (no clean stop), then the same daemon again, a robot
  // driver expected (the installed service's setting), against a plant that follows the commands.
  const TemporaryFolder folder;
  const TemporaryFolder restarted_folder;
  const std::vector<std::string> sets{"daemon.expect_robot_driver=true",
                                      "daemon.joint_state_max_age_s=0.5", "compliance.max_age_s=2"};
  auto first = std::make_unique<RunningDaemon>(folder, sets);
  const std::uint32_t domain = first->domain;
  RunningPlant plant(folder, domain, {});
  REQUIRE(first->wait_for("READY=1", 60s));
  REQUIRE(plant.ready());
  const ipc::Participant participant(client_settings(domain));
  ipc::Reader<ipc::Status> statuses(participant);
  ipc::Reader<ipc::JointCommand> commands(participant);
  // The command line made here: the daemon's object goes before the insertion's thread ends.
  auto insertion = std::async(std::launch::async, [insert = first->ctl("insert --speed 7.68")] {
    return run_program(insert);
  });
  const ipc::Status inserting = wait_status(
      statuses, [](const ipc::Status& s) { return in_state(s, ipc::State::inserting); }, 30s);
  REQUIRE(in_state(inserting, ipc::State::inserting));
  std::this_thread::sleep_for(2s);  // some 15 mm into the gel
  ::kill(first->process.pid(), SIGKILL);
  first.reset();  // reaped
  CHECK(insertion.get().status == 1);
  std::this_thread::sleep_for(500ms);
  commands.take_each([](const ipc::JointCommand&) {});  // the killed daemon's last

  // Every command the restarted daemon sends, taken as they come (the reader keeps the last 8).
  RunningDaemon restarted(restarted_folder, sets);
  std::vector<robot::JointVector> sent;
  const auto take_commands = [&] {
    commands.take_each([&](const ipc::JointCommand& command) {
      sent.emplace_back(Eigen::Map<const robot::JointVector>(command.position_rad));
      CHECK(Eigen::Map<const robot::JointVector>(command.velocity_rad_s).isZero());
    });
  };
  ipc::Status refused{};
  const auto until = std::chrono::steady_clock::now() + 60s;
  while (!in_state(refused, ipc::State::fault) && std::chrono::steady_clock::now() < until) {
    statuses.wait_newest(refused, 50ms);
    take_commands();
  }
  REQUIRE(in_state(refused, ipc::State::fault));
  CHECK_THAT(std::string(refused.fault_reason),
             Catch::Matchers::StartsWith("the robot stands with the needle in the gel"));
  auto again = std::async(std::launch::async,
                          [&] { return run_program(restarted.ctl("insert --speed 7.68")); });
  for (int i = 0; i < 40 || again.wait_for(0s) != std::future_status::ready; ++i) {
    std::this_thread::sleep_for(50ms);
    take_commands();
  }
  const testing::ProgramResult refused_insert = again.get();
  CHECK(refused_insert.status == 1);
  CHECK_THAT(refused_insert.err, Contains("the robot stands with the needle in the gel"));
  // Every command it sent (after its discovery wait of 1 s) is the pose the plant stood at,
  // standing.
  REQUIRE(sent.size() >= 20);
  double moved_rad = 0.0;
  for (const robot::JointVector& q : sent) {
    moved_rad = std::max(moved_rad, (q - sent.front()).cwiseAbs().maxCoeff());
  }
  CHECK(moved_rad == 0.0);
  const nlohmann::json plant_summary = plant.stop();
  INFO(plant_summary.dump(2));
  CHECK(plant_summary["faults"] == 0);  // no yield of the plant's needle, no jump
  CHECK(restarted.process.terminate() == 0);
}
