#!/usr/bin/env python3
"""Steering in every direction (docs/EVALUATION.md): one path, turned about its insertion
axis, mirrored, and with the whole gel yawed, each run by the inverse controller; the target error
(mean / max) and obstacle hits of each against the path as given (turned 0 degrees).

The path and its obstacles are read from SCENARIO (default: config/scenarios/simple.toml, the
built-in default). A turn rotates them about the line through the entry point along the path's
first tangent (the insertion axis: the start pose's needle direction does not change, only where
the path bends to); the mirror reflects them through the plane across the robot's arm (world x)
that holds the entry point; a yaw turns the gel, path and all, about the vertical through its entry
point (the start pose turns with it). Each case is one `needlesteer run`, written to OUT/CASE/.

The target: every case within twice the unturned path's mean and max, and no obstacle
hit. --check makes the program exit with 1 when a case misses it (the test in `make test` runs the
short battery with it).

Usage: directions.py [--build build] [--out results/evaluation/directions] [--jobs 2]
                     [--nodes 1500] [--scenario FILE] [--short] [--check] [--set KEY=VALUE ...]
--short: the turns 0, 90, 135, 180 and 270 degrees, the mirror and a 90-degree yaw, over the first
half of the path (c to 0.5), for `make test`.
"""
import argparse
import concurrent.futures
import json
import math
import pathlib
import subprocess
import sys
import tomllib

ROOT = pathlib.Path(__file__).resolve().parents[2]
DEFAULT_SCENARIO = ROOT / "config" / "scenarios" / "simple.toml"
TURNS_DEG = [0, 45, 90, 135, 180, 225, 270, 315]
SHORT_TURNS_DEG = [0, 90, 135, 180, 270]
YAWS_DEG = [90, 180]
SHORT_YAWS_DEG = [90]
# The short battery's first half of the path: 10 s to c = 0.5, then 0.5 s more.
SHORT_SCHEDULE = "run.setpoint_schedule=[[0.0, 0.0], [10.0, 0.5]]"


def read_scenario(path):
    """The scenario as the programs read it: simple.toml, then path's keys over it."""
    scenario = tomllib.loads(DEFAULT_SCENARIO.read_text())
    if path.resolve() != DEFAULT_SCENARIO.resolve():
        overlay = tomllib.loads(path.read_text())
        for section, values in overlay.items():
            if isinstance(values, dict) and isinstance(scenario.get(section), dict):
                scenario[section].update(values)
            else:
                scenario[section] = values
    return scenario


def rotation(axis, angle):
    """The matrix of a rotation by angle (rad) about the unit vector axis (Rodrigues)."""
    x, y, z = axis
    c, s, t = math.cos(angle), math.sin(angle), 1.0 - math.cos(angle)
    return [[c + x * x * t, x * y * t - z * s, x * z * t + y * s],
            [y * x * t + z * s, c + y * y * t, y * z * t - x * s],
            [z * x * t - y * s, z * y * t + x * s, c + z * z * t]]


def about(point, matrix, origin):
    d = [point[i] - origin[i] for i in range(3)]
    return [origin[i] + sum(matrix[i][j] * d[j] for j in range(3)) for i in range(3)]


def unit(v):
    n = math.sqrt(sum(x * x for x in v))
    return [x / n for x in v]


def transformed(scenario, matrix):
    """trajectory.points_m and obstacles moved by matrix about the entry point (gel frame G)."""
    points = scenario["trajectory"]["points_m"]
    entry = points[0]
    moved = {"points_m": [about(p, matrix, entry) for p in points]}
    moved["obstacles"] = [{"center_m": about(o["center_m"], matrix, entry),
                           "radius_m": o["radius_m"]} for o in scenario.get("obstacles", [])]
    return moved


def toml_vector(v):
    return "[" + ", ".join(f"{x:.9g}" for x in v) + "]"


def scenario_sets(moved, gel=None):
    """The --set arguments that put the moved path, obstacles and gel over the scenario."""
    sets = ["trajectory.points_m=[" + ", ".join(toml_vector(p) for p in moved["points_m"]) + "]",
            "obstacles=[" + ", ".join(f"{{center_m = {toml_vector(o['center_m'])}, "
                                      f"radius_m = {o['radius_m']}}}" for o in moved["obstacles"])
            + "]"]
    for key, value in (gel or {}).items():
        sets.append(f"gel.{key}={toml_vector(value)}")
    return sets


def yawed_gel(scenario, yaw_deg):
    """gel.rpy_deg and gel.position_m turning the gel about the vertical through its entry point
    (the entry point keeps its place in the world)."""
    gel = scenario["gel"]
    rpy = gel.get("rpy_deg", [0.0, 0.0, 0.0])
    if any(abs(a) > 0.0 for a in rpy):
        raise SystemExit("directions.py: the yaw cases need a scenario whose gel is not rotated")
    entry_G = scenario["trajectory"]["points_m"][0]
    position = gel["position_m"]
    entry_W = [position[i] + entry_G[i] for i in range(3)]
    turn = rotation([0.0, 0.0, 1.0], math.radians(yaw_deg))
    turned_entry = [sum(turn[i][j] * entry_G[j] for j in range(3)) for i in range(3)]
    return {"position_m": [entry_W[i] - turned_entry[i] for i in range(3)],
            "rpy_deg": [0.0, 0.0, float(yaw_deg)]}


def cases(scenario, short):
    """name -> the --set arguments of the case."""
    points = scenario["trajectory"]["points_m"]
    axis = unit([points[1][i] - points[0][i] for i in range(3)])
    identity = rotation(axis, 0.0)
    out = {}
    for turn in SHORT_TURNS_DEG if short else TURNS_DEG:
        out[f"turned {turn} deg"] = scenario_sets(transformed(scenario, rotation(axis, math.radians(turn))))
    mirror = [[-1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]
    out["mirrored (x)"] = scenario_sets(transformed(scenario, mirror))
    for yaw in SHORT_YAWS_DEG if short else YAWS_DEG:
        out[f"gel yawed {yaw} deg"] = scenario_sets(transformed(scenario, identity),
                                                   yawed_gel(scenario, yaw))
    return out


def slug(text):
    return "".join(c if c.isalnum() else "_" for c in text).strip("_")


def run(tool, scenario_file, folder, sets, nodes, short):
    args = [str(tool), "run", str(scenario_file), "--out", str(folder),
            "--set", f"gel.target_nodes={nodes}"]
    for value in sets + ([SHORT_SCHEDULE] if short else []):
        args += ["--set", value]
    done = subprocess.run(args, capture_output=True, text=True)
    summary = {}
    if (folder / "summary.json").exists():
        summary = json.loads((folder / "summary.json").read_text())
    if done.returncode != 0:
        summary["fault"] = (done.stderr.strip().splitlines() or [f"exit status {done.returncode}"])[-1]
    return summary


def cell(summary):
    if "target_error_mean_mm" not in summary:
        return "failed: " + summary.get("fault", "no summary") + " | | "
    text = f"{summary['target_error_mean_mm']:.3f} / {summary['target_error_max_mm']:.3f}"
    text += f" | {summary.get('wrist_singularity_min_deg', float('nan')):.1f}"
    text += f" | {summary.get('obstacle_hits', 0)}"
    if summary.get("fault"):
        text += " (FAULT)"
    return text


def misses(results, reference):
    """The cases that miss the target against reference (the unturned path), with why."""
    out = []
    for name, summary in results.items():
        if "target_error_mean_mm" not in summary or summary.get("fault"):
            out.append(f"{name}: {cell(summary)}")
            continue
        for key in ("target_error_mean_mm", "target_error_max_mm"):
            if summary[key] > 2.0 * reference[key]:
                out.append(f"{name}: {key} {summary[key]:.3f} > 2 x {reference[key]:.3f}")
        if summary.get("obstacle_hits", 0):
            out.append(f"{name}: {summary['obstacle_hits']} obstacle hits")
    return out


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--build", default="build")
    parser.add_argument("--out", default="results/evaluation/directions")
    parser.add_argument("--jobs", type=int, default=2)
    parser.add_argument("--nodes", type=int, default=1500)
    parser.add_argument("--scenario", default=str(DEFAULT_SCENARIO))
    parser.add_argument("--short", action="store_true")
    parser.add_argument("--check", action="store_true")
    parser.add_argument("--set", action="append", default=[], metavar="KEY=VALUE",
                        help="a scenario value for every case (repeatable), as needlesteer run --set")
    options = parser.parse_args()
    tool = pathlib.Path(options.build) / "tools" / "needlesteer"
    out = pathlib.Path(options.out)
    scenario_file = pathlib.Path(options.scenario)
    scenario = read_scenario(scenario_file)
    battery = cases(scenario, options.short)
    results = {}
    with concurrent.futures.ThreadPoolExecutor(options.jobs) as pool:
        futures = {pool.submit(run, tool, scenario_file, out / slug(name), options.set + sets,
                               options.nodes,
                               options.short): name
                   for name, sets in battery.items()}
        for n, future in enumerate(concurrent.futures.as_completed(futures), start=1):
            name = futures[future]
            results[name] = future.result()
            print(f"[{n}/{len(battery)}] {name}: {cell(results[name])}", flush=True)
    ordered = {name: results[name] for name in battery}
    lines = [f"{options.nodes} nodes, sync{', first half of the path' if options.short else ''};"
             f" {scenario_file.name}", "",
             "| case | target error mean / max (mm) | wrist, closest to singular (deg) | hits |",
             "|---|---|---|---|"]
    lines += [f"| {name} | {cell(summary)} |" for name, summary in ordered.items()]
    out.mkdir(parents=True, exist_ok=True)
    (out / "directions.md").write_text("\n".join(lines) + "\n")
    (out / "directions.json").write_text(json.dumps(ordered, indent=1))
    print("\n".join(lines))
    reference = ordered["turned 0 deg"]
    if "target_error_mean_mm" not in reference:
        print("the unturned path did not run", file=sys.stderr)
        return 1
    missed = misses(ordered, reference)
    for line in missed:
        print("target missed: " + line, file=sys.stderr)
    return 1 if options.check and missed else 0


if __name__ == "__main__":
    sys.exit(main())
