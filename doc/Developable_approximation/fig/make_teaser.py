#!/usr/bin/env python3
"""The teaser of the manual and the README, made from one real run of the command-line program:
CGAL's elephant.off at 300 mm, made developable, cut into pieces and merged into few large ones
(--merge), written as a cut pattern with a 3 mm allowance on 600 x 400 mm sheets. Four panels: the
input and the result shaded by the angle defect of their vertices (the discrete Gauss curvature,
computed here from the meshes the program read and wrote: 2 pi minus the angles around a vertex),
the pieces (one colour per piece), and the pattern's sheets as the program wrote them (rendered by
rsvg-convert). The titles take their figures from the program's --report.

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
import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from figure_meshes import angle_defects, draw_mesh, lit, read_off, read_pieces_obj, z_up  # noqa: E402


def main():
    if len(sys.argv) != 4:
        sys.exit(__doc__)
    program, input_mesh, output = sys.argv[1:]
    with tempfile.TemporaryDirectory() as work:
        subprocess.run([os.path.abspath(program), "--quiet", "--merge", "--size", "300", "--sheet", "600x400",
                        "--allowance", "3", "--pieces", "pieces.obj", "--pattern", "pattern.svg",
                        "--report", "report.json", os.path.abspath(input_mesh), "developable.off"],
                       cwd=work, check=True, stdout=subprocess.DEVNULL)
        report = json.load(open(os.path.join(work, "report.json")))
        pattern_png = os.path.join(work, "pattern.png")
        subprocess.run(["rsvg-convert", "--background-color=white", "-w", "1800", "-o", pattern_png,
                        os.path.join(work, "pattern.svg")], check=True)
        input_points, input_faces = read_off(input_mesh)
        output_points, output_faces = read_off(os.path.join(work, "developable.off"))
        piece_points, piece_faces, piece_of = read_pieces_obj(os.path.join(work, "pieces.obj"))
        pattern_image = matplotlib.image.imread(pattern_png)

    # One scale of angle defect for both meshes: |K| up to 0.05 rad (a vertex under 0.01 rad is
    # counted as developable by the package's measures).
    scale = matplotlib.colors.Normalize(vmin=0, vmax=0.05)
    colour_map = plt.get_cmap("inferno_r")
    figure = plt.figure(figsize=(16, 4.6), dpi=110)
    grid = figure.add_gridspec(1, 4, width_ratios=(1, 1, 1, 1.5))
    for column, (points, faces, title) in enumerate(
            [(input_points, input_faces, "the input (CGAL's elephant.off):\nangle defect at the vertices"),
             (output_points, output_faces, "developable: %.0f %% of the vertices,\nafter %d iterations"
              % (100 * report["angle_defects"]["output"]["developable_fraction"],
                 report["approximation"]["iterations"]))]):
        defect = np.abs(angle_defects(points, faces))
        colours = colour_map(scale(defect[faces].mean(axis=1)))
        points = z_up(points)
        draw_mesh(figure.add_subplot(grid[column], projection="3d"), points, faces, lit(points, faces, colours), title)
    points = z_up(piece_points)
    palette = np.array(plt.get_cmap("tab20").colors)
    colours = palette[(7 * piece_of) % len(palette)]
    draw_mesh(figure.add_subplot(grid[2], projection="3d"), points, piece_faces, lit(points, piece_faces, colours),
              "cut and merged into %d pieces,\neach flat within 0.5 %% strain" % report["pieces"]["number"])
    pattern = report["pattern"]
    right = figure.add_subplot(grid[3])
    right.imshow(pattern_image)
    right.set_axis_off()
    right.set_title("their cut pattern: %d sheets of %.0f x %.0f %s,\n3 mm seam allowance, seams coded, folds marked"
                    % (pattern["sheets"], pattern["sheet_width"], pattern["sheet_height"], pattern["unit"]), fontsize=11)
    bar = figure.colorbar(matplotlib.cm.ScalarMappable(norm=scale, cmap=colour_map), ax=figure.axes[:2],
                          orientation="horizontal", fraction=0.035, pad=0.0, aspect=30, shrink=0.6, extend="max")
    bar.set_label("|angle defect| (rad)", fontsize=9)
    figure.savefig(output, bbox_inches="tight")


if __name__ == "__main__":
    main()
