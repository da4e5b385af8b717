#pragma once
// When the daemon may command the robot (docs/SAFETY.md rules 6 and 9): not before DDS discovery
// has had daemon.discovery_wait_s to show another controller of the robot (until then the
// operator's actions wait in their queue), and, with daemon.expect_robot_driver, not before the
// driver's joint states agreed on the robot's pose (MeasuredRobot::pose_known; START is refused
// until then); never while another controller commands the robot. Real-time safe.
#include <cstdint>

namespace needlesteer::daemon {

class StartupGate {
 public:
  StartupGate(double discovery_wait_s, bool expect_robot_driver)
      : discovery_wait_ns_(static_cast<std::int64_t>(discovery_wait_s * 1e9)),
        expect_robot_driver_(expect_robot_driver) {}

  /// At the start of every cycle: the first one starts the discovery wait.
  void begin_cycle(std::int64_t now_ns);
  /// Discovery has had its time: the operator's actions are taken.
  [[nodiscard]] bool discovery_over() const { return now_ns_ >= discovery_end_ns_; }
  /// START may be taken (with a driver expected: its pose is known).
  [[nodiscard]] bool may_start(bool pose_known) const {
    return !expect_robot_driver_ || pose_known;
  }
  /// This cycle's command may be sent.
  [[nodiscard]] bool commanding(bool pose_known, int other_controllers) const {
    return other_controllers == 0 && discovery_over() && may_start(pose_known);
  }
  /// Why no command is sent yet (static text), or nullptr.
  [[nodiscard]] const char* waiting_reason(bool pose_known) const;

  /// After each cycle's write: whether a command has ever been sent.
  void sent(bool commanded) { commanded_ = commanded_ || commanded; }
  [[nodiscard]] bool commanded() const { return commanded_; }
  /// A START was taken: from now on the robot's pose is this daemon's doing (a needle in the gel
  /// after its DONE is no interrupted insertion).
  void started() { inserted_ = true; }
  /// No insertion of this daemon's yet: a needle found in the gel is another run's, interrupted.
  [[nodiscard]] bool pose_inherited() const { return !inserted_; }

 private:
  std::int64_t discovery_wait_ns_;
  std::int64_t discovery_end_ns_ = 0;  ///< the first cycle's start plus the wait
  std::int64_t now_ns_ = 0;
  bool expect_robot_driver_;
  bool started_ = false;
  bool commanded_ = false;
  bool inserted_ = false;
};

}  // namespace needlesteer::daemon
