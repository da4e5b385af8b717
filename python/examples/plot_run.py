#!/usr/bin/env python3
"""The default scenario run with the inverse controller and with the rigid-model baseline, and the
tip's error along the insertion of both plotted: a few lines of the needlesteer module.

  PYTHONPATH=build/python /usr/bin/python3 python/examples/plot_run.py [--nodes N]
      [--max-steps N] [--out errors.png]
"""
import argparse

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import needlesteer  # noqa: E402

parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("--nodes", type=int, default=600, help="the gel mesh's target node count")
parser.add_argument("--max-steps", type=int, default=0, help="stop after N steps (0: the whole)")
parser.add_argument("--out", default="errors.png")
arguments = parser.parse_args()

scenario = needlesteer.load_scenario(overrides=[f"gel.target_nodes={arguments.nodes}"])
figure, axes = plt.subplots(figsize=(7, 4))
for controller in ("inverse", "rigid"):
    run = needlesteer.run(scenario, controller=controller, max_steps=arguments.max_steps)
    trace, summary = run["trace"], run["summary"]
    axes.plot(trace["tip_depth_m"] * 1e3, trace["target_error_m"] * 1e3,
              label=f"{controller}: mean {summary['target_error_mean_mm']:.3f} mm, "
                    f"max {summary['target_error_max_mm']:.3f} mm")
axes.set_xlabel("tip depth in the gel (mm)")
axes.set_ylabel("tip error |t(c) - tip| (mm)")
axes.set_title(f"{scenario.source}, {arguments.nodes} nodes")
axes.legend()
figure.tight_layout()
figure.savefig(arguments.out, dpi=120)
print(f"wrote {arguments.out}")
