#!/usr/bin/env python3
"""What the figure scripts of the manual share: running the command-line program, reading the
meshes it reads and writes (OFF), the normals and areas of their faces, and the result's panel of
the picture it draws (--picture)."""
import json
import os
import subprocess

import numpy as np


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


def face_normals_and_areas(points, faces):
    """The unit normal and the area of every face."""
    cross = np.cross(points[faces[:, 1]] - points[faces[:, 0]], points[faces[:, 2]] - points[faces[:, 0]])
    length = np.linalg.norm(cross, axis=1)
    return cross / np.maximum(length, 1e-300)[:, None], 0.5 * length


def run_program(program, arguments, work):
    """Runs the command-line program in `work` with `arguments`; returns its --report (the arguments
    must name report.json as the report)."""
    subprocess.run([os.path.abspath(program), "--quiet"] + arguments, cwd=work, check=True, stdout=subprocess.DEVNULL)
    return json.load(open(os.path.join(work, "report.json")))


def result_panel(picture, report):
    """The result's panel (the second) of a picture of the program (--picture, PNG), without the
    colour scale below: the picture's layout (write_developability_picture()) is 8 mm margins,
    panels 120 mm wide and 6 mm apart, the colour scale in the 18 mm above the bottom margin;
    `report` is the picture's entry of the --report."""
    per_mm = picture.shape[1] / report["width_mm"]
    left, right = int(per_mm * (8 + 126 - 3)), int(per_mm * (8 + 126 + 120 + 3))
    return picture[:int(per_mm * (report["height_mm"] - 8 - 18)), left:right]
