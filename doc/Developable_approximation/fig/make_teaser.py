#!/usr/bin/env python3
"""The teaser of the manual and the README, made from one real run of the command-line program:
CGAL's elephant.off at 300 mm, made developable, cut into pieces and merged into few large ones
(--merge), written as a cut pattern with a 3 mm allowance on 600 x 400 mm sheets. Left, the
program's own picture (--picture): the input and the result shaded by the angle defect of their
vertices, and the pieces; right, the pattern's sheets as the program wrote them (rendered by
rsvg-convert). The pattern's title takes its figures from the program's --report.

Usage: make_teaser.py PROGRAM INPUT.off OUTPUT.png
  PROGRAM: the command-line program (build/examples/Developable_approximation/developable_approximation)
  INPUT:   CGAL's elephant.off (build/cgal_data/data/meshes/elephant.off)
Needs Debian's python3-matplotlib and librsvg2-bin (rsvg-convert).
"""
import json
import os
import subprocess
import sys
import tempfile

import matplotlib
matplotlib.use("Agg")
import matplotlib.image
import matplotlib.pyplot as plt


def main():
    if len(sys.argv) != 4:
        sys.exit(__doc__)
    program, input_mesh, output = sys.argv[1:]
    with tempfile.TemporaryDirectory() as work:
        subprocess.run([os.path.abspath(program), "--quiet", "--merge", "--size", "300", "--sheet", "600x400",
                        "--allowance", "3", "--pieces", "pieces.obj", "--pattern", "pattern.svg",
                        "--picture", "picture.png", "--report", "report.json", os.path.abspath(input_mesh),
                        "developable.off"],
                       cwd=work, check=True, stdout=subprocess.DEVNULL)
        report = json.load(open(os.path.join(work, "report.json")))
        pattern_png = os.path.join(work, "pattern.png")
        subprocess.run(["rsvg-convert", "--background-color=white", "-w", "1600", "-o", pattern_png,
                        os.path.join(work, "pattern.svg")], check=True)
        picture = matplotlib.image.imread(os.path.join(work, "picture.png"))
        pattern_image = matplotlib.image.imread(pattern_png)

    # The picture above, the pattern below, each as wide as the figure.
    heights = (picture.shape[0] / picture.shape[1], pattern_image.shape[0] / pattern_image.shape[1])
    figure = plt.figure(figsize=(14, 14 * (heights[0] + heights[1]) + 0.6), dpi=110)
    grid = figure.add_gridspec(2, 1, height_ratios=heights, hspace=0.08)
    top = figure.add_subplot(grid[0])
    top.imshow(picture)
    top.set_axis_off()
    pattern = report["pattern"]
    bottom = figure.add_subplot(grid[1])
    bottom.imshow(pattern_image)
    bottom.set_axis_off()
    bottom.set_title("their cut pattern: %d sheets of %.0f x %.0f %s, 3 mm seam allowance, seams coded, folds marked"
                     % (pattern["sheets"], pattern["sheet_width"], pattern["sheet_height"], pattern["unit"]), fontsize=12)
    figure.savefig(output, bbox_inches="tight")


if __name__ == "__main__":
    main()
