#!/usr/bin/env python3
"""The Gauss image before and after (the paper's Fig. 2): the unit normals of the faces of the
input and of the result of one real run of the command-line program at its defaults, drawn as
points on the Gauss sphere, one dot per face, its darkness growing with the face's area. Each
hemisphere (normals toward +z, toward -z) is drawn as a disk by Lambert's azimuthal equal-area
projection, so that the density of the dots is that of the normals on the sphere. The input's
normals cover the sphere; the result's lie on curves and in points (its developable pieces).

Usage: make_gauss_image_figure.py PROGRAM INPUT.off OUTPUT.png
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
from figure_meshes import face_normals_and_areas, read_off, run_program  # noqa: E402


def lambert(normals, towards):
    """The normals of the hemisphere around `towards` (+1: +z, -1: -z), projected to a disk of
    radius sqrt(2), seen from outside the sphere."""
    n = normals[towards * normals[:, 2] >= 0]
    z = towards * n[:, 2]
    scale = np.sqrt(2 / (1 + z))  # Lambert, centred on the pole (towards z)
    return towards * n[:, 0] * scale, n[:, 1] * scale, towards * normals[:, 2] >= 0


def main():
    if len(sys.argv) != 4:
        sys.exit(__doc__)
    program, input_mesh, output = sys.argv[1:]
    with tempfile.TemporaryDirectory() as work:
        report = run_program(program, ["--report", "report.json", os.path.abspath(input_mesh), "result.off"], work)
        result = read_off(os.path.join(work, "result.off"))
    meshes = [("input", read_off(input_mesh), report["angle_defects"]["input"]["developable_fraction"]),
              ("result", result, report["angle_defects"]["output"]["developable_fraction"])]
    figure, axes = plt.subplots(1, 4, figsize=(16, 4.4), dpi=110)
    for row, (name, (points, faces), fraction) in enumerate(meshes):
        normals, areas = face_normals_and_areas(points, faces)
        weight = np.clip(areas / np.percentile(areas, 90), 0.15, 1)
        for k, towards in enumerate((1, -1)):
            ax = axes[2 * row + k]
            u, v, kept = lambert(normals, towards)
            ax.add_patch(plt.Circle((0, 0), np.sqrt(2), color="#eef1f5", zorder=0))
            ax.scatter(u, v, s=0.6, c=weight[kept], cmap="Greys", vmin=0, vmax=1, linewidths=0, zorder=1)
            ax.set_xlim(-1.45, 1.45)
            ax.set_ylim(-1.45, 1.45)
            ax.set_aspect("equal")
            ax.set_axis_off()
            ax.set_title("%s (%.0f %% of the vertices developable):\nthe normals toward %sz"
                         % (name, 100 * fraction, "+" if towards > 0 else "-"), fontsize=10)
    figure.suptitle("The Gauss image of %s (%d faces, one dot per face), before and after"
                    % (os.path.basename(input_mesh), len(meshes[0][1][1])), fontsize=12, y=1.04)
    figure.savefig(output, bbox_inches="tight")


if __name__ == "__main__":
    main()
