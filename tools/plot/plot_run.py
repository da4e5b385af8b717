#!/usr/bin/python3
"""Plots one run of `needlesteer run` (inverse, rigid or replay): the tip's target and path errors
against the inserted depth (the paper's Fig. 7) and the deformed scene in the path's vertical
plane: the gel's boundary near that plane at rest and deformed, the path at rest and deformed,
the obstacles and the needle at the end (the paper's Figs. 5 and 6).

usage: plot_run.py RUN_DIR [--title TEXT]   (writes RUN_DIR/errors.png and RUN_DIR/scene.png)
"""
import argparse
import csv
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")  # files only, no display
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.patches import Circle  # noqa: E402


def load(run_dir):
    trace = os.path.join(run_dir, "trace.csv")
    scene = os.path.join(run_dir, "scene.json")
    for path in (trace, scene):
        if not os.path.isfile(path):
            sys.exit(f"{path}: no such file (run `needlesteer run --out {run_dir}` first)")
    with open(trace, newline="") as f:
        rows = list(csv.DictReader(f))
    with open(scene) as f:
        return rows, json.load(f)


def plot_errors(rows, out, title):
    # As summary.json: from the first step solved with the tip in the gel (the step that punctures
    # still has the surface indented, its target carried millimetres deep).
    inside = [r for r in rows if r["phase"] == "punctured"][1:]
    depth = [float(r["inserted_length_mm"]) for r in inside]
    fig, ax = plt.subplots(figsize=(7.0, 3.8), dpi=120)
    ax.plot(depth, [float(r["target_error_mm"]) for r in inside], label="target error |t - n|")
    ax.plot(depth, [float(r["path_error_mm"]) for r in inside], label="path error")
    ax.set_xlabel("inserted depth (mm)")
    ax.set_ylabel("error (mm)")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8)
    ax.set_title(title or "tip error against depth")
    fig.tight_layout()
    fig.savefig(out)


def plot_scene(scene, out, title):
    path = scene["path_m"]
    y0 = sum(p[1] for p in path) / len(path)
    fig, ax = plt.subplots(figsize=(6.0, 6.0), dpi=120)
    for key, style, label in (("gel_surface_rest_m", "o", "gel boundary at rest"),
                              ("gel_surface_m", ".", "gel boundary, deformed")):
        near = [p for p in scene[key] if abs(p[1] - y0) < 0.004]
        ax.plot([1e3 * p[0] for p in near], [1e3 * p[2] for p in near], style, ms=2,
                alpha=0.35, label=label)
    for key, style, label in (("path_rest_m", "--", "path at rest"), ("path_m", "-", "path")):
        ax.plot([1e3 * p[0] for p in scene[key]], [1e3 * p[2] for p in scene[key]], style,
                label=label)
    ax.plot([1e3 * p[0] for p in scene["needle_m"]], [1e3 * p[2] for p in scene["needle_m"]],
            "k-", lw=2, label="needle")
    for o in scene["obstacles"]:
        c = o["center_m"]
        ax.add_patch(Circle((1e3 * c[0], 1e3 * c[2]), 1e3 * o["radius_m"], color="tab:red",
                            alpha=0.4))
    ax.set_aspect("equal")
    ax.set_xlabel("x (mm, world)")
    ax.set_ylabel("z (mm, world)")
    ax.legend(fontsize=7, loc="lower left")
    ax.set_title(title or "deformed scene at the end")
    fig.tight_layout()
    fig.savefig(out)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("run_dir")
    parser.add_argument("--title", default="")
    args = parser.parse_args()
    rows, scene = load(args.run_dir)
    plot_errors(rows, os.path.join(args.run_dir, "errors.png"), args.title)
    plot_scene(scene, os.path.join(args.run_dir, "scene.png"), args.title)
    print(f"wrote {args.run_dir}/errors.png and scene.png")


if __name__ == "__main__":
    main()
