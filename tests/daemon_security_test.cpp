// needlesteerd with DDS Security (docs/SECURITY.md), as a child process on loopback DDS in a
// domain of the test's own, with the test PKI of scripts/make-test-pki (made into the build folder
// by a ctest fixture; a second one is "another CA"): a secured insertion gives the unsecured one's
// result bit for bit; participants without security, with another CA's certificate or with a
// revoked one reach nothing (nor does one whose permissions another CA signed); an identity the CA
// signed but whose grant only reads cannot write the inputs; bad security settings are
// configuration errors that name the key and the file.
#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <thread>

#include "dds_test_domain.hpp"
#include "ipc/dds_error.hpp"
#include "ipc/dds_security.hpp"
#include "ipc/endpoint.hpp"
#include "run_program.hpp"
#include "running_daemon.hpp"
#include "scenario_file.hpp"

using namespace needlesteer;
using namespace std::chrono_literals;
using needlesteer::testing::kCtl;
using needlesteer::testing::run_program;
using needlesteer::testing::RunningDaemon;
using needlesteer::testing::TemporaryFolder;

namespace {

const std::filesystem::path kPki = TEST_PKI;             // the daemon's and its clients' CA
const std::filesystem::path kOtherPki = TEST_PKI_OTHER;  // another CA, same names and layout
// The test PKI's [daemon.security] layer, with the daemon's identity.
const std::filesystem::path kSecured = kPki / "daemon.toml";
// On the running daemon's coarse gel, the lock-step compliance (refreshed in the control thread
// every step, on one BLAS thread: no timing dependence): a run is a function of the setpoints its
// cycles see (a BLAS pool of two made the last bits follow the machine's load). A
// straight 40 mm path at 10 Hz leaves each cycle time to receive its setpoint after the last
// cycle's command on a loaded machine (at 20 Hz, steps of up to 56 ms made a few cycles miss
// theirs).
const std::vector<std::string> kShort = {
    "compliance.refresh_every_steps=1", "run.rate_Hz=10",
    "trajectory.points_m=[[0.04, 0.03, 0.10], [0.04, 0.03, 0.06]]"};

// The PKI's identity `name`, as needlectl --security PKI --identity NAME takes it, but without the
// revocation list: a client of the test checks no peer against it.
ipc::SecurityFiles identity(const std::filesystem::path& pki, const std::string& name) {
  ipc::SecurityFiles files = ipc::pki_folder_files(pki, name);
  files.crl.clear();
  return files;
}

// The test's own participants: loopback, the daemon's domain, with `security` (none: empty).
ipc::DdsSettings settings(std::uint32_t domain, const ipc::SecurityFiles& security = {}) {
  ipc::DdsSettings s = testing::client_settings(domain);
  s.config = ipc::with_security(s.config, security);
  return s;
}

bool stepping(std::uint8_t state) { return state == 2 || state == 3; }  // APPROACH, INSERTING

// What a lock-step insertion ended with: the daemon's last status, and how many stepping cycles
// used a setpoint they were not meant to (0: each cycle saw exactly its own setpoint).
struct LockStepRun {
  ipc::Status last{};
  int stepped = 0;
  int repeats = 0;
};

// Drives an insertion in lock-step with the daemon's cycles: the setpoint k + 1 (c = k dc) is
// sent when the command of the cycle that used setpoint k arrives, so every cycle's c is a
// function of the cycle's index alone, not of the wall clock (needlectl insert's ramp is).
class LockStepDriver {
 public:
  explicit LockStepDriver(const ipc::DdsSettings& s)
      : participant_(s),
        setpoint_(participant_),
        command_(participant_),
        commands_(participant_),
        status_(participant_) {}

  LockStepRun run(double dc) {
    const auto until = std::chrono::steady_clock::now() + 10s;
    while (setpoint_.matched_readers() == 0 || command_.matched_readers() == 0 ||
           commands_.matched_writers() == 0) {
      REQUIRE(std::chrono::steady_clock::now() < until);
      std::this_thread::sleep_for(5ms);
    }
    send_setpoint(0.0);
    ipc::Command start{};
    start.action = static_cast<std::uint8_t>(ipc::Action::start);
    command_.write(start);
    LockStepRun result;
    const auto give_up = std::chrono::steady_clock::now() + 120s;
    while (result.last.state != 5 && result.last.state != 6) {  // DONE, FAULT
      REQUIRE(std::chrono::steady_clock::now() < give_up);
      commands_.take_each([&](const ipc::JointCommand& c) { answer(c, dc, result); });
      status_.wait_newest(result.last, 1ms);
    }
    return result;
  }

 private:
  void answer(const ipc::JointCommand& command, double dc, LockStepRun& result) {
    if (!stepping(command.state)) {
      return;
    }
    ++result.stepped;
    if (command.setpoint_sequence_number != sequence_) {
      ++result.repeats;
      return;
    }
    send_setpoint(std::min(1.0, sequence_ * dc));
  }

  void send_setpoint(double c) {
    ipc::Setpoint setpoint{};
    setpoint.sequence_number = ++sequence_;
    setpoint.progress = c;
    setpoint_.write(setpoint);
  }

  ipc::Participant participant_;
  ipc::Writer<ipc::Setpoint> setpoint_;
  ipc::Writer<ipc::Command> command_;
  ipc::Reader<ipc::JointCommand> commands_;
  ipc::Reader<ipc::Status> status_;
  std::uint32_t sequence_ = 0;
};

LockStepRun lock_step_insertion(bool secured) {
  const TemporaryFolder folder;
  RunningDaemon daemon(folder, kShort, secured ? kSecured : std::filesystem::path());
  REQUIRE(daemon.wait_for("READY=1", 60s));
  LockStepRun run = LockStepDriver(settings(daemon.domain, secured ? identity(kPki, "client")
                                                                   : ipc::SecurityFiles{}))
                        .run(0.005);  // 200 steps of 0.2 mm: 20 s
  CHECK(daemon.process.terminate() == 0);
  if (secured) {
    CHECK(testing::wait_for_text(daemon.log, "DDS Security on", 1s));
  }
  return run;
}

// A run in which every stepping cycle saw its own setpoint: on a loaded machine a setpoint can
// come after the next cycle started, which then steps on the last one again (another run).
LockStepRun lock_step_insertion_without_repeats(bool secured) {
  LockStepRun run = lock_step_insertion(secured);
  for (int attempt = 1; attempt < 3 && run.repeats > 0; ++attempt) {
    std::cerr << run.repeats << " cycles missed their setpoint: once more\n";
    run = lock_step_insertion(secured);
  }
  return run;
}

}  // namespace

TEST_CASE("needlesteerd with DDS Security: a secured insertion gives the unsecured one's result",
          "[daemon][dds][security]") {
  const LockStepRun plain = lock_step_insertion_without_repeats(false);
  const LockStepRun secured = lock_step_insertion_without_repeats(true);
  std::ostringstream numbers;
  numbers << std::setprecision(17) << "mean / max / final (mm): plain "
          << plain.last.target_error_mean_m * 1e3 << " / " << plain.last.target_error_max_m * 1e3
          << " / " << plain.last.target_error_final_m * 1e3 << ", secured "
          << secured.last.target_error_mean_m * 1e3 << " / "
          << secured.last.target_error_max_m * 1e3 << " / "
          << secured.last.target_error_final_m * 1e3 << "; cycles " << plain.stepped << " / "
          << secured.stepped << ", repeated setpoints " << plain.repeats << " / " << secured.repeats
          << "; step p50 / p99 (ms): plain " << plain.last.step_time_p50_s * 1e3 << " / "
          << plain.last.step_time_p99_s * 1e3 << ", secured " << secured.last.step_time_p50_s * 1e3
          << " / " << secured.last.step_time_p99_s * 1e3;
  std::cerr << numbers.str() << '\n';
  INFO(numbers.str());
  REQUIRE(plain.last.state == 5);  // DONE
  REQUIRE(secured.last.state == 5);
  // Every stepping cycle saw its own setpoint, so both runs took the same steps: equal bits.
  REQUIRE(plain.repeats == 0);
  REQUIRE(secured.repeats == 0);
  CHECK(secured.last.tracked_cycles == plain.last.tracked_cycles);
  CHECK(secured.last.target_error_mean_m == plain.last.target_error_mean_m);
  CHECK(secured.last.target_error_max_m == plain.last.target_error_max_m);
  CHECK(secured.last.target_error_final_m == plain.last.target_error_final_m);
  CHECK(plain.last.target_error_mean_m < 1e-3);  // an insertion that followed the path
}

namespace {

// An intruder's participant on the daemon's domain for `window`: it writes a setpoint with a
// sequence number of its own and a start command every 20 ms; true when it got any status back.
bool intrude(std::uint32_t domain, const ipc::SecurityFiles& security, std::uint32_t sequence,
             std::chrono::milliseconds window) {
  const ipc::Participant intruder(settings(domain, security));
  ipc::Writer<ipc::Setpoint> setpoint(intruder);
  ipc::Writer<ipc::Command> command(intruder);
  ipc::Reader<ipc::Status> status(intruder);
  const auto until = std::chrono::steady_clock::now() + window;
  while (std::chrono::steady_clock::now() < until) {
    ipc::Setpoint c{};
    c.sequence_number = sequence;
    c.progress = 0.5;
    setpoint.write(c);
    ipc::Command start{};
    start.action = static_cast<std::uint8_t>(ipc::Action::start);
    command.write(start);
    std::this_thread::sleep_for(20ms);
  }
  ipc::Status seen{};
  return status.wait_newest(seen, 10ms) > 0 || setpoint.matched_readers() > 0;
}

// The daemon as a trusted client sees it: the newest status and joint command.
struct Seen {
  ipc::Status status{};
  ipc::JointCommand command{};
};

Seen look(std::uint32_t domain) {
  const ipc::Participant client(settings(domain, identity(kPki, "client")));
  ipc::Reader<ipc::Status> status(client);
  ipc::Reader<ipc::JointCommand> commands(client);
  Seen seen;
  REQUIRE(status.wait_newest(seen.status, 10s) == 1);
  REQUIRE(commands.wait_newest(seen.command, 10s) == 1);
  return seen;
}

// The PKI's identity `name` with a permissions document that gives it the client's grant (the
// inputs), signed by the other PKI's CA, which is also its permissions CA and governance signer.
ipc::SecurityFiles forged_permissions(const TemporaryFolder& folder, const std::string& name) {
  std::ifstream in(kPki / "permissions.xml");
  std::string xml((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string client = "<subject_name>CN=client,";
  REQUIRE(xml.find(client) != std::string::npos);
  xml.replace(xml.find(client), client.size(), "<subject_name>CN=" + name + ",");
  const std::filesystem::path forged = folder.path() / "forged.xml";
  std::ofstream(forged) << xml;
  const std::filesystem::path signed_forged = folder.path() / "forged.p7s";
  REQUIRE(run_program("openssl smime -sign -text -in " + forged.string() + " -out " +
                      signed_forged.string() + " -signer " + (kOtherPki / "ca.pem").string() +
                      " -inkey " + (kOtherPki / "ca_key.pem").string())
              .status == 0);
  ipc::SecurityFiles files = identity(kPki, name);
  files.permissions_ca = kOtherPki / "ca.pem";
  files.governance = kOtherPki / "governance.p7s";
  files.permissions = signed_forged;
  return files;
}

}  // namespace

TEST_CASE(
    "needlesteerd with DDS Security: participants without security, with another CA's or with "
    "a revoked certificate reach nothing",
    "[daemon][dds][security]") {
  const TemporaryFolder folder;
  RunningDaemon daemon(folder, kShort, kSecured);
  REQUIRE(daemon.wait_for("READY=1", 60s));
  CHECK_FALSE(intrude(daemon.domain, {}, 4242, 1500ms));
  CHECK_FALSE(intrude(daemon.domain, identity(kOtherPki, "client"), 4343, 1500ms));
  // A client the CA signed and the permissions still grant, but whose certificate is in the
  // daemon's revocation list (daemon.security.crl).
  CHECK_FALSE(intrude(daemon.domain, identity(kPki, "revoked"), 4545, 1500ms));
  // An ordinary needlectl finds no daemon.
  CHECK(run_program(daemon.ctl("--timeout 1 status")).status == 1);
  const Seen after = look(daemon.domain);
  CHECK(after.status.state == 1);  // READY: not started
  CHECK(after.command.state == 1);
  CHECK(after.command.setpoint_sequence_number != 4242);
  CHECK(after.command.setpoint_sequence_number != 4343);
  CHECK(after.command.setpoint_sequence_number != 4545);
  // The same commands from the trusted client are taken (options after the subcommand too).
  const std::string secured = " --security " + kPki.string();
  REQUIRE(run_program(daemon.ctl("setpoint 0.01" + secured)).status == 0);
  const auto started = run_program(daemon.ctl("start" + secured));
  INFO(started.out << started.err);
  REQUIRE(started.status == 0);
  std::this_thread::sleep_for(200ms);
  CHECK(look(daemon.domain).status.state != 1);
  CHECK(daemon.process.terminate() == 0);
}

TEST_CASE(
    "needlesteerd with DDS Security: an identity the CA signed but granted only reading "
    "cannot write the inputs",
    "[daemon][dds][security]") {
  const TemporaryFolder folder;
  RunningDaemon daemon(folder, kShort, kSecured);
  REQUIRE(daemon.wait_for("READY=1", 60s));
  {
    const ipc::Participant observer(settings(daemon.domain, identity(kPki, "observer")));
    CHECK_THROWS_AS(ipc::Writer<ipc::Setpoint>(observer), ipc::DdsError);
    CHECK_THROWS_AS(ipc::Writer<ipc::Command>(observer), ipc::DdsError);
    CHECK_THROWS_AS(ipc::Writer<ipc::Trajectory>(observer), ipc::DdsError);
    CHECK_THROWS_AS(ipc::Writer<ipc::JointState>(observer), ipc::DdsError);
    // Authenticated: it reads the daemon's outputs.
    ipc::Reader<ipc::Status> status(observer);
    ipc::Status seen{};
    CHECK(status.wait_newest(seen, 10s) == 1);
    CHECK(seen.state == 1);
  }
  // Its own permissions document granting it the inputs, signed by another permissions CA: its
  // writers exist (its own plugin trusts that CA), but the daemon checks the document against its
  // permissions CA on discovery, and nothing reaches it.
  CHECK_FALSE(intrude(daemon.domain, forged_permissions(folder, "observer"), 4444, 1500ms));
  // needlectl with that identity: refused before anything is sent.
  const auto refused =
      run_program(daemon.ctl("--security " + kPki.string() + " --identity observer start"));
  CHECK(refused.status == 1);
  CHECK_THAT(refused.err,
             Catch::Matchers::Contains("rt/needlesteer/setpoint: Not Allowed By Security"));
  CHECK(look(daemon.domain).status.state == 1);  // still READY
  CHECK(daemon.process.terminate() == 0);
}

namespace {

// needlesteerd with the running daemon's arguments, on the test PKI's daemon.toml with `sets`
// (words of a shell): its exit status and stderr (a configuration error ends it before it serves;
// one that serves is stopped after 30 s: 124).
testing::ProgramResult secured_daemon(const std::vector<std::string>& sets) {
  std::string command = "timeout 30";
  for (const std::string& word :
       RunningDaemon::arguments(kSecured, sets, testing::test_dds_settings().domain_id)) {
    command += " " + word;
  }
  return run_program(command + " < /dev/null");
}

}  // namespace

TEST_CASE("needlesteerd with DDS Security: bad settings are configuration errors naming the key",
          "[daemon][security][config]") {
  SECTION("a missing file") {
    const auto r = secured_daemon({"daemon.security.governance=nowhere.p7s"});
    CHECK(r.status == 2);
    CHECK_THAT(r.err, Catch::Matchers::Contains("daemon.security.governance = \"nowhere.p7s\": "
                                                "no such file: " +
                                                (kPki / "nowhere.p7s").string()));
  }
  SECTION("some files but not all") {
    const auto r = secured_daemon({"'daemon.security.permissions=\"\"'"});
    CHECK(r.status == 2);
    CHECK_THAT(r.err, Catch::Matchers::Contains("daemon.security.permissions = \"\": DDS "
                                                "Security needs all six files"));
  }
  SECTION("a private key that is not the certificate's") {
    const auto r = secured_daemon({"daemon.security.private_key=client_key.pem"});
    CHECK(r.status == 2);
    CHECK_THAT(r.err, Catch::Matchers::Contains("daemon.security: private_key " +
                                                (kPki / "client_key.pem").string() +
                                                " is not the key of identity_certificate " +
                                                (kPki / "daemon.pem").string()));
  }
  SECTION("a certificate another CA signed") {
    const auto r = secured_daemon(
        {"daemon.security.identity_certificate=" + (kOtherPki / "daemon.pem").string(),
         "daemon.security.private_key=" + (kOtherPki / "daemon_key.pem").string()});
    CHECK(r.status == 2);
    CHECK_THAT(r.err, Catch::Matchers::Contains("does not verify against identity_ca " +
                                                (kPki / "ca.pem").string()));
  }
  SECTION("a revoked certificate") {
    const auto r = secured_daemon({"daemon.security.identity_certificate=revoked.pem",
                                   "daemon.security.private_key=revoked_key.pem"});
    CHECK(r.status == 2);
    CHECK_THAT(r.err,
               Catch::Matchers::Contains("revoked.pem does not verify against identity_ca " +
                                         (kPki / "ca.pem").string() + ": certificate revoked"));
  }
  SECTION("a permissions document another CA signed") {
    const auto r =
        secured_daemon({"daemon.security.permissions=" + (kOtherPki / "permissions.p7s").string()});
    CHECK(r.status == 2);
    CHECK_THAT(r.err, Catch::Matchers::Contains("daemon.security: Cyclone DDS refused the "
                                                "participant"));
  }
  SECTION("needlectl: a folder without the identity, a missing file") {
    const auto no_identity =
        run_program(kCtl + " status --security " + kPki.string() + " --identity nobody");
    CHECK(no_identity.status == 2);
    CHECK_THAT(no_identity.err,
               Catch::Matchers::Contains("no such file: " + (kPki / "nobody.pem").string()));
    const auto missing = run_program(kCtl + " --governance /nonexistent/governance.p7s status");
    CHECK(missing.status == 2);
    CHECK_THAT(missing.err, Catch::Matchers::Contains("/nonexistent/governance.p7s"));
  }
}

TEST_CASE("DDS Security settings compose with a configuration as one more fragment",
          "[ipc][security]") {
  CHECK(ipc::with_security("file:///etc/a.xml", {}) == "file:///etc/a.xml");
  const std::string composed = ipc::with_security("file:///etc/a.xml", identity(kPki, "client"));
  CHECK_THAT(composed, Catch::Matchers::StartsWith("file:///etc/a.xml,<CycloneDDS>"));
  CHECK_THAT(composed,
             Catch::Matchers::Contains("<IdentityCertificate>file:" +
                                       (kPki / "client.pem").string() + "</IdentityCertificate>"));
  CHECK(ipc::identity_problem(identity(kPki, "client")).empty());
  ipc::SecurityFiles swapped = identity(kPki, "client");
  swapped.private_key = kPki / "observer_key.pem";
  CHECK_THAT(ipc::identity_problem(swapped), Catch::Matchers::Contains("is not the key of"));
}
