#!/usr/bin/env python3
"""What the figure scripts of the manual share: reading the meshes the command-line program reads
and writes (OFF, and its pieces as OBJ groups), the angle defect of every vertex, and drawing a
mesh shaded by a colour per face, lit, with matplotlib (Debian's python3-matplotlib)."""
import matplotlib
matplotlib.use("Agg")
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


def draw_mesh(axes, points, faces, colours, title, zoom=1.9):
    axes.add_collection3d(Poly3DCollection(points[faces], facecolors=colours, edgecolors="none", linewidths=0))
    half = (points.max(axis=0) - points.min(axis=0)).max() / 2
    middle = (points.max(axis=0) + points.min(axis=0)) / 2
    axes.set_xlim(middle[0] - half, middle[0] + half)
    axes.set_ylim(middle[1] - half, middle[1] + half)
    axes.set_zlim(middle[2] - half, middle[2] + half)
    axes.set_box_aspect((1, 1, 1), zoom=zoom)
    axes.view_init(elev=12, azim=-60)
    axes.set_axis_off()
    axes.set_title(title, fontsize=11)
