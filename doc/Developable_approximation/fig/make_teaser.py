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
from mpl_toolkits.mplot3d.art3d import Poly3DCollection


def read_off(path):
    words = open(path).read().split()
    assert words[0] == "OFF"
    nv, nf = int(words[1]), int(words[2])
    numbers = words[4:]
    points = np.array([[float(x) for x in numbers[3 * i:3 * i + 3]] for i in range(nv)])
    faces, at = [], 3 * nv
    for _ in range(nf):
        n = int(numbers[at])
        faces.append([int(i) for i in numbers[at + 1:at + 1 + n]])
        at += n + 1
    return points, np.array(faces)


def read_pieces_obj(path):
    """The 3D points, the faces, and per face the piece (OBJ group) it belongs to."""
    points, faces, piece_of, piece = [], [], [], -1
    for line in open(path):
        parts = line.split()
        if not parts:
            continue
        if parts[0] == "v":
            points.append([float(x) for x in parts[1:4]])
        elif parts[0] == "g":
            piece += 1
        elif parts[0] == "f":
            faces.append([int(c.split("/")[0]) - 1 for c in parts[1:4]])
            piece_of.append(piece)
    return np.array(points), np.array(faces), np.array(piece_of)


def angle_defects(points, faces):
    """Per vertex, 2 pi minus the sum of its corner angles (the elephant is closed: every vertex is
    interior)."""
    total = np.zeros(len(points))
    for k in range(3):
        a, b, c = points[faces[:, k]], points[faces[:, (k + 1) % 3]], points[faces[:, (k + 2) % 3]]
        u, v = b - a, c - a
        cosine = np.einsum("ij,ij->i", u, v) / (np.linalg.norm(u, axis=1) * np.linalg.norm(v, axis=1))
        np.add.at(total, faces[:, k], np.arccos(np.clip(cosine, -1, 1)))
    return 2 * np.pi - total


def z_up(points):
    """The mesh's y axis is its up direction; matplotlib's is z (a rotation, not a mirror)."""
    return np.stack([points[:, 0], -points[:, 2], points[:, 1]], axis=1)


def lit(points, faces, colours):
    """Face colours lit by a light from the viewer's upper left."""
    normals = np.cross(points[faces[:, 1]] - points[faces[:, 0]], points[faces[:, 2]] - points[faces[:, 0]])
    normals /= np.maximum(np.linalg.norm(normals, axis=1), 1e-300)[:, None]
    light = np.array([-0.5, -0.6, 0.6]) / np.linalg.norm([-0.5, -0.6, 0.6])
    intensity = 0.5 + 0.5 * np.maximum(0, normals @ light)
    return np.clip(colours[:, :3] * intensity[:, None], 0, 1)


def draw_mesh(axes, points, faces, colours, title):
    axes.add_collection3d(Poly3DCollection(points[faces], facecolors=colours, edgecolors="none", linewidths=0))
    half = (points.max(axis=0) - points.min(axis=0)).max() / 2
    middle = (points.max(axis=0) + points.min(axis=0)) / 2
    axes.set_xlim(middle[0] - half, middle[0] + half)
    axes.set_ylim(middle[1] - half, middle[1] + half)
    axes.set_zlim(middle[2] - half, middle[2] + half)
    axes.set_box_aspect((1, 1, 1), zoom=1.9)
    axes.view_init(elev=12, azim=-60)
    axes.set_axis_off()
    axes.set_title(title, fontsize=11)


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
