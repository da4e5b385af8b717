#!/usr/bin/env python3
"""needlesteerd in a ROS 2 robot cell played by Fast DDS (tests/fastdds/ros2_cell.cpp).

Three times, a new daemon on the default scenario (1,500 nodes) closed on the tip
(feedback.mode "tip"), everything else its defaults but ros2.command_interface, and the robot at
the start pose; needlectl inserts along the default path once the daemon holds the robot:
  1. the cell on needlesteer's own topics (joint_command in; joint_state, tip_measurement out);
  2. the same cell on the standard ones: /joint_states (its own joint order and a seventh joint),
     a forward_position_controller, the tip as a PoseStamped;
  3. the same with a joint_trajectory_controller.
Each standard run must reach DONE with a mean tip error within 10 % of the native run's, every
native joint command having come on the standard topic too, 25 ms apart with no gap (no interval
of two periods), and no sample refused.

Usage: ros2_cell_test.py --daemon D --ctl C --cell CELL --needlesteer N
"""
import argparse
import json
import os
import pathlib
import subprocess
import tempfile
import time

from fastdds_test import PERIOD_S, SPEED_MM_S, expect


def wait_for(path, text, process, what, timeout_s=120):
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline and process.poll() is None:
        if text in path.read_text():
            return
        time.sleep(0.1)
    expect(False, f"{what} did not start:\n{path.read_text()}")


class Process:
    """A program, its output in a file; stopped with SIGTERM on leaving."""

    def __init__(self, command, log, ready_text, what):
        self.log = log
        self.what = what
        with open(log, "w") as out:
            self.process = subprocess.Popen(command, stdout=out, stderr=subprocess.STDOUT)
        wait_for(log, ready_text, self.process, what)

    def stop(self):
        self.process.terminate()
        self.process.wait(timeout=30)
        return self.log.read_text()


def start_pose(needlesteer):
    result = subprocess.run([needlesteer, "start-pose", "--json"], capture_output=True,
                            text=True, timeout=60, check=True)
    return json.loads(result.stdout)["q_rad"]


def insert(a, domain, folder, mode, q):
    """One insertion by a new daemon with the cell in `mode`: needlectl's summary and the cell's."""
    out = pathlib.Path(folder) / mode
    out.mkdir()
    interface = "forward_position" if mode == "native" else mode
    sets = [f"daemon.dds_domain={domain}", "feedback.mode=tip",
            f'ros2.command_interface="{interface}"']
    daemon = Process([a.daemon] + [word for s in sets for word in ("--set", s)],
                     out / "needlesteerd.log", "needlesteerd ready", "needlesteerd")
    cell = None
    try:
        cell = Process([a.cell, domain, mode, ",".join(repr(value) for value in q)],
                       out / "cell.log", "holds the robot where it stands", "the cell")
        result = subprocess.run([a.ctl, "--domain", domain, "insert", "--speed", SPEED_MM_S,
                                 "--out", str(out)], capture_output=True, text=True, timeout=300)
    finally:
        log = cell.stop() if cell else ""
        daemon.stop()
    print(f"{mode}: {result.stdout.strip()}")
    expect(result.returncode == 0 and result.stdout.startswith("DONE"),
           f"{mode}: needlectl insert: {result.stdout}{result.stderr}")
    summary = json.loads((out / "summary.json").read_text())
    return summary, json.loads(log[log.index("{"):])


def check_commands(mode, cell):
    print(f"{mode}: the cell: {json.dumps(cell)}")
    expect(not cell["problems"], f"{mode}: commands the controller could not take: "
                                 f"{cell['problems']}")
    native = cell["native_commands"]
    expect(native > 400, f"{mode}: {native} native joint commands")
    expect(cell["native_commands_on_the_standard_topic"] == native,
           f"{mode}: {native - cell['native_commands_on_the_standard_topic']} of {native} joint "
           "commands missing on the standard topic")
    expect(abs(cell["median_interval_s"] - PERIOD_S) < 0.002,
           f"{mode}: commands {cell['median_interval_s']} s apart (median), not 40 Hz")
    expect(cell["max_interval_s"] < 2 * PERIOD_S,
           f"{mode}: a gap of {cell['max_interval_s']} s between two commands")


def compare(mode, standard, native):
    expect(standard["refused_samples"] == native["refused_samples"] == 0,
           f"{mode}: refused samples: {native['refused_samples']} native, "
           f"{standard['refused_samples']} standard")
    expect(standard["measurements_accepted"] > 400,
           f"{mode}: {standard['measurements_accepted']} tip poses accepted")
    for key in ("target_error_mean_mm", "target_error_max_mm", "final_target_error_mm"):
        print(f"{mode}: {key} {standard[key]:.4f}, native {native[key]:.4f}")
    mean_mm, native_mean_mm = standard["target_error_mean_mm"], native["target_error_mean_mm"]
    expect(abs(mean_mm - native_mean_mm) <= 0.10 * native_mean_mm,
           f"{mode}: the tip error's mean: {mean_mm:.4f} mm, not within 10 % of the native "
           f"{native_mean_mm:.4f} mm")
    # Both reached DONE (the end within daemon.done_tolerance_m); the largest error, one cycle's
    # with the tracker's noise in it, is the noisier figure.
    max_mm, native_max_mm = standard["target_error_max_mm"], native["target_error_max_mm"]
    expect(max_mm <= 1.5 * native_max_mm, f"{mode}: the tip error's max: {max_mm:.4f} mm, more "
                                          f"than 1.5 times the native {native_max_mm:.4f} mm")


def main():
    parser = argparse.ArgumentParser()
    for option in ("--daemon", "--ctl", "--cell", "--needlesteer"):
        parser.add_argument(option, required=True)
    a = parser.parse_args()
    domain = str(216 + os.getpid() % 16)  # apart from fastdds_test.py's 200 to 215
    q = start_pose(a.needlesteer)
    with tempfile.TemporaryDirectory() as folder:
        native, _ = insert(a, domain, folder, "native", q)
        for mode in ("forward_position", "joint_trajectory"):
            standard, cell = insert(a, domain, folder, mode, q)
            check_commands(mode, cell)
            compare(mode, standard, native)


if __name__ == "__main__":
    main()
