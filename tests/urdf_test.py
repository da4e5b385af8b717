#!/usr/bin/env python3
"""The robot's URDF (`needlesteer urdf`, what needlesteerd publishes on /robot_description).

check_urdf (Debian's liburdfdom-tools) parses it into one tree from the world to the needle's tip;
and its forward kinematics, computed here from the URDF's joints alone (origin xyz and rpy, axis),
matches the robot model's (`needlesteer kinematics`) at five poses within 1e-6 m and 1e-9 rad, for
the default robot and for one whose base is moved and turned in the world.

Usage: urdf_test.py --needlesteer N
"""
import argparse
import json
import math
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ElementTree

import numpy as np

# Inside the RV-1A's limits (rad), far from one another.
POSES = [[0.0, 0.83, 2.24, 0.0, 0.011, 0.0],
         [0.5, -0.3, 1.5, 1.0, -0.7, 2.0],
         [-1.2, 1.1, 2.6, -2.0, 1.2, -3.0],
         [2.3, 0.2, 1.1, 2.5, -1.4, 0.4],
         [-2.5, -0.9, 2.0, -0.4, 0.3, 3.3]]
MOVED_BASE = ["robot.base_position_m=[0.1, -0.2, 0.05]", "robot.base_rpy_deg=[5.0, -10.0, 30.0]",
              "robot.needle_base_rpy_deg=[0.0, 15.0, 0.0]"]


def expect(condition, message):
    if not condition:
        print(f"FAILED: {message}", file=sys.stderr)
        sys.exit(1)


def run(command):
    result = subprocess.run(command, capture_output=True, text=True, timeout=60)
    expect(result.returncode == 0, f"{' '.join(command)}: {result.stdout}{result.stderr}")
    return result.stdout


def rpy_matrix(roll, pitch, yaw):
    """URDF's rpy: R = Rot_z(yaw) Rot_y(pitch) Rot_x(roll)."""
    cr, sr, cp, sp, cy, sy = (math.cos(roll), math.sin(roll), math.cos(pitch), math.sin(pitch),
                              math.cos(yaw), math.sin(yaw))
    rz = np.array([[cy, -sy, 0], [sy, cy, 0], [0, 0, 1]])
    ry = np.array([[cp, 0, sp], [0, 1, 0], [-sp, 0, cp]])
    rx = np.array([[1, 0, 0], [0, cr, -sr], [0, sr, cr]])
    return rz @ ry @ rx


def axis_rotation(axis, angle):
    """Rodrigues: the rotation by angle about the unit axis."""
    k = np.array(axis) / np.linalg.norm(axis)
    kx = np.array([[0, -k[2], k[1]], [k[2], 0, -k[0]], [-k[1], k[0], 0]])
    return np.eye(3) + math.sin(angle) * kx + (1 - math.cos(angle)) * kx @ kx


def transform(rotation, translation):
    x = np.eye(4)
    x[:3, :3] = rotation
    x[:3, 3] = translation
    return x


def numbers(text):
    return [float(v) for v in text.split()]


def link_poses(urdf, q):
    """Each link's pose in the root link, from the URDF's joints; revolute joints in order take q."""
    joints = ElementTree.fromstring(urdf).findall("joint")
    by_parent = {j.find("parent").get("link"): j for j in joints}
    children = {j.find("child").get("link") for j in joints}
    root = next(j.find("parent").get("link") for j in joints
                if j.find("parent").get("link") not in children)
    poses = {root: np.eye(4)}
    link, pose, k = root, np.eye(4), 0
    while link in by_parent:
        joint = by_parent[link]
        origin = joint.find("origin")
        pose = pose @ transform(rpy_matrix(*numbers(origin.get("rpy"))),
                                numbers(origin.get("xyz")))
        if joint.get("type") == "revolute":
            axis = numbers(joint.find("axis").get("xyz"))
            pose = pose @ transform(axis_rotation(axis, q[k]), [0, 0, 0])
            k += 1
        link = joint.find("child").get("link")
        poses[link] = pose
    expect(k == 6, f"the URDF's chain has {k} revolute joints, not 6")
    return poses


def base_in_world(sets):
    """X_WR of the scenario's robot.base_position_m and base_rpy_deg (identity by default)."""
    values = dict(s.split("=", 1) for s in sets)
    position = json.loads(values.get("robot.base_position_m", "[0, 0, 0]"))
    rpy = [math.radians(v) for v in json.loads(values.get("robot.base_rpy_deg", "[0, 0, 0]"))]
    return transform(rpy_matrix(*rpy), position)


class OpenTemporary:
    """The text in a temporary file, its path while in the with block."""

    def __init__(self, text):
        self.file = tempfile.NamedTemporaryFile("w", suffix=".urdf")
        self.file.write(text)
        self.file.flush()

    def __enter__(self):
        return self.file.name

    def __exit__(self, *_):
        self.file.close()


def check(needlesteer, sets):
    overrides = [word for s in sets for word in ("--set", s)]
    urdf = run([needlesteer, "urdf"] + overrides)
    with OpenTemporary(urdf) as path:
        parsed = run(["check_urdf", path])
    expect("Successfully Parsed XML" in parsed and "root Link: world" in parsed,
           f"check_urdf: {parsed}")
    X_WR = base_in_world(sets)
    worst_m = worst_rad = 0.0
    for q in POSES:
        model = json.loads(run([needlesteer, "kinematics", "--q-rad", ",".join(map(repr, q))] +
                               overrides))
        from_urdf = link_poses(urdf, q)
        for frame, link in (("flange", "flange"), ("needle_base", "needle_holder"),
                            ("needle_tip", "needle_end")):
            expected = X_WR @ transform(np.array(model[frame]["rotation"]),
                                        model[frame]["position_m"])
            got = from_urdf[link]
            worst_m = max(worst_m, float(np.linalg.norm(got[:3, 3] - expected[:3, 3])))
            worst_rad = max(worst_rad, float(np.abs(got[:3, :3] - expected[:3, :3]).max()))
    print(f"{sets or 'default robot'}: largest difference {worst_m:.2e} m, {worst_rad:.2e} "
          f"(rotation entries)")
    expect(worst_m <= 1e-6, f"the URDF's forward kinematics is {worst_m} m off the model's")
    expect(worst_rad <= 1e-9, f"the URDF's rotations are {worst_rad} off the model's")


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--needlesteer", required=True)
    a = parser.parse_args()
    check(a.needlesteer, [])
    check(a.needlesteer, MOVED_BASE)


if __name__ == "__main__":
    main()
