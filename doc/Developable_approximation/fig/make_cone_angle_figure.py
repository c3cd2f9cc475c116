#!/usr/bin/env python3
"""The effect of the minimum cone angle omega_min (the paper's main control, its Fig. 3), made from
real runs of the command-line program at the defaults but for --min-angle 2.5, 5, 10 and 20
degrees: each result shaded by the angle defect of its vertices (as in the teaser), titled with the
developable fraction and the Hausdorff distance to the input that the program reports
(--hausdorff --report).

Usage: make_cone_angle_figure.py PROGRAM INPUT.off OUTPUT.png
Needs Debian's python3-matplotlib.
"""
import json
import os
import subprocess
import sys
import tempfile

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from figure_meshes import angle_defects, draw_mesh, lit, read_off, z_up  # noqa: E402

ANGLES = (2.5, 5, 10, 20)


def main():
    if len(sys.argv) != 4:
        sys.exit(__doc__)
    program, input_mesh, output = sys.argv[1:]
    results = []
    with tempfile.TemporaryDirectory() as work:
        for angle in ANGLES:
            subprocess.run([os.path.abspath(program), "--quiet", "--min-angle", str(angle), "--hausdorff",
                            "--report", "report.json", os.path.abspath(input_mesh), "result.off"],
                           cwd=work, check=True, stdout=subprocess.DEVNULL)
            report = json.load(open(os.path.join(work, "report.json")))
            points, faces = read_off(os.path.join(work, "result.off"))
            results.append((angle, report, points, faces))
    scale = matplotlib.colors.Normalize(vmin=0, vmax=0.05)
    colour_map = plt.get_cmap("inferno_r")
    figure = plt.figure(figsize=(16, 4.8), dpi=110)
    for column, (angle, report, points, faces) in enumerate(results):
        defect = np.abs(angle_defects(points, faces))
        colours = colour_map(scale(defect[faces].mean(axis=1)))
        points = z_up(points)
        draw_mesh(figure.add_subplot(1, len(results), column + 1, projection="3d"), points, faces,
                  lit(points, faces, colours),
                  "$\\omega_{min}$ = %g°\n%.0f %% developable, Hausdorff %.2f %%"
                  % (angle, 100 * report["angle_defects"]["output"]["developable_fraction"],
                     report["hausdorff_distance"]["percent_of_diagonal"]), zoom=1.25)
    bar = figure.colorbar(matplotlib.cm.ScalarMappable(norm=scale, cmap=colour_map), ax=figure.axes,
                          orientation="horizontal", fraction=0.035, pad=0.0, aspect=40, shrink=0.5, extend="max")
    bar.set_label("|angle defect| (rad)", fontsize=9)
    figure.savefig(output, bbox_inches="tight")


if __name__ == "__main__":
    main()
