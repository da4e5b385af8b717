#!/usr/bin/env python3
"""needlesteerd from another vendor's DDS (tests/fastdds/fastdds_client, Fast DDS).

drive: on the loopback profile, needlectl inserts along the default path; after a reset, the Fast
  DDS client sends the same path as a trajectory, a start and the setpoints. It must reach DONE
  as accurately as needlectl did, having received every joint command and tip error the daemon
  sent (no sequence number missing), stamped a period (25 ms) apart, and nothing it sent refused.
discover: in a network namespace of its own (tests/in_netns.sh), needlesteerd on the ROS 2
  profile on the namespace's link vd, its domain ROS_DOMAIN_ID's; a Fast DDS participant with its
  default configuration (multicast discovery on every interface but loopback, what a ROS 2 node
  starts with) must receive the daemon's status within 10 s.

Usage: fastdds_test.py drive|discover --daemon D --ctl C --client F --source SOURCE_DIR
"""
import argparse
import json
import os
import pathlib
import subprocess
import sys
import tempfile
import time

# The default path (config/scenarios/simple.toml), in the gel's rest frame G.
DEFAULT_PATH = ["0.040,0.030,0.100", "0.041,0.030,0.085", "0.043,0.030,0.070",
                "0.046,0.030,0.055", "0.050,0.030,0.040", "0.055,0.030,0.025"]
SPEED_MM_S = "3.84"  # as the daemon's end-to-end tests insert
PERIOD_S = 0.025


def expect(condition, message):
    if not condition:
        print(f"FAILED: {message}", file=sys.stderr)
        sys.exit(1)


class Daemon:
    """needlesteerd on a coarse gel, its log in a file; stopped on leaving."""

    def __init__(self, path, folder, sets, environment=None):
        self.log = pathlib.Path(folder) / "needlesteerd.log"
        command = [path, "--set", "gel.target_nodes=300"]
        for setting in sets:
            command += ["--set", setting]
        with open(self.log, "w") as log:
            self.process = subprocess.Popen(command, stdout=log, stderr=subprocess.STDOUT,
                                            env=environment)

    def __enter__(self):
        deadline = time.monotonic() + 60
        while time.monotonic() < deadline and self.process.poll() is None:
            if "needlesteerd ready" in self.log.read_text():
                return self
            time.sleep(0.1)
        expect(False, f"needlesteerd did not start:\n{self.log.read_text()}")
        return self

    def __exit__(self, *_):
        self.process.terminate()
        self.process.wait(timeout=30)


def run(command, **kwargs):
    result = subprocess.run(command, capture_output=True, text=True, timeout=180, **kwargs)
    return result.returncode, result.stdout + result.stderr


def drive(a):
    # Domains 200 to 215 (the C++ tests' are 100 to 199, the ROS 2 cell's 216 to 231): ctest
    # runs these side by side, and two daemons on one domain are two controllers.
    domain = str(200 + os.getpid() % 16)
    ctl = [a.ctl, "--domain", domain]
    with tempfile.TemporaryDirectory() as folder, \
            Daemon(a.daemon, folder, [f"daemon.dds_domain={domain}"]):
        code, output = run(ctl + ["insert", "--speed", SPEED_MM_S, "--out", folder])
        expect(code == 0 and output.startswith("DONE"), f"needlectl insert: {output}")
        by_needlectl = json.loads((pathlib.Path(folder) / "summary.json").read_text())
        code, output = run(ctl + ["reset"])
        expect(code == 0, f"needlectl reset: {output}")
        code, output = run([a.client, "drive", domain, SPEED_MM_S] + DEFAULT_PATH)
        print(output)
        expect(code == 0, f"the Fast DDS client did not reach DONE: {output}")
    result = json.loads(output[output.index("{"):])
    status = result["status"]
    expect(result["matched"] and result["ready_on_trajectory"], "matched, READY on its path")
    expect(status["rejected_sample_count"] == 0, "nothing the Fast DDS client sent was refused")
    for stream in ("joint_command", "tip_error"):
        s = result[stream]
        expect(s["received"] > 200, f"{stream}: {s['received']} samples")
        expect(s["missing"] == 0, f"{stream}: {s['missing']} sequence numbers missing")
        expect(abs(s["median_interval_s"] - PERIOD_S) < 0.002,
               f"{stream}: stamped {s['median_interval_s']} s apart, not 40 Hz")
    mean_mm, needlectl_mm = status["target_error_mean_m"] * 1e3, \
        by_needlectl["target_error_mean_mm"]
    max_mm, needlectl_max_mm = status["target_error_max_m"] * 1e3, \
        by_needlectl["target_error_max_mm"]
    print(f"tip error mean / max: Fast DDS {mean_mm:.3f} / {max_mm:.3f} mm, "
          f"needlectl {needlectl_mm:.3f} / {needlectl_max_mm:.3f} mm")
    # The same insertion; the async worker's timing differs from run to run.
    expect(mean_mm <= 1.25 * needlectl_mm + 0.02, "as accurate as needlectl's (mean)")
    expect(max_mm <= 2.0 * needlectl_max_mm + 0.1, "near needlectl's (max, the noisier figure)")


def discover(a):
    sets = [f'daemon.dds_config="{a.source}/config/dds/ros2.xml"', 'daemon.dds_interface="vd"',
            'daemon.dds_domain_variable="ROS_DOMAIN_ID"']
    environment = dict(os.environ, ROS_DOMAIN_ID="42")
    with tempfile.TemporaryDirectory() as folder, Daemon(a.daemon, folder, sets, environment):
        code, output = run([a.client, "discover", "42", "10"])
        print(output)
        expect(code == 0, f"the default Fast DDS participant did not find the daemon: {output}")
    found = json.loads(output)
    expect(found["state"] == 1, f"the daemon's status: state {found['state']}, READY expected")


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("mode", choices=["drive", "discover"])
    for option in ("--daemon", "--ctl", "--client", "--source"):
        parser.add_argument(option, required=True)
    a = parser.parse_args()
    drive(a) if a.mode == "drive" else discover(a)


if __name__ == "__main__":
    main()
