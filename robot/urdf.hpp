#pragma once
// A URDF of the robot as the model has it (docs/DAEMON.md "From ROS 2"): the DH table's links as
// URDF joints and links, the robot's base in the world, the needle holder on the flange and the
// straight needle, in simple shapes, so that RViz draws the robot from a cell's /joint_states.
// Its forward kinematics is the model's (a test parses the URDF and checks it at five poses).
#include <array>
#include <string>

#include <Eigen/Geometry>

#include "robot/serial_chain.hpp"

namespace needlesteer::robot {

struct UrdfDescription {
  std::string robot_name = "needlesteer_robot";
  std::string world_frame = "world";  ///< the root link, W
  std::array<std::string, kJointCount> joint_names;
  Eigen::Isometry3d X_WR = Eigen::Isometry3d::Identity();  ///< robot base in the world
  Eigen::Isometry3d X_EB = Eigen::Isometry3d::Identity();  ///< needle base in the flange
  double needle_length_m = 0.0;
  double needle_radius_m = 0.0;
};

/// The URDF: links world, base_link, link_1 ... link_6, flange, needle_holder (the needle's base
/// B at X_EB) and needle_end (the straight needle's end); the chain's joints (revolute, about z,
/// with its position and speed limits) named as `description` names them, the rest fixed. Joint
/// i's origin holds DH link i-1's constant part and link i's theta offset, so that link_i's frame
/// is DH frame i. (The model's own needle base and bent needle's tip are needlesteerd's /tf
/// frames, which these names leave free.)
std::string urdf_of(const SerialChain& chain, const UrdfDescription& description);

}  // namespace needlesteer::robot
