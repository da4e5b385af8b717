#!/usr/bin/python3
"""Plots an insertion driven through needlesteerd by `needlectl insert --out DIR`: the tip error
against the inserted depth (the paper's Fig. 7) and the tip's and the target's trajectories in the
vertical plane of the path (world x and z).

usage: plot_insert.py DIR [--title TEXT]   (writes DIR/errors.png and DIR/trajectory.png)
"""
import argparse
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")  # files only, no display
import matplotlib.pyplot as plt  # noqa: E402


def load(run_dir):
    path = os.path.join(run_dir, "tip_error.csv")
    if not os.path.isfile(path):
        sys.exit(f"{path}: no such file (run `needlectl insert --out {run_dir}` first)")
    with open(path, newline="") as f:
        return [{k: float(v) for k, v in row.items()} for row in csv.DictReader(f)]


def plot_errors(rows, out, title):
    # As needlectl's summary: from the first cycle after the puncture on.
    inside = [r for r in rows if r["insertion_depth_mm"] > 0.0][1:]
    fig, ax = plt.subplots(figsize=(7.0, 3.8), dpi=120)
    ax.plot([r["insertion_depth_mm"] for r in inside], [r["error_mm"] for r in inside],
            label="target error |t - n|, every cycle")
    ax.set_xlabel("inserted depth (mm)")
    ax.set_ylabel("error (mm)")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8)
    ax.set_title(title or "tip error against depth")
    fig.tight_layout()
    fig.savefig(out)


def plot_trajectory(rows, out, title):
    fig, ax = plt.subplots(figsize=(5.0, 6.0), dpi=120)
    ax.plot([1e3 * r["target_x_m"] for r in rows], [1e3 * r["target_z_m"] for r in rows], "--",
            label="target t(c), carried by the gel")
    ax.plot([1e3 * r["tip_x_m"] for r in rows], [1e3 * r["tip_z_m"] for r in rows],
            label="needle tip")
    ax.set_xlabel("x (mm, world)")
    ax.set_ylabel("z (mm, world)")
    ax.set_aspect("equal", adjustable="datalim")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8)
    ax.set_title(title or "tip and target")
    fig.tight_layout()
    fig.savefig(out)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("run_dir")
    parser.add_argument("--title", default="")
    args = parser.parse_args()
    rows = load(args.run_dir)
    errors = os.path.join(args.run_dir, "errors.png")
    trajectory = os.path.join(args.run_dir, "trajectory.png")
    plot_errors(rows, errors, args.title)
    plot_trajectory(rows, trajectory, args.title)
    print(f"wrote {errors} and {trajectory}")


if __name__ == "__main__":
    main()
