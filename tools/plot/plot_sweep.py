#!/usr/bin/python3
"""Plots one `needlesteer sweep`: the target and path errors (mean and max) against the swept
value, read from DIR/sweep.csv (the paper's sensitivity studies).

usage: plot_sweep.py SWEEP_DIR [--out FILE.png] [--title TEXT]   (default SWEEP_DIR/sweep.png)
"""
import argparse
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")  # files only, no display
import matplotlib.pyplot as plt  # noqa: E402


def number(text):
    try:
        return float(text)
    except ValueError:
        return float("nan")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("sweep_dir")
    parser.add_argument("--out")
    parser.add_argument("--title", default="")
    args = parser.parse_args()
    table = os.path.join(args.sweep_dir, "sweep.csv")
    if not os.path.isfile(table):
        sys.exit(f"{table}: no such file (run `needlesteer sweep --out {args.sweep_dir}` first)")
    with open(table, newline="") as f:
        reader = csv.DictReader(f)
        key = reader.fieldnames[0]
        rows = list(reader)
    x = [number(r[key]) for r in rows]
    fig, ax = plt.subplots(figsize=(6, 4))
    for column, style in (("target_error_mean_mm", "o-"), ("target_error_max_mm", "o--"),
                          ("path_error_mean_mm", "s-"), ("path_error_max_mm", "s--")):
        ax.plot(x, [number(r[column]) for r in rows], style, label=column.replace("_mm", ""))
    if min(x) > 0 and max(x) / min(x) >= 50:
        ax.set_xscale("log")
    for xi, r in zip(x, rows):
        if r["completed"] != "true":
            ax.annotate("fault", (xi, 0), textcoords="offset points", xytext=(0, 5), ha="center")
    ax.set_xlabel(key)
    ax.set_ylabel("error (mm)")
    ax.set_title(args.title or f"sweep of {key}")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8)
    out = args.out or os.path.join(args.sweep_dir, "sweep.png")
    fig.tight_layout()
    fig.savefig(out, dpi=120)
    print(out)


if __name__ == "__main__":
    main()
