# Copyright (c) 2026 The Developable_approximation authors.
# SPDX-License-Identifier: GPL-3.0-or-later
#
# Shared fixtures and helpers of the tests of the Python module `developable`: meshes generated in
# code (a cube, an open cylinder, an icosphere with bumps, a flat grid), a small OFF reader and
# writer, CGAL's demo meshes (through the environment variable CGAL_DATA_DIR, e.g.
# build/cgal_data/data) and the command-line program (DEVELOPABLE_CLI), and independent
# computations on (V, F) that the tests compare the module's results with.
#
# Run (from the repository's root):
#   PYTHONPATH=build/python DEVELOPABLE_CLI=build/examples/Developable_approximation/developable_approximation \
#   CGAL_DATA_DIR=build/cgal_data/data python3 -m pytest -q test/python
# The tests that need CGAL's meshes or the program are skipped when their variable is not set.

import math
import os
import pathlib

import numpy as np
import pytest

import developable  # noqa: F401  (a missing module is an error of the whole suite, not a skip)

HERE = pathlib.Path(__file__).resolve().parent
REPOSITORY = HERE.parent.parent
EXAMPLE = REPOSITORY / "examples" / "python" / "developable_chain.py"


# ---------------------------------------------------------------------------------------------
# Generated meshes. Each returns (V float64 (n, 3), F int64 (m, 3)), faces oriented consistently.

def cube_mesh(size=1.0, center=(0.0, 0.0, 0.0)):
    """The cube [-size/2, size/2]^3 about `center`: 8 vertices, 12 triangles, normals outward."""
    h = 0.5 * size
    # vertex index = x + 2 y + 4 z, each coordinate bit 0 -> -h, 1 -> +h
    V = np.array([[(-h, h)[i & 1], (-h, h)[(i >> 1) & 1], (-h, h)[(i >> 2) & 1]] for i in range(8)],
                 dtype=np.float64) + np.asarray(center, dtype=np.float64)
    quads = [(0, 2, 3, 1),  # z = -h, normal -z
             (4, 5, 7, 6),  # z = +h, normal +z
             (0, 1, 5, 4),  # y = -h, normal -y
             (2, 6, 7, 3),  # y = +h, normal +y
             (0, 4, 6, 2),  # x = -h, normal -x
             (1, 3, 7, 5)]  # x = +h, normal +x
    F = []
    for a, b, c, d in quads:
        F += [(a, b, c), (a, c, d)]
    return V, np.array(F, dtype=np.int64)


def open_cylinder(n=24, k=6, radius=1.0, height=2.0):
    """An open cylinder (no caps) of `n` vertices around and `k` rows of quads, each split into two
    triangles: vertex j * n + i is at angle 2 pi i / n and height j * height / k. Normals outward.
    Returns V, F and the k vertical edges of the line i = 0 (a seam that opens it)."""
    angles = 2 * np.pi * np.arange(n) / n
    V = np.array([[radius * math.cos(a), radius * math.sin(a), height * j / k]
                  for j in range(k + 1) for a in angles], dtype=np.float64)
    F = []
    for j in range(k):
        for i in range(n):
            i1 = (i + 1) % n
            a, b, c, d = j * n + i, j * n + i1, (j + 1) * n + i1, (j + 1) * n + i
            F += [(a, b, c), (a, c, d)]
    seam = np.array([(j * n, (j + 1) * n) for j in range(k)], dtype=np.int64)
    return V, np.array(F, dtype=np.int64), seam


def icosphere(subdivisions=3, radius=1.0, bumps=0.0, frequency=3):
    """A unit icosphere (20 * 4^subdivisions faces), its radius modulated by
    1 + bumps * sin(f x) sin(f y) sin(f z) on the unit sphere (no bump if bumps = 0: convex)."""
    t = (1.0 + math.sqrt(5.0)) / 2.0
    verts = [(-1, t, 0), (1, t, 0), (-1, -t, 0), (1, -t, 0), (0, -1, t), (0, 1, t), (0, -1, -t),
             (0, 1, -t), (t, 0, -1), (t, 0, 1), (-t, 0, -1), (-t, 0, 1)]
    verts = [np.array(v, dtype=np.float64) / np.linalg.norm(v) for v in verts]
    faces = [(0, 11, 5), (0, 5, 1), (0, 1, 7), (0, 7, 10), (0, 10, 11), (1, 5, 9), (5, 11, 4),
             (11, 10, 2), (10, 7, 6), (7, 1, 8), (3, 9, 4), (3, 4, 2), (3, 2, 6), (3, 6, 8),
             (3, 8, 9), (4, 9, 5), (2, 4, 11), (6, 2, 10), (8, 6, 7), (9, 8, 1)]
    for _ in range(subdivisions):
        midpoint = {}

        def middle(a, b):
            key = (min(a, b), max(a, b))
            if key not in midpoint:
                m = verts[a] + verts[b]
                verts.append(m / np.linalg.norm(m))
                midpoint[key] = len(verts) - 1
            return midpoint[key]

        new_faces = []
        for a, b, c in faces:
            ab, bc, ca = middle(a, b), middle(b, c), middle(c, a)
            new_faces += [(a, ab, ca), (b, bc, ab), (c, ca, bc), (ab, bc, ca)]
        faces = new_faces
    U = np.array(verts)
    scale = 1.0 + bumps * np.sin(frequency * U[:, 0]) * np.sin(frequency * U[:, 1]) * np.sin(frequency * U[:, 2])
    return radius * U * scale[:, None], np.array(faces, dtype=np.int64)


def plane_grid(nx=12, ny=9, jitter=0.25, seed=7):
    """A flat grid of nx x ny vertices in a tilted plane, the inner vertices jittered within the
    plane (so the triangles are all different); every vertex lies exactly in the plane up to the
    rounding of its coordinates. Returns V, F and the plane's unit normal."""
    rng = np.random.default_rng(seed)
    u = np.array([1.0, 0.3, -0.2])
    u /= np.linalg.norm(u)
    normal = np.cross(u, np.array([0.1, 1.0, 0.4]))
    normal /= np.linalg.norm(normal)
    w = np.cross(normal, u)
    V, F = [], []
    for j in range(ny):
        for i in range(nx):
            s, t = float(i), float(j)
            if 0 < i < nx - 1 and 0 < j < ny - 1:
                s += rng.uniform(-jitter, jitter)
                t += rng.uniform(-jitter, jitter)
            V.append(0.1 * (s * u + t * w) + np.array([0.5, -0.25, 2.0]))
    for j in range(ny - 1):
        for i in range(nx - 1):
            a, b, c, d = j * nx + i, j * nx + i + 1, (j + 1) * nx + i + 1, (j + 1) * nx + i
            F += [(a, b, c), (a, c, d)]
    return np.array(V), np.array(F, dtype=np.int64), normal


# ---------------------------------------------------------------------------------------------
# OFF files.

def read_off(path):
    """Reads a triangle mesh in OFF (as CGAL's demo meshes and the program's output are): returns
    V float64 (n, 3) (Python's float(), exact for 17-digit output) and F int64 (m, 3)."""
    with open(path) as f:
        lines = [line.split("#", 1)[0].strip() for line in f]
    lines = [line for line in lines if line]
    header = lines[0].split()
    if not header or header[0] != "OFF":
        raise ValueError("%s: not an OFF file" % path)
    counts = header[1:] if len(header) > 1 else lines[1].split()
    start = 1 if len(header) > 1 else 2
    n, m = int(counts[0]), int(counts[1])
    V = np.array([[float(x) for x in lines[start + i].split()[:3]] for i in range(n)], dtype=np.float64)
    F = []
    for line in lines[start + n:start + n + m]:
        values = [int(x) for x in line.split()]
        if values[0] != 3:
            raise ValueError("%s: a face that is not a triangle" % path)
        F.append(values[1:4])
    return V.reshape(n, 3), np.array(F, dtype=np.int64).reshape(m, 3)


def write_off(path, V, F):
    """Writes (V, F) as OFF with repr() coordinates (they read back exactly)."""
    with open(path, "w") as f:
        f.write("OFF\n%d %d 0\n" % (len(V), len(F)))
        for p in V:
            f.write("%r %r %r\n" % (float(p[0]), float(p[1]), float(p[2])))
        for t in F:
            f.write("3 %d %d %d\n" % (int(t[0]), int(t[1]), int(t[2])))


# ---------------------------------------------------------------------------------------------
# Environment: CGAL's demo meshes and the command-line program.

_MESH_CACHE = {}


@pytest.fixture(scope="session")
def cgal_meshes():
    """The folder of CGAL's demo meshes, $CGAL_DATA_DIR/meshes; skips if the variable is not set."""
    data = os.environ.get("CGAL_DATA_DIR")
    if not data:
        pytest.skip("CGAL_DATA_DIR is not set (CGAL's demo meshes, e.g. build/cgal_data/data)")
    folder = pathlib.Path(data) / "meshes"
    assert folder.is_dir(), "CGAL_DATA_DIR=%s has no meshes/ folder" % data
    return folder


@pytest.fixture(scope="session")
def cgal_mesh(cgal_meshes):
    """cgal_mesh("fandisk.off") -> fresh copies (V, F) of that demo mesh (read once)."""
    def load(name):
        if name not in _MESH_CACHE:
            _MESH_CACHE[name] = read_off(cgal_meshes / name)
        V, F = _MESH_CACHE[name]
        return V.copy(), F.copy()
    return load


@pytest.fixture(scope="session")
def cli():
    """The path of the command-line program, $DEVELOPABLE_CLI; skips if the variable is not set."""
    path = os.environ.get("DEVELOPABLE_CLI")
    if not path:
        pytest.skip("DEVELOPABLE_CLI is not set (build/examples/Developable_approximation/developable_approximation)")
    assert os.access(path, os.X_OK), "DEVELOPABLE_CLI=%s is not an executable" % path
    return path


# ---------------------------------------------------------------------------------------------
# Independent computations on (V, F).

def unique_edges(F):
    """The edges of F as a sorted (k, 2) int64 array of rows (i, j), i < j."""
    F = np.asarray(F, dtype=np.int64)
    e = np.concatenate([F[:, [0, 1]], F[:, [1, 2]], F[:, [2, 0]]])
    e.sort(axis=1)
    return np.unique(e, axis=0)


def edge_faces(F):
    """{(i, j) with i < j: [faces of the edge]}."""
    result = {}
    for f, (a, b, c) in enumerate(np.asarray(F).tolist()):
        for i, j in ((a, b), (b, c), (c, a)):
            result.setdefault((min(i, j), max(i, j)), []).append(f)
    return result


def border_vertices(F, n):
    """Boolean mask of the vertices on an edge with one face."""
    mask = np.zeros(n, dtype=bool)
    for (i, j), faces in edge_faces(F).items():
        if len(faces) == 1:
            mask[i] = mask[j] = True
    return mask


def face_normals(V, F):
    n = np.cross(V[F[:, 1]] - V[F[:, 0]], V[F[:, 2]] - V[F[:, 0]])
    return n / np.linalg.norm(n, axis=1)[:, None]


def dihedral_angles(V, F):
    """{interior edge: (angle between its faces' normals in degrees, +1 convex / -1 concave)}."""
    N = face_normals(V, F)
    result = {}
    for (i, j), faces in edge_faces(F).items():
        if len(faces) != 2:
            continue
        f, g = faces
        angle = math.degrees(math.acos(max(-1.0, min(1.0, float(np.dot(N[f], N[g]))))))
        other = [v for v in F[g] if v != i and v != j][0]
        side = float(np.dot(N[f], V[other] - V[i]))  # below face f's plane: convex (mountain)
        result[(i, j)] = (angle, 1 if side < 0 else -1)
    return result


def edge_set(rows):
    return {(int(a), int(b)) for a, b in np.asarray(rows).reshape(-1, 2)}


def inter_patch_edges(F, face_patch):
    """The edges whose two faces are in different patches."""
    return {e for e, faces in edge_faces(F).items()
            if len(faces) == 2 and face_patch[faces[0]] != face_patch[faces[1]]}


def uv_edge_strains(V, F, uv):
    """Per face and side (m, 3): |l_flat / l_3D - 1| of side (c, c+1), from the corners' uv."""
    strains = np.empty((len(F), 3))
    for c in range(3):
        d = (c + 1) % 3
        l3 = np.linalg.norm(V[F[:, d]] - V[F[:, c]], axis=1)
        l2 = np.linalg.norm(uv[:, d] - uv[:, c], axis=1)
        strains[:, c] = np.abs(l2 / l3 - 1.0)
    return strains


def signed_uv_areas(uv):
    a, b, c = uv[:, 0], uv[:, 1], uv[:, 2]
    return 0.5 * ((b[:, 0] - a[:, 0]) * (c[:, 1] - a[:, 1]) - (b[:, 1] - a[:, 1]) * (c[:, 0] - a[:, 0]))


def copies(*arrays):
    return [np.array(a, copy=True) for a in arrays]


def assert_unchanged(originals, arrays):
    """Every array equals its copy taken before the call, dtype and shape included."""
    for before, after in zip(originals, arrays):
        assert after.dtype == before.dtype and after.shape == before.shape
        nan_aware = before.dtype.kind in "fc"
        assert np.array_equal(before, after, equal_nan=nan_aware), "an input array was modified"


def plain(value):
    """A result object as plain Python data, recursively (through as_dict()), to compare two."""
    if hasattr(value, "as_dict"):
        value = value.as_dict()
    if isinstance(value, dict):
        return {k: plain(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [plain(v) for v in value]
    return value
