#!/usr/bin/env python3
"""The picture of the README, made from a real run of the command-line program on its default
input (CGAL's elephant.off): the input, the developable result cut into its pieces (one colour per
piece), and the cut pattern the program wrote.

Usage: make_readme_figure.py PROGRAM INPUT.off OUTPUT.png
  PROGRAM: the command-line program (build/examples/Developable_approximation/developable_approximation)
  INPUT:   the mesh it runs on by default, run without input (build/cgal_data/data/meshes/elephant.off)
Needs Debian's python3-matplotlib and librsvg2-bin (rsvg-convert).
"""
import os
import subprocess
import sys
import tempfile

import matplotlib
matplotlib.use("Agg")
import matplotlib.image
import matplotlib.pyplot as plt
from mpl_toolkits.mplot3d.art3d import Poly3DCollection


def read_off(path):
    words = open(path).read().split()
    assert words[0] == "OFF"
    nv, nf = int(words[1]), int(words[2])
    numbers = words[4:]
    points = [tuple(float(x) for x in numbers[3 * i:3 * i + 3]) for i in range(nv)]
    faces, at = [], 3 * nv
    for _ in range(nf):
        n = int(numbers[at])
        faces.append([int(i) for i in numbers[at + 1:at + 1 + n]])
        at += n + 1
    return points, faces


def read_pieces_obj(path):
    """The 3D points, and per face its vertex indices and the piece (group) it belongs to."""
    points, faces, piece = [], [], -1
    for line in open(path):
        parts = line.split()
        if not parts:
            continue
        if parts[0] == "v":
            points.append(tuple(float(x) for x in parts[1:4]))
        elif parts[0] == "g":
            piece += 1
        elif parts[0] == "f":
            faces.append(([int(c.split("/")[0]) - 1 for c in parts[1:]], piece))
    return points, faces


def z_up(points):
    """The mesh's y axis is its up direction; matplotlib's is z (a rotation, not a mirror)."""
    return [(x, -z, y) for x, y, z in points]


def draw_mesh(axes, points, faces, colours, title):
    triangles = [[points[i] for i in face] for face in faces]
    collection = Poly3DCollection(triangles, facecolors=colours, edgecolors="none", linewidths=0)
    axes.add_collection3d(collection)
    half = max(max(p[k] for p in points) - min(p[k] for p in points) for k in range(3)) / 2
    for k, set_limits in enumerate((axes.set_xlim, axes.set_ylim, axes.set_zlim)):
        middle = (min(p[k] for p in points) + max(p[k] for p in points)) / 2
        set_limits(middle - half, middle + half)
    axes.set_box_aspect((1, 1, 1), zoom=1.3)
    axes.view_init(elev=12, azim=-60)
    axes.set_axis_off()
    axes.set_title(title, fontsize=12)


def shaded(points, face, base):
    """The colour `base` lit by a light from the viewer's upper left."""
    a, b, c = (points[i] for i in face[:3])
    u = [b[k] - a[k] for k in range(3)]
    v = [c[k] - a[k] for k in range(3)]
    n = [u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]]
    length = sum(x * x for x in n) ** 0.5 or 1
    light = (-0.5, -0.6, 0.6)
    intensity = 0.45 + 0.55 * max(0.0, sum(n[k] * light[k] for k in range(3)) / length)
    return tuple(min(1.0, x * intensity) for x in base)


def main():
    if len(sys.argv) != 4:
        sys.exit(__doc__)
    program, input_mesh, output = sys.argv[1:]
    with tempfile.TemporaryDirectory() as work:
        # Without an input, the program runs on its default mesh and writes the pieces and the pattern.
        subprocess.run([os.path.abspath(program), "--quiet"], cwd=work, check=True,
                       stdout=subprocess.DEVNULL)
        stem = os.path.splitext(os.path.basename(input_mesh))[0]
        pattern_png = os.path.join(work, "pattern.png")
        subprocess.run(["rsvg-convert", "--background-color=white", "-w", "1600", "-o", pattern_png,
                        os.path.join(work, stem + "_pattern.svg")], check=True)
        input_points, input_faces = read_off(input_mesh)
        piece_points, piece_faces = read_pieces_obj(os.path.join(work, stem + "_pieces.obj"))
        input_points, piece_points = z_up(input_points), z_up(piece_points)
        palette = plt.get_cmap("tab20").colors
        figure = plt.figure(figsize=(15, 5), dpi=110)
        left = figure.add_subplot(1, 3, 1, projection="3d")
        draw_mesh(left, input_points, input_faces,
                  [shaded(input_points, f, (0.78, 0.78, 0.80)) for f in input_faces], "the input (CGAL's elephant.off)")
        middle = figure.add_subplot(1, 3, 2, projection="3d")
        draw_mesh(middle, piece_points, [f for f, _ in piece_faces],
                  [shaded(piece_points, f, palette[(7 * p) % len(palette)]) for f, p in piece_faces],
                  f"developable, cut into {1 + max(p for _, p in piece_faces)} flat pieces")
        right = figure.add_subplot(1, 3, 3)
        right.imshow(matplotlib.image.imread(pattern_png))
        right.set_axis_off()
        right.set_title("its cut pattern, nested on four 1 x 0.7 m sheets", fontsize=12)
        figure.tight_layout(rect=(0, 0, 1, 0.95))
        figure.savefig(output)


if __name__ == "__main__":
    main()
