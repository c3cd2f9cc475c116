#!/usr/bin/env python3
"""The effect of one parameter of the method (the paper's Figs. 3 and 4: the minimum cone angle
omega_min, the neighbourhood radius r), made from real runs of the command-line program at the
defaults but for OPTION set to each of VALUES: the result panel of each run's own picture
(--picture: shaded by the |angle defect| of the vertices, on a scale set by the input, hence the
same for all runs), titled with the value and the Hausdorff distance to the input that the
program reports (--hausdorff --report).

Usage: make_parameter_figure.py PROGRAM INPUT.off OUTPUT.png OPTION VALUE...
  e.g. make_parameter_figure.py PROGRAM bunny.off cone_angle_bunny.png --min-angle 2.5 5 10 20
Needs Debian's python3-matplotlib.
"""
import math
import os
import sys
import tempfile

import matplotlib
matplotlib.use("Agg")
import matplotlib.image
import matplotlib.pyplot as plt

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from figure_meshes import result_panel, run_program  # noqa: E402

LABELS = {"--min-angle": "$\\omega_{min}$ = %s°", "--radius": "$r$ = %s", "--start-angle": "$\\omega_{start}$ = %s°"}


def main():
    if len(sys.argv) < 6:
        sys.exit(__doc__)
    program, input_mesh, output, option = sys.argv[1:5]
    values = sys.argv[5:]
    results = []
    with tempfile.TemporaryDirectory() as work:
        for value in values:
            report = run_program(program, [option, value, "--hausdorff", "--picture", "picture.png",
                                           "--report", "report.json", os.path.abspath(input_mesh), "result.off"], work)
            results.append((value, report, matplotlib.image.imread(os.path.join(work, "picture.png"))))
    figure, axes = plt.subplots(1, len(results), figsize=(4 * len(results), 4.6), dpi=110)
    for ax, (value, report, picture) in zip(axes, results):
        ax.imshow(result_panel(picture, report["picture"]))
        ax.set_axis_off()
        ax.set_title((LABELS.get(option, option + " %s") % value) + ": Hausdorff %.2f %%"
                     % report["hausdorff_distance"]["percent_of_diagonal"], fontsize=12)
    maximum = math.degrees(results[0][1]["picture"]["colour_scale_maximum"])
    figure.text(0.5, 0.0, "shaded as in the program's picture: |angle defect| from 0 (pale blue-grey) to %.2f degrees "
                "or more (dark red)" % maximum, ha="center", fontsize=10)
    figure.savefig(output, bbox_inches="tight")


if __name__ == "__main__":
    main()
