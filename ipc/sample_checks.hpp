#pragma once
// What the daemon's DDS reader refuses (ARCHITECTURE.md section 5c: every input is checked where
// it enters): a sample that is not finite, or out of its range. A refused sample changes nothing
// (the newest accepted one stays); the reason goes to the status topic (rejected_sample_reason).
// Pure functions of the sample's bytes, so that any bytes may be fed to them (the fuzz target).
#include "fem/sim/fault_text.hpp"
#include "ipc/topics.hpp"
#include "robot/joint_limits.hpp"

namespace needlesteer::ipc {

/// progress finite and in [0, 1].
bool accept_setpoint(const Setpoint& sample, fem::FaultText& reason);
/// action one of ipc::Action.
bool accept_command(const Command& sample, fem::FaultText& reason);
/// Every joint finite and inside the limits widened by tolerance_rad (a driver's measurement at
/// a limit may read a little past it; further, the driver or the robot is broken). `topic` names
/// where it came from in the reason (the measurements' checks take it too).
bool accept_joint_state(const JointState& sample, const robot::JointLimits& limits,
                        double tolerance_rad, fem::FaultText& reason,
                        const char* topic = "joint_state");
/// A tip tracker's reading: a stamp that is a wall-clock time (after the epoch, nanosec below
/// 1e9), the position finite and within kMaxMeasurementDistance_m of the world origin, the
/// direction finite and a unit vector within kUnitTolerance. Whether the stamp is recent, and the
/// reading plausible against the model, is the registration's to judge (a check here would need
/// the reader's clock: these are functions of the bytes alone).
bool accept_tip_measurement(const TipMeasurement& sample, fem::FaultText& reason,
                            const char* topic = "tip_measurement");
/// Tracked markers: the stamp as a tip's, count in [0, kMaxMarkers] and those positions finite
/// and within kMaxMeasurementDistance_m of the world origin.
bool accept_marker_measurement(const MarkerMeasurement& sample, fem::FaultText& reason,
                               const char* topic = "marker_measurement");

/// How far from the world origin a measured point may be (a robot cell is smaller).
inline constexpr double kMaxMeasurementDistance_m = 10.0;
/// How far from 1 a measured direction's length may be (a unit vector sent as doubles is within
/// 1e-15; one normalised in float within 1e-7).
inline constexpr double kUnitTolerance = 1e-3;

/// point_count in [2, kMaxTrajectoryPoints] and those points finite (the scenario's rules, inside
/// the gel and long enough, are the session loader's).
bool accept_trajectory(const Trajectory& sample, fem::FaultText& reason);

}  // namespace needlesteer::ipc
