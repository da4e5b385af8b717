#include "robot/urdf.hpp"

#include <cstdio>
#include <sstream>

namespace needlesteer::robot {

namespace {

constexpr double kLinkRadius_m = 0.03;

std::string number(double value) {
  std::array<char, 32> text{};
  std::snprintf(text.data(), text.size(), "%.17g", value);
  return text.data();
}

// <origin xyz rpy> of a pose: URDF's rpy is R = Rot_z(yaw) Rot_y(pitch) Rot_x(roll), as
// rotation_from_rpy.
std::string origin(const Eigen::Isometry3d& X) {
  const Eigen::Vector3d ypr = X.linear().eulerAngles(2, 1, 0);
  const Eigen::Vector3d p = X.translation();
  return "<origin xyz=\"" + number(p.x()) + " " + number(p.y()) + " " + number(p.z()) +
         "\" rpy=\"" + number(ypr[2]) + " " + number(ypr[1]) + " " + number(ypr[0]) + "\"/>";
}

// A cylinder's visual from the link frame's origin to `end` (in the link frame).
std::string segment(const Eigen::Vector3d& end, double radius_m) {
  const double length_m = end.norm();
  if (length_m < 1e-9) {
    return "";
  }
  // The cylinder's axis is its z: turned onto the segment, centred on it.
  const Eigen::Quaterniond turn = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), end);
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = turn.toRotationMatrix();
  X.translation() = end / 2.0;
  return "    <visual>" + origin(X) + "<geometry><cylinder radius=\"" + number(radius_m) +
         "\" length=\"" + number(length_m) + "\"/></geometry></visual>\n";
}

// DH link i's constant part, after its joint's rotation: Trans_z(d) Trans_x(a) Rot_x(alpha).
Eigen::Isometry3d dh_constant(const DhLink& link) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(link.a_m, 0.0, link.d_m);
  X.linear() = Eigen::AngleAxisd(link.alpha_rad, Eigen::Vector3d::UnitX()).toRotationMatrix();
  return X;
}

Eigen::Isometry3d rot_z(double angle_rad) {
  return Eigen::Isometry3d(Eigen::AngleAxisd(angle_rad, Eigen::Vector3d::UnitZ()));
}

void fixed_joint(std::ostringstream& out, const std::string& name, const std::string& parent,
                 const std::string& child, const Eigen::Isometry3d& X) {
  out << "  <joint name=\"" << name << "\" type=\"fixed\">\n    " << origin(X)
      << "\n    <parent link=\"" << parent << "\"/>\n    <child link=\"" << child
      << "\"/>\n  </joint>\n";
}

void revolute_joint(std::ostringstream& out, const std::string& name, const std::string& parent,
                    const std::string& child, const Eigen::Isometry3d& X, const JointLimits& limits,
                    int i) {
  out << "  <joint name=\"" << name << "\" type=\"revolute\">\n    " << origin(X)
      << "\n    <parent link=\"" << parent << "\"/>\n    <child link=\"" << child
      << "\"/>\n    <axis xyz=\"0 0 1\"/>\n    <limit lower=\"" << number(limits.lower_rad[i])
      << "\" upper=\"" << number(limits.upper_rad[i]) << "\" velocity=\""
      << number(limits.speed_max_rad_s[i]) << "\" effort=\"0\"/>\n  </joint>\n";
}

}  // namespace

std::string urdf_of(const SerialChain& chain, const UrdfDescription& description) {
  std::ostringstream out;
  out << "<?xml version=\"1.0\"?>\n"
      << "<!-- The robot as needlesteer's model has it: the scenario's DH table (link_i is DH "
         "frame i), base pose and needle. Joint efforts are not published: 0. -->\n"
      << "<robot name=\"" << description.robot_name << "\">\n"
      << "  <link name=\"" << description.world_frame << "\"/>\n";
  fixed_joint(out, "base_joint", description.world_frame, "base_link", description.X_WR);
  std::string parent = "base_link";
  // Before joint i: DH link i-1's constant part (none before the first), then link i's offset.
  Eigen::Isometry3d before = Eigen::Isometry3d::Identity();
  for (int i = 0; i < kJointCount; ++i) {
    const DhLink& link = chain.links()[static_cast<std::size_t>(i)];
    out << "  <link name=\"" << parent << "\">\n"
        << segment(before.translation(), kLinkRadius_m) << "  </link>\n";
    const std::string child = "link_" + std::to_string(i + 1);
    revolute_joint(out, description.joint_names[static_cast<std::size_t>(i)], parent, child,
                   before * rot_z(link.theta_offset_rad), chain.limits(), i);
    parent = child;
    before = dh_constant(link);
  }
  out << "  <link name=\"" << parent << "\">\n"
      << segment(before.translation(), kLinkRadius_m) << "  </link>\n";
  fixed_joint(out, "flange_joint", parent, "flange", before);
  out << "  <link name=\"flange\">\n"
      << segment(description.X_EB.translation(), kLinkRadius_m / 2) << "  </link>\n";
  fixed_joint(out, "needle_holder_joint", "flange", "needle_holder", description.X_EB);
  const Eigen::Vector3d needle = Eigen::Vector3d::UnitZ() * description.needle_length_m;
  out << "  <link name=\"needle_holder\">\n"
      << segment(needle, description.needle_radius_m) << "  </link>\n";
  Eigen::Isometry3d X_BTip = Eigen::Isometry3d::Identity();
  X_BTip.translation() = needle;
  fixed_joint(out, "needle_end_joint", "needle_holder", "needle_end", X_BTip);
  out << "  <link name=\"needle_end\"/>\n</robot>\n";
  return out.str();
}

}  // namespace needlesteer::robot
