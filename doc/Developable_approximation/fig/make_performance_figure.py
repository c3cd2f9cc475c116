#!/usr/bin/env python3
"""Time per iteration against mesh size, this package's program against the authors' reference
implementation: the first 20 iterations (the widest cone angles, the costliest) of real runs of
the command-line program at its defaults on the Stanford bunny at three sizes (--iterations 20
--report, all cores), beside the authors' figures for the same iterations on the same kind of
2-core machine (timings.csv of the workplace's reference: serial, and OpenMP with 2 threads).
Prints the ratios.

Usage: make_performance_figure.py PROGRAM TIMINGS.csv OUTPUT.png MESH.off...
  (the meshes of timings.csv: bunny_small.off, bunny.off, bunny_high.off)
Needs Debian's python3-matplotlib.
"""
import csv
import os
import sys
import tempfile

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from figure_meshes import run_program  # noqa: E402


def main():
    if len(sys.argv) < 5:
        sys.exit(__doc__)
    program, timings, output = sys.argv[1:4]
    meshes = sys.argv[4:]
    authors = {}
    for row in csv.DictReader(line for line in open(timings) if not line.startswith("#")):
        if row["basis"] == "first20" and row["omega_min_deg"] == "2.5":
            authors.setdefault(row["build"], {})[row["mesh"]] = (int(row["vertices"]), float(row["total_s"]))
    ours = []
    with tempfile.TemporaryDirectory() as work:
        for mesh in meshes:
            report = run_program(program, ["--iterations", "20", "--threshold", "0", "--report", "report.json",
                                           os.path.abspath(mesh), "result.off"], work)
            name = os.path.splitext(os.path.basename(mesh))[0]
            ours.append((name, report["input"]["vertices"], report["approximation"]["seconds_per_iteration"]))
    figure, ax = plt.subplots(figsize=(7.5, 4.6), dpi=110)
    for build, label, style in (("serial", "authors' program, serial", "s--"),
                                ("openmp2", "authors' program, OpenMP, 2 threads", "^--")):
        points = sorted(authors.get(build, {}).values())
        ax.plot([p[0] for p in points], [p[1] for p in points], style, color="#888888" if build == "serial" else "#555555",
                label=label)
    ax.plot([o[1] for o in ours], [o[2] for o in ours], "o-", color="#d62728", label="this package, 2 threads")
    for name, vertices, seconds in ours:
        theirs = authors.get("openmp2", {}).get(name)
        if theirs:
            ax.annotate("%.1fx faster" % (theirs[1] / seconds), (vertices, seconds), textcoords="offset points",
                        xytext=(6, -12), fontsize=8, color="#d62728")
            print("%s (%d vertices): %.4f s per iteration, authors (OpenMP, 2 threads) %.4f s: %.1fx"
                  % (name, vertices, seconds, theirs[1], theirs[1] / seconds))
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("vertices")
    ax.set_ylabel("seconds per iteration (first 20 iterations)")
    ax.set_title("the Stanford bunny at three sizes, default parameters, 2-core machine", fontsize=11)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=9)
    figure.savefig(output, bbox_inches="tight")


if __name__ == "__main__":
    main()
