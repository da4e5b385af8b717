#!/usr/bin/python3
"""Plots one insertion from the trace.csv of `needlesteer run`: the tip's contact force and the
shaft's friction, and the number of anchors, against the tip depth below the entry point.

usage: plot_insertion.py RUN_DIR [--out FILE.png] [--title TEXT]
"""
import argparse
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")  # files only, no display
import matplotlib.pyplot as plt  # noqa: E402


def read_trace(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        sys.exit(f"{path}: no steps in the trace")
    return rows


def column(rows, name):
    return [float(r[name]) for r in rows]


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("run_dir", help="folder with trace.csv (needlesteer run --out DIR)")
    parser.add_argument("--out", help="PNG to write (default: RUN_DIR/insertion.png)")
    parser.add_argument("--title", default="", help="figure title")
    args = parser.parse_args()
    trace = os.path.join(args.run_dir, "trace.csv")
    if not os.path.isfile(trace):
        sys.exit(f"{trace}: no such file (run `needlesteer run --out {args.run_dir}` first)")
    rows = read_trace(trace)
    depth = column(rows, "tip_depth_mm")
    contact = column(rows, "contact_force_N")
    friction = column(rows, "shaft_friction_N")
    anchors = column(rows, "anchors")

    fig, force_axis = plt.subplots(figsize=(7.0, 4.0), dpi=120)
    force_axis.plot(depth, contact, color="tab:red", label="tip contact force (phi, normal)")
    force_axis.plot(depth, friction, color="tab:orange", label="shaft friction (psi, axial)")
    force_axis.set_xlabel("tip depth below the entry point (mm)")
    force_axis.set_ylabel("force (N)")
    force_axis.grid(True, alpha=0.3)
    anchor_axis = force_axis.twinx()
    anchor_axis.step(depth, anchors, where="post", color="tab:blue", label="anchors")
    anchor_axis.set_ylabel("anchors")
    anchor_axis.set_ylim(bottom=0, top=max(anchors) + 1)
    lines = force_axis.get_legend_handles_labels()
    more = anchor_axis.get_legend_handles_labels()
    force_axis.legend(lines[0] + more[0], lines[1] + more[1], loc="upper left", fontsize=8)
    if args.title:
        force_axis.set_title(args.title)
    fig.tight_layout()
    out = args.out or os.path.join(args.run_dir, "insertion.png")
    fig.savefig(out)
    print(f"wrote {out}")


if __name__ == "__main__":
    main()
