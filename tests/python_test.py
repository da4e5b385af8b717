#!/usr/bin/env python3
"""The Python module (python/): a run from Python is `needlesteer run`'s, to the digit (sync mode,
deterministic): its summary equals the CLI's summary.json for the same scenario, and its trace's
arrays are trace.csv's columns in SI units; the trace's counted rows give the summary's mean;
a sweep runs one value after another and, given a folder, writes needlesteer sweep's files there
(DIR/KEY=VALUE/, sweep.csv); the controllers are all there; a bad key or controller is an error
naming it. Usage: python_test.py MODULE_DIR NEEDLESTEER_TOOL"""
import csv
import json
import pathlib
import subprocess
import sys
import tempfile

sys.path.insert(0, sys.argv[1])
import needlesteer  # noqa: E402
import numpy  # noqa: E402

TOOL = sys.argv[2]
# A coarse gel and the first 120 steps: seconds, in the deterministic sync mode.
OVERRIDES = ["gel.target_nodes=300", "compliance.mode=\"sync\""]
STEPS = 120


def expect(condition, message):
    if not condition:
        print(f"FAILED: {message}", file=sys.stderr)
        sys.exit(1)


def cli_run(folder, controller):
    command = [TOOL, "run", "--controller", controller, "--max-steps", str(STEPS), "--out",
               str(folder)]
    for override in OVERRIDES:
        command += ["--set", override]
    subprocess.run(command, check=True, capture_output=True)
    summary = json.loads((folder / "summary.json").read_text())
    with open(folder / "trace.csv") as stream:
        rows = list(csv.DictReader(stream))
    return summary, rows


scenario = needlesteer.load_scenario(overrides=OVERRIDES)
expect(scenario.gel_target_nodes == 300, f"gel nodes {scenario.gel_target_nodes}")
expect(scenario.waypoints_g_m.shape == (6, 3), f"waypoints {scenario.waypoints_g_m.shape}")

with tempfile.TemporaryDirectory() as folder:
    by_cli, rows = cli_run(pathlib.Path(folder), "inverse")
run = needlesteer.run(scenario, max_steps=STEPS)
summary, trace = run["summary"], run["trace"]
expect(run["fault"] == "", f"fault: {run['fault']}")
for key, value in by_cli.items():
    if key in ("step_time_ms_median", "step_time_ms_p99", "step_time_ms_max") or "time" in key:
        continue  # wall-clock times differ from run to run
    expect(summary[key] == value, f"summary {key}: Python {summary[key]}, CLI {value}")
expect(len(trace["t_s"]) == len(rows) == STEPS, f"{len(trace['t_s'])} rows, CLI {len(rows)}")
expect(trace["q_rad"].shape == (STEPS, 6) and trace["tip_w_m"].shape == (STEPS, 3), "shapes")
for name, column, scale in (("target_error_m", "target_error_mm", 1e-3),
                            ("tip_depth_m", "tip_depth_mm", 1e-3), ("progress", "c", 1.0)):
    cli_column = numpy.array([float(r[column]) for r in rows]) * scale
    expect(numpy.allclose(trace[name], cli_column, rtol=1e-5, atol=1e-9),
           f"trace {name} differs from trace.csv's {column}")
counted = trace["target_error_m"][trace["counted"]]
expect(len(counted) == summary["counted_steps"] > 0, f"{len(counted)} counted steps")
expect(abs(counted.mean() * 1e3 - summary["target_error_mean_mm"]) < 1e-9,
       f"mean of counted rows {counted.mean() * 1e3} mm, summary "
       f"{summary['target_error_mean_mm']} mm")

rigid = needlesteer.run(scenario, controller="rigid", max_steps=STEPS)
replay = needlesteer.run(scenario, controller="replay", max_steps=STEPS)
expect(rigid["summary"]["controller"] == "rigid" and replay["summary"]["controller"] == "replay",
       "the rigid and replay controllers")

with tempfile.TemporaryDirectory() as folder:
    runs = needlesteer.sweep(scenario, "controller.dq_rad", [1e-4, 2e-4], max_steps=40,
                             out_dir=folder)
    expect([r["value"] for r in runs] == [1e-4, 2e-4], "the sweep's values")
    expect(all(len(r["trace"]["t_s"]) == 40 for r in runs), "each of the sweep's runs")
    with open(pathlib.Path(folder) / "sweep.csv") as stream:
        table = list(csv.DictReader(stream))
    expect([row["controller.dq_rad"] for row in table] == ["0.0001", "0.0002"],
           f"sweep.csv's values: {table}")
    for r, row in zip(runs, table):
        written = pathlib.Path(folder) / f"controller.dq_rad={row['controller.dq_rad']}"
        expect(json.loads((written / "summary.json").read_text()) == r["summary"],
               f"{written}/summary.json is not the run's summary")
        expect(float(row["target_error_max_mm"]) ==
               float(f"{r['summary']['target_error_max_mm']:.4g}"), f"sweep.csv's row {row}")

for bad, message in ((lambda: needlesteer.load_scenario(overrides=["gel.target_nodez=3"]),
                      "gel.target_nodez"),
                     (lambda: needlesteer.run(scenario, controller="pid"), "controller \"pid\""),
                     (lambda: needlesteer.sweep(scenario, "gel.target_nodes", [[1]]),
                      "sweep values")):
    try:
        bad()
        expect(False, f"no error for {message}")
    except (ValueError, TypeError) as error:
        expect(message in str(error), f"the error does not name {message!r}: {error}")

print(f"the module's run is needlesteer run's: {len(by_cli)} summary keys, {STEPS} trace rows; "
      f"target error mean {summary['target_error_mean_mm']:.4f} mm")
