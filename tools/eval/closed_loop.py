#!/usr/bin/env python3
"""The closed-loop evaluation of docs/EVALUATION.md: each scenario against plants that
are not its model (one parameter off, the gel misplaced, a noisy tracker), run open loop
(feedback.mode = none: joint state only), closed loop on the tracked tip, and on tip and gel
markers; the plant's true target error (mean / max / final) and obstacle hits per run.

Each run is `needlesteer run SCENARIO --set feedback.mode=M --plant-set ...` (lock-step, seeded:
reproducible to the last digit). The table goes to OUT/closed_loop.md and OUT/closed_loop.json.

Usage: closed_loop.py [--build build] [--out results/evaluation/closed_loop] [--jobs 2]
                      [--nodes 1500] [--scenarios simple,s_curve_limit] [--cases all|name;...]
                      [--modes none,tip,tip_and_markers,tip_and_markers_stiffness] [--resume]
The last mode (the online stiffness estimate) runs for STIFFNESS_CASES only.
--resume keeps the runs whose OUT/.../summary.json exists (a battery cut short goes on).
"""
import argparse
import concurrent.futures
import json
import pathlib
import subprocess
import sys

# The tracker every mismatch case has: an electromagnetic sensor's 0.3 mm RMS, one period late.
TRACKER = ["plant.tip_tracker.noise_rms_m=0.0003", "plant.tip_tracker.latency_s=0.025",
           "plant.markers.noise_rms_m=0.0003", "plant.markers.latency_s=0.025"]
# What the controller is told of it (its own [feedback] keys).
ASSUMED = ["feedback.tip_noise_rms_m=0.0003", "feedback.marker_noise_rms_m=0.0003"]

# name -> (what the plant changes, its tracker, what the controller assumes of the tracker).
CASES = {
    "matched, 0.3 mm noise": ([], TRACKER, ASSUMED),
    "matched, 1.0 mm noise": ([], ["plant.tip_tracker.noise_rms_m=0.001",
                                   "plant.tip_tracker.latency_s=0.025",
                                   "plant.markers.noise_rms_m=0.001",
                                   "plant.markers.latency_s=0.025"],
                              ["feedback.tip_noise_rms_m=0.001",
                               "feedback.marker_noise_rms_m=0.001"]),
    "gel E x0.7": (["gel.young_modulus_Pa=14e3"], TRACKER, ASSUMED),
    "gel E x1.3": (["gel.young_modulus_Pa=26e3"], TRACKER, ASSUMED),
    "gel nu 0.40": (["gel.poisson_ratio=0.40"], TRACKER, ASSUMED),
    "needle E x0.9": (["needle.young_modulus_Pa=180e9"], TRACKER, ASSUMED),
    "needle E x1.1": (["needle.young_modulus_Pa=220e9"], TRACKER, ASSUMED),
    "puncture x0.5": (["interaction.puncture_force_N=0.5"], TRACKER, ASSUMED),
    "puncture x1.5": (["interaction.puncture_force_N=1.5"], TRACKER, ASSUMED),
    "anchor friction x2": (["interaction.shaft_friction_N=0.1"], TRACKER, ASSUMED),
    "gel 3 mm off (x)": (["gel.position_m=[0.263, -0.03, 0.0]"], TRACKER, ASSUMED),
}
MODES = ["none", "tip", "tip_and_markers", "tip_and_markers_stiffness"]
# A mode's scenario keys: feedback.mode, and for the last the online stiffness estimate.
MODE_SETS = {"none": ["feedback.mode=none"], "tip": ["feedback.mode=tip"],
             "tip_and_markers": ["feedback.mode=tip_and_markers"],
             "tip_and_markers_stiffness": ["feedback.mode=tip_and_markers",
                                           "feedback.stiffness_adaptation_rate=0.05"]}
# The online stiffness estimate runs where the gel's stiffness is what differs (and the matched
# plant, where it must find 1).
STIFFNESS_CASES = ["matched, 0.3 mm noise", "gel E x0.7", "gel E x1.3"]
SCENARIOS = {"simple": None, "s_curve_limit": "config/scenarios/s_curve_limit.toml"}


def slug(text):
    return "".join(c if c.isalnum() else "_" for c in text).strip("_")


def run(tool, out, scenario, case, mode, nodes, resume):
    plant_sets, tracker, assumed = CASES[case]
    folder = out / scenario / slug(case) / mode
    if resume and (folder / "summary.json").exists():
        return scenario, case, mode, json.loads((folder / "summary.json").read_text())
    args = [str(tool), "run"]
    if SCENARIOS[scenario]:
        args.append(SCENARIOS[scenario])
    args += ["--out", str(folder), "--set", f"gel.target_nodes={nodes}"]
    for s in MODE_SETS[mode] + assumed:
        args += ["--set", s]
    for s in plant_sets + tracker:
        args += ["--plant-set", s]
    done = subprocess.run(args, capture_output=True, text=True)
    summary = {}
    if (folder / "summary.json").exists():
        summary = json.loads((folder / "summary.json").read_text())
    if done.returncode != 0 and not summary:
        summary = {"fault": done.stderr.strip().splitlines()[-1:]}
    return scenario, case, mode, summary


def cell(summary):
    if summary is None:
        return "not run"
    if "plant_target_error_mean_mm" not in summary:
        return "failed"
    text = (f"{summary['plant_target_error_mean_mm']:.2f} / {summary['plant_target_error_max_mm']:.2f}"
            f" / {summary['plant_final_target_error_mm']:.2f}")
    if summary.get("plant_obstacle_hits", 0):
        text += f", {summary['plant_obstacle_hits']} hit"
    if summary.get("fault"):
        text += " (FAULT)"
    return text


def table(results, scenarios, cases):
    lines = []
    for scenario in scenarios:
        lines += [f"**{scenario}** (plant's true target error, mm: mean / max / final; hits)", "",
                  "| plant | open loop | closed loop, tip | closed loop, tip and markers |"
                  " tip and markers, stiffness estimated |",
                  "|---|---|---|---|---|"]
        for case in cases:
            row = ["–" if mode == "tip_and_markers_stiffness" and case not in STIFFNESS_CASES
                   else cell(results.get((scenario, case, mode))) for mode in MODES]
            lines.append(f"| {case} | " + " | ".join(row) + " |")
        lines.append("")
    return "\n".join(lines)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--build", default="build")
    parser.add_argument("--out", default="results/evaluation/closed_loop")
    parser.add_argument("--jobs", type=int, default=2)
    parser.add_argument("--nodes", type=int, default=1500)
    parser.add_argument("--scenarios", default="simple,s_curve_limit")
    parser.add_argument("--cases", default="all")
    parser.add_argument("--modes", default=",".join(MODES))
    parser.add_argument("--resume", action="store_true")
    options = parser.parse_args()
    tool = pathlib.Path(options.build) / "tools" / "needlesteer"
    out = pathlib.Path(options.out)
    scenarios = options.scenarios.split(",")
    cases = list(CASES) if options.cases == "all" else options.cases.split(";")
    modes = options.modes.split(",")
    jobs = [(s, c, m) for s in scenarios for c in cases for m in modes
            if m != "tip_and_markers_stiffness" or c in STIFFNESS_CASES]
    results = {}
    with concurrent.futures.ThreadPoolExecutor(options.jobs) as pool:
        futures = [pool.submit(run, tool, out, s, c, m, options.nodes, options.resume) for s, c, m in jobs]
        for n, future in enumerate(concurrent.futures.as_completed(futures), start=1):
            scenario, case, mode, summary = future.result()
            results[(scenario, case, mode)] = summary
            print(f"[{n}/{len(jobs)}] {scenario}, {case}, {mode}: {cell(summary)}", flush=True)
    text = table(results, scenarios, cases)
    out.mkdir(parents=True, exist_ok=True)
    (out / "closed_loop.md").write_text(
        f"{options.nodes} nodes, sync; each plant with a 0.3 mm RMS tracker 25 ms late unless "
        "its name says otherwise.\n\n" + text)
    (out / "closed_loop.json").write_text(json.dumps(
        [{"scenario": s, "case": c, "mode": m, **v} for (s, c, m), v in results.items()], indent=1))
    print(text)


if __name__ == "__main__":
    sys.exit(main())
