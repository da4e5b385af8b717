#!/usr/bin/env python3
"""rviz/needlesteer.rviz shows what needlesteerd publishes on its defaults (docs/DAEMON.md "From
ROS 2"): its fixed frame is ros2.frames.world, its RobotModel reads ros2.topics.robot_description
as that topic is published (transient local), its marker display reads ros2.topics.markers with
every namespace the daemon draws (ipc/ros2_view.hpp), its Path display ros2.topics.path, and its
TF display names the daemon's frames only. A renamed topic or frame, or a new marker namespace,
that the configuration does not follow fails here.

The configuration is YAML, read with python3-yaml (clang-tidy's package brings it).

Usage: rviz_config_test.py SOURCE_DIR
"""
import re
import sys
import tomllib

import yaml


def resolved(name):
    """A default topic's name as RViz's Topic field has it (no robot namespace: '/' + name)."""
    return name if name.startswith("/") else "/" + name


def displays_by_class(config):
    return {display["Class"]: display for display in config["Visualization Manager"]["Displays"]}


def main():
    source = sys.argv[1]
    with open(f"{source}/config/scenarios/simple.toml", "rb") as f:
        ros2 = tomllib.load(f)["ros2"]
    with open(f"{source}/rviz/needlesteer.rviz", encoding="utf-8") as f:
        config = yaml.safe_load(f)
    with open(f"{source}/ipc/ros2_view.hpp", encoding="utf-8") as f:
        namespaces = set(re.findall(r'constexpr const char\* k\w+Markers = "(\w+)"', f.read()))
    topics, frames = ros2["topics"], ros2["frames"]
    displays = displays_by_class(config)
    failures = []

    def expect(what, got, wanted):
        if got != wanted:
            failures.append(f"{what}: {got!r}, expected {wanted!r}")

    expect("Fixed Frame", config["Visualization Manager"]["Global Options"]["Fixed Frame"],
           frames["world"])
    robot = displays["rviz_default_plugins/RobotModel"]
    expect("RobotModel's source", robot["Description Source"], "Topic")
    expect("RobotModel's topic", robot["Description Topic"]["Value"],
           resolved(topics["robot_description"]))
    expect("RobotModel's durability", robot["Description Topic"]["Durability Policy"],
           "Transient Local")
    markers = displays["rviz_default_plugins/MarkerArray"]
    expect("MarkerArray's topic", markers["Topic"]["Value"], resolved(topics["markers"]))
    expect("MarkerArray's namespaces", set(markers["Namespaces"]), namespaces)
    expect("Path's topic", displays["rviz_default_plugins/Path"]["Topic"]["Value"],
           resolved(topics["path"]))
    tf_frames = {name for name in displays["rviz_default_plugins/TF"]["Frames"] if
                 name != "All Enabled"}
    expect("TF's frames", tf_frames, set(frames.values()))
    for display in displays.values():
        if display["Class"] != "rviz_default_plugins/Grid":
            expect(f"{display['Name']} enabled", display["Enabled"], True)
    if len(namespaces) != 5:
        failures.append(f"ipc/ros2_view.hpp's marker namespaces: {sorted(namespaces)}")
    for failure in failures:
        print(f"rviz/needlesteer.rviz: {failure}", file=sys.stderr)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
