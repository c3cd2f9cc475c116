#!/usr/bin/env python3
"""Time per iteration against mesh size, this package against the authors' reference
implementation: the first 20 iterations (the widest cone angles, the costliest) at the paper's
defaults on the Stanford bunny at three sizes, as one run of the benchmark
developable_approximation_speed printed them (its table of seconds per iteration: the parallel
rows at omega_min 2.5 of the first 20 iterations), beside the authors' figures for the same
iterations on the same kind of 2-core machine (timings.csv of the workplace's reference: serial,
and OpenMP with 2 threads). Prints the ratios.

Usage: make_performance_figure.py SPEED_OUTPUT.txt TIMINGS.csv OUTPUT.png
  SPEED_OUTPUT.txt: what build/benchmark/Developable_approximation/developable_approximation_speed printed
Needs Debian's python3-matplotlib.
"""
import csv
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

BUNNIES = ("bunny_small", "bunny", "bunny_high")


def ours(speed_output):
    """Per bunny: (vertices, seconds per iteration) of the first 20 iterations, parallel, 2.5 deg."""
    found = {}
    for line in open(speed_output):
        words = line.split()
        # mesh V omega run its nbhd fit global total ...
        if len(words) > 8 and words[0] in BUNNIES and words[2] == "2.5" and words[3] == "par" and words[4] in ("1-20", "20"):
            found[words[0]] = (int(words[1]), float(words[8]))
    missing = [b for b in BUNNIES if b not in found]
    if missing:
        sys.exit("no first-20 parallel row at omega_min 2.5 for %s in %s" % (", ".join(missing), speed_output))
    return found


def main():
    if len(sys.argv) != 4:
        sys.exit(__doc__)
    speed_output, timings, output = sys.argv[1:]
    authors = {}
    for row in csv.DictReader(line for line in open(timings) if not line.startswith("#")):
        if row["basis"] == "first20" and row["omega_min_deg"] == "2.5":
            authors.setdefault(row["build"], {})[row["mesh"]] = (int(row["vertices"]), float(row["total_s"]))
    measured = ours(speed_output)
    figure, ax = plt.subplots(figsize=(7.5, 4.6), dpi=110)
    for build, label, style, colour in (("serial", "authors' program, serial", "s--", "#888888"),
                                        ("openmp2", "authors' program, OpenMP, 2 threads", "^--", "#555555")):
        points = sorted(authors.get(build, {}).values())
        ax.plot([p[0] for p in points], [p[1] for p in points], style, color=colour, label=label)
    points = [measured[b] for b in BUNNIES]
    ax.plot([p[0] for p in points], [p[1] for p in points], "o-", color="#d62728", label="this package, 2 threads")
    for name in BUNNIES:
        vertices, seconds = measured[name]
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
    ax.set_title("the Stanford bunny at three sizes, paper's defaults, 2-core machine", fontsize=11)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=9)
    figure.savefig(output, bbox_inches="tight")


if __name__ == "__main__":
    main()
