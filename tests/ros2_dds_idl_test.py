#!/usr/bin/python3
"""idl/ros2/ is the DDS form of the upstream ROS 2 messages in ros2/upstream/, as Debian's
rosidl_adapter reads them (scripts/ros2_dds_idl.py --check); each file declares the one type its
name says, under ROS 2's wire name; and the check fails, naming the file, on a tree that is not: a
member changed, a file missing, one too many, an upstream .msg changed.
Usage: ros2_dds_idl_test.py REPO_ROOT"""
import pathlib
import re
import shutil
import sys

import check_script_testing
from check_script_testing import edit, expect, run_check

REPO = pathlib.Path(sys.argv[1]).resolve()
SCRIPT = REPO / "scripts" / "ros2_dds_idl.py"
UPSTREAM = REPO / "ros2" / "upstream"
IDL = REPO / "idl" / "ros2"


def check(upstream: pathlib.Path, idl: pathlib.Path):
    return run_check([SCRIPT, "--check", upstream, idl])


def refused(change, expected: str):
    """Copies of both trees, changed by change(upstream, idl), fail the check naming `expected`."""
    check_script_testing.refused({"upstream": UPSTREAM, "idl": IDL},
                                 lambda copies: change(copies["upstream"], copies["idl"]),
                                 lambda copies: check(copies["upstream"], copies["idl"]), expected)


code, output = check(UPSTREAM, IDL)
expect(code == 0, f"idl/ros2 is not what the upstream .msg files give:\n{output}")
messages = sorted(UPSTREAM.glob("*/msg/*.msg"))
expect(len(messages) == len(list(IDL.glob("*/msg/*_.idl"))), "not one IDL file a message")

# ROS 2's wire name, <package>::msg::dds_::<Name>_, for the one struct of each file.
for msg in messages:
    package, name = msg.parent.parent.name, msg.stem
    text = (IDL / package / "msg" / f"{name}_.idl").read_text()
    modules = re.findall(r"^\s*module (\w+) \{", text, re.MULTILINE)
    structs = re.findall(r"^\s*struct (\w+) \{", text, re.MULTILINE)
    expect(modules[:3] == [package, "msg", "dds_"], f"{package}/{name}: modules {modules}")
    expect(structs == [f"{name}_"], f"{package}/{name}: structs {structs}")

joint_state = pathlib.Path("sensor_msgs", "msg", "JointState_.idl")
refused(lambda _, idl: edit(idl / joint_state, "sequence<double> position_;",
                            "sequence<float> position_;"),
        "JointState_.idl: differs")
refused(lambda upstream, _: edit(upstream / "sensor_msgs" / "msg" / "JointState.msg",
                                 "float64[] position", "float32[] position"),
        "JointState_.idl: differs")
refused(lambda _, idl: (idl / joint_state).unlink(), "JointState_.idl: missing")
refused(lambda _, idl: shutil.copy(idl / joint_state, idl / "sensor_msgs" / "msg" / "Extra_.idl"),
        "Extra_.idl: extra")
print(f"ros2_dds_idl_test: {len(messages)} messages, and 4 changed trees refused")
