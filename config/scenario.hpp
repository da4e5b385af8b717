#pragma once
// The typed scenario: every value of a scenario file, validated and in SI units (the loader turns
// *_deg keys into radians). Every value is read from the scenario's layers over the built-in
// default, config/scenarios/simple.toml, the one place a default is written: the zeros below only
// value-initialise. Frames follow ARCHITECTURE.md section 7:
//   W world, R robot base, E robot flange, B needle base, G gel rest frame.
#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "config/dds_security_files.hpp"
#include "fem/constraint/constraint_space.hpp"
#include "fem/sim/insertion_parameters.hpp"
#include "robot/inverse_kinematics.hpp"
#include "robot/serial_chain.hpp"

namespace needlesteer::config {

/// An axis-aligned box of the gel rest frame whose nodes are held fixed (Dirichlet conditions),
/// on the components marked true (x, y, z).
struct FixedRegion {
  Eigen::AlignedBox3d box_G_m;
  std::array<bool, 3> components{true, true, true};
};

struct GelConfig {
  std::filesystem::path mesh_file;                   ///< empty: a box of size_m, generated
  Eigen::Vector3d size_m = Eigen::Vector3d::Zero();  ///< box [0, size] in G
  Eigen::Isometry3d X_WG = Eigen::Isometry3d::Identity();
  int target_nodes = 0;
  double young_modulus_Pa = 0.0;
  double poisson_ratio = 0.0;
  std::vector<FixedRegion> fixed;
  /// Material points of the gel that carry tracked markers, at rest in G (the plant measures them,
  /// the controller registers its model to them: feedback.mode = "tip_and_markers").
  std::vector<Eigen::Vector3d> markers_G_m;

  [[nodiscard]] bool is_box() const { return mesh_file.empty(); }
};

/// The needle's section is fem's own parameter struct (fem/sim/insertion_parameters.hpp).
using NeedleConfig = fem::NeedleParameters;
/// The most beams a needle may have (needle.elements).
inline constexpr int kMaxNeedleElements = 1000;

struct RobotConfig {
  robot::SerialChain chain = robot::SerialChain::rv1a();
  Eigen::Isometry3d X_WR = Eigen::Isometry3d::Identity();  ///< robot base in world
  Eigen::Isometry3d X_EB =
      Eigen::Isometry3d::Identity();  ///< needle base in flange; needle along +z_B
  robot::JointVector start_q_hint_rad = robot::JointVector::Zero();
};

/// Needle-gel interaction (ARCHITECTURE.md section 1), fem's own parameter struct.
using InteractionConfig = fem::InteractionParameters;

/// How the Jacobian of eq. (14) is differenced: forward (the paper: 6 constraint solves) or central
/// (12: second-order accurate, docs/controller.md).
enum class FiniteDifferences { forward, central };

/// Inverse controller (paper section IV).
struct ControllerConfig {
  FiniteDifferences differences = FiniteDifferences::central;
  double dq_rad = 0.0;          ///< finite-difference joint perturbation of eq. (14)
  double blend_depth_m = 0.0;   ///< d: depth over which theta1 hands over to theta2
  double tolerance_m = 0.0;     ///< epsilon: tip error below which no correction is made
  double angle_weight_m = 0.0;  ///< weight of the angle row of T against the tip error (m/rad)
  double lookahead_m = 0.0;     ///< L: the tip rows of T are read a distance L ahead of the tip
  /// L_p: where the path within L_p ahead bends more sharply than the needle can (elastically),
  /// the tip rows aim at the path's point L_p ahead instead (pure pursuit; 0: never).
  double pursuit_m = 0.0;
  double damping = 0.0;         ///< damping of the pseudo-inverse (m^2 on the normal matrix)
  double step_smoothing = 0.0;  ///< mu: the step's change from the last one's cost (m^2)
  double max_joint_step_rad = 0.0;
  /// The steps keep the needle's bending stress below this fraction of needle.yield_stress_Pa.
  double max_needle_stress_ratio = 0.0;
};

struct TrajectoryConfig {
  std::vector<Eigen::Vector3d> points_G_m;  ///< the waypoints, in the gel rest frame
  /// The path the programs follow: the spline through the waypoints sampled every
  /// kPathSampleSpacing_m (config/path_spline.hpp), in G. Made once, when the scenario is read.
  std::vector<Eigen::Vector3d> path_G_m;
  /// Where points_m came from (file:line, or the built-in default), for the start pose's message.
  std::string source;
};

/// A rigid spherical obstacle (an inclusion to avoid), carried by the gel.
struct Obstacle {
  Eigen::Vector3d center_G_m = Eigen::Vector3d::Zero();
  double radius_m = 0.0;
};

enum class ComplianceMode { sync, async };

struct ComplianceConfig {
  ComplianceMode mode = ComplianceMode::sync;
  int refresh_every_steps = 0;  ///< async: 0 runs the worker freely, N > 0 lock-steps every N
  /// Free-running worker: the insertion's progress slows once the tip has moved half this far
  /// (m) from where it was in the linearised state, and HOLDs (the robot stands) at this distance,
  /// until a fresher linearisation arrives: a slow worker slows the insertion to its pace.
  double hold_distance_m = 0.0;
  /// Free-running worker: FAULT past this age (s), or past kFaultRefreshes of the worker's own
  /// refresh time when that is longer: the worker stopped, not merely slow.
  double max_age_s = 0.0;
  /// The threads of the factorisations' BLAS: the free-running worker's, an offline run's and
  /// the plant process's; 0: the hardware threads less one, the control thread's
  /// (runtime/thread_pools.hpp).
  int worker_threads = 0;
};

/// A knot of a piecewise-linear function of time.
struct Knot {
  double t_s = 0.0;
  double value = 0.0;
};

struct RunConfig {
  double rate_Hz = 0.0;
  double setpoint_speed_per_s = 0.0;  ///< dc/dt when no schedule is given
  std::vector<Knot>
      setpoint_schedule;  ///< piecewise-linear progress c(t) in [0, 1]; empty: the speed
  /// The setpoint's changes are followed at most this fast (runtime/progress_limiter.hpp).
  double max_progress_rate_per_s = 0.0;
  double start_standoff_m = 0.0;  ///< tip distance in front of the entry point at the start
  std::filesystem::path output_dir;
  bool write_vtk = false;
};

/// `needlesteer run --controller replay`: the robot follows a given joint motion.
struct ReplayConfig {
  std::filesystem::path joints_file;  ///< CSV with t_s and q1_rad..q6_rad columns; empty: push
  /// Piecewise-linear advance (m) of the needle base along the needle's axis from the start
  /// pose against time, by inverse kinematics (retraction where it decreases).
  std::vector<Knot> push;
};

enum class LoadTarget { needle_node, gel_node, gel_region };

/// A dead point load of the equilibrium solve: on one needle node (index, negative from the tip:
/// -1 is the tip), one gel node, or spread equally over the gel nodes in a box of G.
struct PointLoad {
  LoadTarget target = LoadTarget::needle_node;
  int node = -1;
  Eigen::AlignedBox3d region_G_m;
  Eigen::Vector3d force_W_N = Eigen::Vector3d::Zero();  ///< in the world frame
};

struct LoadConfig {
  /// Dead load on the needle tip along x of the needle base frame B, as alpha = P L^2 / (E I)
  /// (the elastica parameter of validation.md section 1).
  double alpha = 0.0;
  std::vector<PointLoad> points;
};

enum class Bodies { needle, gel, both };

/// The static equilibrium solve (needlesteer equilibrium).
struct EquilibriumConfig {
  Bodies bodies = Bodies::both;
  int load_steps = 0;
  int max_iterations = 0;  ///< Newton iterations per load step
  double residual_tolerance_N = 0.0;
};

/// The robot's start configuration (config/start_pose.hpp): the needle tip a standoff in front
/// of the entry point, along the path's first tangent. Not part of the scenario: solved by inverse
/// kinematics where an insertion is set up (require_reachable_start).
struct StartPose {
  Eigen::Vector3d p_WEntry = Eigen::Vector3d::Zero();  ///< entry point on the gel surface
  Eigen::Vector3d u_WPath = Eigen::Vector3d::UnitZ();  ///< first tangent of the path
  Eigen::Vector3d p_RTipTarget = Eigen::Vector3d::Zero();
  robot::IkResult ik;
  Eigen::Isometry3d X_RE = Eigen::Isometry3d::Identity();    ///< flange, as reached
  Eigen::Isometry3d X_RB = Eigen::Isometry3d::Identity();    ///< needle base, as reached
  Eigen::Isometry3d X_RTip = Eigen::Isometry3d::Identity();  ///< needle tip (straight needle)
};

/// What the controller does with the plant's measurements (docs/controller.md, "Closed loop").
enum class FeedbackMode {
  none,             ///< open loop: the joint state only
  tip,              ///< the tracked tip registers the model every cycle
  tip_and_markers,  ///< the tracked gel markers as well
};

/// The controller's side of the closed loop: how it weighs and checks the measurements.
struct FeedbackConfig {
  FeedbackMode mode = FeedbackMode::none;
  double tip_noise_rms_m = 0.0;     ///< the tracker's noise it assumes (RMS of the 3D error)
  double marker_noise_rms_m = 0.0;  ///< the same for the gel markers
  /// How fast the true positions may drift from the model's prediction (RMS, m per sqrt(s)):
  /// with the noise, it sets the registration's gain (fem/inverse/registration.hpp).
  double model_drift_m_per_sqrt_s = 0.0;
  double max_age_s = 0.0;  ///< HOLD while the newest accepted tip measurement is older
  /// A measurement that jumps this far beyond the model's motion is refused (counted).
  double outlier_jump_m = 0.0;
  /// tip_and_markers: the gel's stiffness estimated online from the markers' registration forces,
  /// by at most this relative change per step (0: not estimated; docs/controller.md).
  double stiffness_adaptation_rate = 0.0;
};

/// One simulated sensor of the plant: a reading every 1 / rate_Hz, describing the state latency_s
/// earlier (its time stamp says when), with Gaussian noise and random dropouts.
struct SensorConfig {
  double rate_Hz = 0.0;  ///< 0: no such sensor
  double latency_s = 0.0;
  double noise_rms_m = 0.0;  ///< RMS of the 3D position error (sigma = noise / sqrt(3) per axis)
  double dropout_probability = 0.0;
  [[nodiscard]] bool enabled() const { return rate_Hz > 0.0; }
};

/// Most gel markers a plant tracks (the DDS sample is fixed-size).
inline constexpr int kMaxMarkers = fem::kMaxMarkers;

/// When the scenario is a plant (needlesteer plant, needlesteer run --plant): the robot driver and
/// the sensors of a real cell, simulated.
struct PlantConfig {
  std::uint64_t seed = 0;        ///< of every noise and dropout
  double joint_lag_s = 0.0;      ///< the driver follows joint_command with this first-order lag
  double joint_noise_rad = 0.0;  ///< encoder noise on joint_state (RMS per joint)
  SensorConfig tip_tracker;
  double tip_axis_noise_rad = 0.0;  ///< RMS of the tracked axis direction's angle error
  SensorConfig markers;             ///< of gel.markers_m
};

/// needlesteerd, the real-time daemon (docs/DAEMON.md). Its rate is run.rate_Hz.
struct DaemonConfig {
  double setpoint_max_age_s = 0.0;  ///< HOLD while the newest setpoint is older than this
  /// Once a robot driver publishes joint states: a FAULT while inserting when the newest is older.
  double joint_state_max_age_s = 0.0;
  double max_joint_deviation_rad = 0.0;  ///< FAULT when a measured joint is this far from command
  double status_rate_Hz = 0.0;           ///< rate of the status topic
  int max_consecutive_overruns = 0;      ///< FAULT after this many overruns in a row; 0: never
  int realtime_priority = 0;             ///< SCHED_FIFO priority of the control thread; 0: ordinary
  /// needlesteerd: SCHED_FIFO priority of the compliance worker and its BLAS pool, below
  /// realtime_priority; 0: ordinary (runtime/thread_pools.hpp, daemon/session_loader.cpp).
  int worker_realtime_priority = 0;
  int cpu = -1;              ///< CPU the control thread is pinned to; -1: any
  bool lock_memory = false;  ///< mlockall(MCL_CURRENT | MCL_FUTURE) at start-up
  /// The DDS domain: dds_domain, or the value of the environment variable dds_domain_variable
  /// names when it is set (ROS 2's ROS_DOMAIN_ID), read when the scenario is.
  int dds_domain = 0;
  std::string dds_domain_variable;  ///< "": none
  /// Cyclone DDS configuration file; empty: the built-in loopback one (config/dds/loopback.xml).
  std::filesystem::path dds_config_file;
  /// The network interface DDS traffic takes: datagrams that came in on another (loopback aside)
  /// are dropped (ipc/interface_filter.hpp), and a configuration file names it as
  /// ${NEEDLESTEER_DDS_INTERFACE}; "": every interface, as Cyclone binds.
  std::string dds_interface = "lo";
  // The guards of docs/SAFETY.md.
  std::string robot_namespace;           ///< in every topic's name (ipc/participant.hpp); "": none
  double approach_speed_fraction = 0.0;  ///< of the joint speed and acceleration limits
  double done_tolerance_m = 0.0;         ///< DONE: the tip this close to the path's end; else FAULT
  /// A robot driver is expected on joint_state: no joint command until its samples agreed on the
  /// robot's pose, and no START before (docs/SAFETY.md rule 9).
  bool expect_robot_driver = false;
  /// No joint command and no operator action taken before the loop has run this long: DDS
  /// discovery's time to show another controller of the robot (docs/SAFETY.md rule 6).
  double discovery_wait_s = 0.0;
  DdsSecurityFiles security;  ///< all empty (no DDS Security), or all six existing files
};

/// How needlesteerd's joint command reaches a ros2_control robot (docs/DAEMON.md "From ROS 2").
enum class CommandInterface {
  forward_position,  ///< std_msgs/Float64MultiArray to a forward_position_controller
  joint_trajectory,  ///< a one-point trajectory_msgs/JointTrajectory to a
                     ///< joint_trajectory_controller
  none,              ///< no standard command (the native joint_command only)
};

/// The ROS 2 topics' names, as ROS 2 writes them ("joint_states", relative: in
/// daemon.robot_namespace; "/tf", absolute); "": that endpoint is off.
struct Ros2Topics {
  std::string joint_states;               ///< in: sensor_msgs/JointState
  std::string forward_position_commands;  ///< out: std_msgs/Float64MultiArray
  std::string joint_trajectory;           ///< out: trajectory_msgs/JointTrajectory
  std::string tip_pose;           ///< in (a closed loop, feedback.mode): geometry_msgs/PoseStamped
  std::string gel_markers;        ///< in (feedback.mode "tip_and_markers"): geometry_msgs/PoseArray
  std::string planned_path;       ///< in: nav_msgs/Path in the gel frame, a new trajectory
  std::string robot_description;  ///< out, once (transient local): std_msgs/String, the URDF
  std::string diagnostics;        ///< out, 1 Hz: diagnostic_msgs/DiagnosticArray
  std::string tf;                 ///< out, every cycle: the needle's base and tip, the target
  std::string tf_static;          ///< out, once (transient local): the gel (again when registered)
  std::string markers;            ///< out, a few Hz: visualization_msgs/MarkerArray, the live view
  std::string path;               ///< out, a few Hz: nav_msgs/Path, the path as the gel carries it
};

/// The tf2 frame ids needlesteerd knows.
struct Ros2Frames {
  std::string world;        ///< W
  std::string gel;          ///< G, the gel as registered (gel.X_WG)
  std::string needle_base;  ///< B, where the joint command puts it
  std::string needle_tip;   ///< the model's tip (the needle base's orientation)
  std::string target;       ///< the path's point the tip is steered to
};

/// needlesteerd's standard ROS 2 endpoints, beside its own (docs/DAEMON.md "From ROS 2").
struct Ros2Config {
  bool enabled = true;
  std::array<std::string, 6> joint_names;  ///< the robot's six, in its order (q1 to q6)
  CommandInterface command_interface = CommandInterface::forward_position;
  Ros2Topics topics;
  Ros2Frames frames;
};

struct Scenario {
  std::string source;  ///< the file it came from, or the built-in default
  GelConfig gel;
  NeedleConfig needle;
  RobotConfig robot;
  InteractionConfig interaction;
  ControllerConfig controller;
  TrajectoryConfig trajectory;
  std::vector<Obstacle> obstacles;
  ComplianceConfig compliance;
  RunConfig run;
  ReplayConfig replay;
  LoadConfig load;
  EquilibriumConfig equilibrium;
  DaemonConfig daemon;
  FeedbackConfig feedback;
  PlantConfig plant;
  Ros2Config ros2;
};

}  // namespace needlesteer::config
