#include "config/daemon_reader.hpp"

#include <cstdlib>
#include <regex>
#include <string>

#include "config/layers.hpp"
#include "config/ros_name.hpp"

namespace needlesteer::config {

namespace {

// The guards of docs/SAFETY.md: the robot's topics, the approach, DONE (the progress rate is
// run's: it limits every insertion).
void read_daemon_safety(TableReader& table, DaemonConfig& daemon) {
  daemon.robot_namespace = table.text("robot_namespace");
  if (const std::string error = ros_namespace_error(daemon.robot_namespace); !error.empty()) {
    table.fail("robot_namespace", "\"" + daemon.robot_namespace + "\": " + error);
  }
  daemon.approach_speed_fraction =
      table.number("approach_speed_fraction", Range::left_closed(0.0, 1.0));
  table.moved("max_progress_rate_per_s", "run.max_progress_rate_per_s");
  daemon.done_tolerance_m = table.number("done_tolerance_m", Range::left_closed(0.0, 0.1));
  daemon.expect_robot_driver = table.boolean("expect_robot_driver");
  daemon.discovery_wait_s = table.number("discovery_wait_s", Range::closed(0.0, 60.0));
}

// Below the control thread's: a worker that could preempt it would delay the control step by a
// whole refresh.
void read_worker_priority(TableReader& table, DaemonConfig& daemon) {
  daemon.worker_realtime_priority = table.integer("worker_realtime_priority", Range::closed(0, 98));
  const int control = daemon.realtime_priority;
  if (daemon.worker_realtime_priority > 0 && daemon.worker_realtime_priority >= control) {
    table.fail("worker_realtime_priority",
               "the compliance worker must be below the control thread's "
               "daemon.realtime_priority = " +
                   std::to_string(control) + " (allowed: 0" +
                   (control > 1 ? ", or 1 to " + std::to_string(control - 1) : std::string()) +
                   ")");
  }
}

// All six files or none (none: no DDS Security).
DdsSecurityFiles read_security(TableReader table, const std::filesystem::path& base_dir) {
  DdsSecurityFiles security;
  for (const auto& [key, path] : kDdsSecurityFiles) {
    security.*path = table.existing_file(key, base_dir);
  }
  if (const std::string_view missing = first_missing(security); !missing.empty()) {
    table.fail(missing,
               "DDS Security needs all six files of daemon.security, or none (no security)");
  }
  security.crl = table.existing_file("crl", base_dir);
  if (!security.enabled() && !security.crl.empty()) {
    table.fail("crl", "a revocation list needs the six files of daemon.security");
  }
  table.finish();
  return security;
}

// The domain from the environment when dds_domain_variable names a variable that is set (a ROS 2
// network's ROS_DOMAIN_ID), so that the daemon and every node of the network meet.
void read_dds_domain_variable(TableReader& table, DaemonConfig& daemon) {
  daemon.dds_domain_variable = table.text("dds_domain_variable");
  if (daemon.dds_domain_variable.empty()) {
    return;
  }
  static const std::regex kName("[A-Za-z_][A-Za-z0-9_]*");
  if (!std::regex_match(daemon.dds_domain_variable, kName)) {
    table.fail("dds_domain_variable",
               "\"" + daemon.dds_domain_variable + "\": not an environment variable's name");
  }
  const char* const value = std::getenv(daemon.dds_domain_variable.c_str());
  if (value == nullptr) {
    return;
  }
  static const std::regex kDomain("0|[1-9][0-9]{0,2}");
  if (!std::regex_match(value, kDomain) || std::stoi(value) > 232) {
    table.fail("dds_domain_variable", daemon.dds_domain_variable + " = \"" + value +
                                          "\" in the environment, allowed a domain id in [0, "
                                          "232] (or the variable unset: dds_domain)");
  }
  daemon.dds_domain = std::stoi(value);
}

// A network interface's name as Linux allows it: 1 to 15 characters, no '/', ':' or white space.
std::string interface_name_error(const std::string& name) {
  if (name.size() > 15) {
    return "longer than 15 characters";
  }
  if (name.find_first_of("/: \t\n") != std::string::npos) {
    return "a network interface's name has no '/', ':' or white space";
  }
  return "";
}

// The interface of the DDS traffic: a Linux interface name, and one there is when the
// configuration file refers to it (Cyclone would otherwise refuse a nameless interface).
void read_dds_interface(TableReader& table, DaemonConfig& daemon) {
  daemon.dds_interface = table.text("dds_interface");
  if (const std::string error = interface_name_error(daemon.dds_interface); !error.empty()) {
    table.fail("dds_interface", "\"" + daemon.dds_interface + "\": " + error);
  }
  if (daemon.dds_interface.empty() && !daemon.dds_config_file.empty() &&
      read_text_file(daemon.dds_config_file, "DDS configuration")
              .find("${NEEDLESTEER_DDS_INTERFACE") != std::string::npos) {
    table.fail("dds_interface", daemon.dds_config_file.string() +
                                    " names the interface ${NEEDLESTEER_DDS_INTERFACE}: give it "
                                    "here (eth0, ...)");
  }
}

}  // namespace

DaemonConfig read_daemon(TableReader table, const std::filesystem::path& base_dir) {
  DaemonConfig daemon;
  daemon.setpoint_max_age_s = table.number("setpoint_max_age_s", Range::left_open(0.0, 3600.0));
  daemon.joint_state_max_age_s = table.number("joint_state_max_age_s", Range::left_open(0.0, 60.0));
  daemon.max_joint_deviation_rad =
      table.number("max_joint_deviation_rad", Range::left_open(0.0, 3.2));
  daemon.status_rate_Hz = table.number("status_rate_Hz", Range::left_open(0.0, 100.0));
  daemon.max_consecutive_overruns =
      table.integer("max_consecutive_overruns", Range::closed(0, 1000000));
  daemon.realtime_priority = table.integer("realtime_priority", Range::closed(0, 99));
  read_worker_priority(table, daemon);
  daemon.cpu = table.integer("cpu", Range::closed(-1, 1023));
  daemon.lock_memory = table.boolean("lock_memory");
  daemon.dds_domain = table.integer("dds_domain", Range::closed(0, 232));
  read_dds_domain_variable(table, daemon);
  daemon.dds_config_file = table.existing_file("dds_config", base_dir);
  read_dds_interface(table, daemon);
  read_daemon_safety(table, daemon);
  daemon.security = read_security(table.table("security"), base_dir);
  table.finish();
  return daemon;
}

}  // namespace needlesteer::config
