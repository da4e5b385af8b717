#!/usr/bin/python3
"""Plots one `needlesteer bench`: the inverse step's median time against the gel's nodes, per
compliance mode, with the compliance worker's refresh time (async), read from DIR/bench.json.

usage: plot_bench.py BENCH_DIR [--out FILE.png]   (default BENCH_DIR/bench.png)
"""
import argparse
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")  # files only, no display
import matplotlib.pyplot as plt  # noqa: E402

# The paper's Fig. 8 (GPU compliance): total step time (ms) against nodes.
PAPER = {600: 8.9, 1800: 24.43}


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("bench_dir")
    parser.add_argument("--out")
    args = parser.parse_args()
    path = os.path.join(args.bench_dir, "bench.json")
    if not os.path.isfile(path):
        sys.exit(f"{path}: no such file (run `needlesteer bench --out {args.bench_dir}` first)")
    with open(path) as f:
        records = json.load(f)["records"]
    fig, ax = plt.subplots(figsize=(6.5, 4.2))
    for mode, style in (("sync", "s-"), ("async", "o-")):
        rows = sorted((r for r in records if r["mode"] == mode), key=lambda r: r["nodes"])
        if rows:
            ax.plot([r["nodes"] for r in rows], [r["step_ms_median"] for r in rows], style,
                    label=f"{mode}: control step (median)")
    rows = sorted((r for r in records if r["mode"] == "async"), key=lambda r: r["nodes"])
    if rows:
        ax.plot([r["nodes"] for r in rows], [r["worker_refresh_ms_median"] for r in rows], "o:",
                label="async: worker refresh (median)")
    ax.plot(list(PAPER), list(PAPER.values()), "k^--", label="paper, Fig. 8 (GPU)")
    ax.axhline(25.0, color="grey", lw=0.8, ls="--", label="40 Hz period")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("gel nodes")
    ax.set_ylabel("time (ms)")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(args.out or os.path.join(args.bench_dir, "bench.png"), dpi=120)


if __name__ == "__main__":
    main()
