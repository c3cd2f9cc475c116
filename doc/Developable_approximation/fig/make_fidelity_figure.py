#!/usr/bin/env python3
"""The fidelity controls: how close to the input the result stays, against how developable it
is, from real runs of the command-line program (--hausdorff --report) at its defaults, with the
data term toward the input (--lambda-input 1, 10, 100), with a bound on the distance of every
vertex from its input position (--max-deviation 0.5, 1 and 2 % of the bounding-box diagonal),
with the quality preset (--quality, its bound from the mesh) and with the preset for a tolerance of
1.2 % of the diagonal (--quality --max-deviation). Each run is a point: the Hausdorff distance to the input
(% of the diagonal) across, the share of developable interior vertices up.

Usage: make_fidelity_figure.py PROGRAM INPUT.off OUTPUT.png
Needs Debian's python3-matplotlib.
"""
import os
import sys
import tempfile

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from figure_meshes import read_off, run_program  # noqa: E402


def main():
    if len(sys.argv) != 4:
        sys.exit(__doc__)
    program, input_mesh, output = sys.argv[1:]
    points, _ = read_off(input_mesh)
    diagonal = np.linalg.norm(points.max(axis=0) - points.min(axis=0))
    series = {"defaults": [("defaults", [])],
              "--lambda-input": [("%g" % w, ["--lambda-input", str(w)]) for w in (1, 10, 100)],
              "--max-deviation": [("%g %%" % p, ["--max-deviation", repr(p / 100 * diagonal)]) for p in (2, 1, 0.5)],
              "--quality": [("--quality", ["--quality"])],
              "--quality --max-deviation": [("1.2 %", ["--quality", "--max-deviation", repr(0.012 * diagonal)])]}
    measured = {}
    with tempfile.TemporaryDirectory() as work:
        for name, runs in series.items():
            measured[name] = []
            for label, arguments in runs:
                report = run_program(program, arguments + ["--hausdorff", "--report", "report.json",
                                                           os.path.abspath(input_mesh), "result.off"], work)
                measured[name].append((label, report["hausdorff_distance"]["percent_of_diagonal"],
                                       100 * report["angle_defects"]["output"]["developable_fraction"]))
    figure, ax = plt.subplots(figsize=(7.5, 4.6), dpi=110)
    styles = {"defaults": ("o", "#333333"), "--lambda-input": ("s-", "#1f77b4"),
              "--max-deviation": ("^-", "#d62728"), "--quality": ("*", "#2ca02c"),
              "--quality --max-deviation": ("P", "#9467bd")}
    for name, points in measured.items():
        marker, colour = styles[name]
        x = [p[1] for p in points]
        y = [p[2] for p in points]
        ax.plot(x, y, marker, color=colour, label=name, markersize=9 if name.startswith("--quality") else 6)
        if name in ("--lambda-input", "--max-deviation", "--quality --max-deviation"):
            for label, px, py in points:
                ax.annotate(label, (px, py), textcoords="offset points", xytext=(6, -10), fontsize=8, color=colour)
    ax.set_xlabel("Hausdorff distance to the input (% of the bounding-box diagonal)")
    ax.set_ylabel("developable interior vertices (%)")
    ax.set_title("%s: closer to the input, less developable" % os.path.basename(input_mesh), fontsize=11)
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=9, loc="lower right")
    figure.savefig(output, bbox_inches="tight")


if __name__ == "__main__":
    main()
