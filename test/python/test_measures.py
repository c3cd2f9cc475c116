# Copyright (c) 2026 The Developable_approximation authors.
# SPDX-License-Identifier: GPL-3.0-or-later
#
# angle_defects(), angle_defect_statistics() and surface_deviation() against closed forms: a
# cube's corners, Gauss-Bonnet on a convex sphere, a flat grid, an open cylinder, translated
# copies of a mesh; the statistics recomputed from the defects.

import math

import numpy as np
import pytest

import developable
from conftest import (assert_unchanged, border_vertices, copies, cube_mesh, icosphere, open_cylinder, plane_grid)


def test_cube_corners_have_a_defect_of_half_pi():
    V, F = cube_mesh(2.0, center=(1.0, -3.0, 0.5))
    V0, F0 = copies(V, F)
    defects, stats = developable.angle_defects(V, F)
    assert_unchanged([V0, F0], [V, F])
    assert defects.shape == (8,) and defects.dtype == np.float64
    assert np.allclose(defects, np.pi / 2, rtol=0, atol=1e-12)
    assert stats.status == "SUCCESS"
    assert stats.number_of_interior_vertices == 8
    assert stats.number_of_developable_vertices == 0
    assert stats.developable_fraction == 0
    assert stats.total == pytest.approx(4 * np.pi, rel=1e-12)  # Gauss-Bonnet, a sphere
    assert stats.mean == pytest.approx(np.pi / 2, rel=1e-12)
    assert stats.max == pytest.approx(np.pi / 2, rel=1e-12)
    assert stats.median == pytest.approx(np.pi / 2, rel=1e-12)


def test_convex_sphere_defects_sum_to_four_pi():
    V, F = icosphere(3)
    defects, stats = developable.angle_defects(V, F)
    assert np.all(defects > 0)
    assert defects.sum() == pytest.approx(4 * np.pi, rel=1e-10)
    assert stats.total == pytest.approx(4 * np.pi, rel=1e-10)
    assert stats.number_of_interior_vertices == len(V)


def test_flat_grid_is_developable_and_its_border_has_no_defect():
    V, F, _ = plane_grid()
    defects, stats = developable.angle_defects(V, F)
    border = border_vertices(F, len(V))
    assert border.sum() == 2 * (12 + 9) - 4
    assert np.all(np.isnan(defects[border]))
    assert np.all(np.abs(defects[~border]) < 1e-12)
    assert stats.number_of_interior_vertices == (~border).sum()
    assert stats.number_of_developable_vertices == (~border).sum()
    assert stats.developable_fraction == 1.0
    assert stats.max < 1e-12


def test_open_cylinder_is_developable_inside():
    V, F, _ = open_cylinder(n=20, k=5, radius=0.7, height=1.3)
    defects, stats = developable.angle_defects(V, F)
    border = border_vertices(F, len(V))
    assert border.sum() == 40  # the two rims
    assert np.all(np.isnan(defects[border])) and np.all(np.abs(defects[~border]) < 1e-12)
    assert stats.developable_fraction == 1.0


def angle_sums(V, F):
    """The sum of the face angles at every vertex."""
    sums = np.zeros(len(V))
    for c in range(3):
        a, b = V[F[:, (c + 1) % 3]] - V[F[:, c]], V[F[:, (c + 2) % 3]] - V[F[:, c]]
        cos = np.einsum("ij,ij->i", a, b) / (np.linalg.norm(a, axis=1) * np.linalg.norm(b, axis=1))
        np.add.at(sums, F[:, c], np.arccos(np.clip(cos, -1, 1)))
    return sums


def test_defects_are_signed_and_the_statistics_take_their_magnitude():
    V, F = icosphere(3, bumps=0.3)
    defects, stats = developable.angle_defects(V, F)
    # The signed defect 2 pi - (sum of the angles): positive at the bumps, negative at the saddles.
    assert np.allclose(defects, 2 * np.pi - angle_sums(V, F), rtol=0, atol=1e-12)
    assert np.count_nonzero(defects < -1e-3) > 50 and np.count_nonzero(defects > 1e-3) > 50
    values = np.sort(np.abs(defects[~np.isnan(defects)]))
    n = len(values)
    assert stats.number_of_interior_vertices == n == len(V)
    assert stats.max == values[-1]
    assert stats.median == values[n // 2]
    assert stats.percentile_90 == values[9 * n // 10]
    assert stats.mean == pytest.approx(values.mean(), rel=1e-12)
    assert stats.total == pytest.approx(values.sum(), rel=1e-12)
    # A threshold between two defects: the developable vertices are those below it.
    distinct = np.unique(values)
    threshold = 0.5 * (distinct[len(distinct) // 3] + distinct[len(distinct) // 3 + 1])
    below = np.count_nonzero(values < threshold)
    assert 0.1 * n < below < 0.9 * n
    d2, s2 = developable.angle_defects(V, F, angle_defect_threshold=threshold)
    assert np.array_equal(d2, defects, equal_nan=True)
    assert s2.number_of_developable_vertices == below
    assert s2.developable_fraction == pytest.approx(below / n, rel=1e-12)
    assert stats.number_of_developable_vertices == np.count_nonzero(values < 1e-3)  # the default 1e-3
    # angle_defect_statistics() gives the same figures.
    assert developable.angle_defect_statistics(V, F, angle_defect_threshold=threshold).as_dict() == s2.as_dict()
    assert developable.angle_defect_statistics(V, F).as_dict() == stats.as_dict()


def test_approximation_lowers_the_defects_of_a_bumpy_sphere():
    V, F = icosphere(3, bumps=0.2)
    before = developable.angle_defect_statistics(V, F)
    V_new, _ = developable.developable_approximation(V, F, number_of_iterations=40)
    after = developable.angle_defect_statistics(V_new, F)
    assert after.median < 0.5 * before.median
    assert after.developable_fraction > before.developable_fraction


def test_surface_deviation_of_a_translated_plane():
    V, F, normal = plane_grid()
    t = 0.0375
    W = V + t * normal
    arrays = copies(V, F, W)
    s = developable.surface_deviation(V, F, W, F)
    assert_unchanged(arrays, [V, F, W])
    diagonal = np.linalg.norm(V.max(axis=0) - V.min(axis=0))
    assert s.status == "SUCCESS"
    assert s.reference_diagonal == pytest.approx(diagonal, rel=1e-12)
    assert s.error_bound == pytest.approx(1e-4 * diagonal, rel=1e-12)
    for value in (s.hausdorff_distance, s.reference_to_mesh, s.mesh_to_reference):
        assert abs(value - t) <= s.error_bound + 1e-12
    assert s.max_vertex_distance == pytest.approx(t, rel=1e-9)
    # A tighter bound, a tighter error.
    s2 = developable.surface_deviation(V, F, W, F, relative_hausdorff_error_bound=1e-6)
    assert s2.error_bound == pytest.approx(1e-6 * diagonal, rel=1e-12)
    assert abs(s2.hausdorff_distance - t) <= s2.error_bound + 1e-12
    # The same mesh: no distance.
    s0 = developable.surface_deviation(V, F, V, F)
    assert s0.hausdorff_distance <= s0.error_bound and s0.max_vertex_distance < 1e-12


def test_surface_deviation_of_a_lifted_cube_and_of_a_coarser_mesh():
    V, F = cube_mesh(1.0)
    t = 0.2
    W = V + np.array([0.0, 0.0, t])
    s = developable.surface_deviation(V, F, W, F)
    assert abs(s.hausdorff_distance - t) <= s.error_bound + 1e-12
    assert abs(s.reference_to_mesh - t) <= s.error_bound + 1e-12
    assert abs(s.mesh_to_reference - t) <= s.error_bound + 1e-12
    assert s.reference_diagonal == pytest.approx(math.sqrt(3), rel=1e-12)
    # The meshes may differ in connectivity: a fine sphere against the coarse one it refines. The
    # coarse polyhedron is convex: the distance of a fine vertex p (on the unit sphere) to it is at
    # least the largest signed distance of p to a face plane, and at most 1 - the smallest distance
    # of a face plane to the centre (the radial segment from p into the inscribed ball crosses it).
    V_fine, F_fine = icosphere(3)
    V_coarse, F_coarse = icosphere(1)
    normals = np.cross(V_coarse[F_coarse[:, 1]] - V_coarse[F_coarse[:, 0]], V_coarse[F_coarse[:, 2]] - V_coarse[F_coarse[:, 0]])
    normals /= np.linalg.norm(normals, axis=1)[:, None]
    offsets = np.einsum("ij,ij->i", normals, V_coarse[F_coarse[:, 0]])
    lower = (V_fine @ normals.T - offsets).max(axis=1).max()
    upper = 1 - offsets.min()
    s = developable.surface_deviation(V_coarse, F_coarse, V_fine, F_fine)
    assert s.status == "SUCCESS" and 0 < lower < upper
    assert lower * (1 - 1e-9) <= s.max_vertex_distance <= upper * (1 + 1e-9)
    assert lower - s.error_bound <= s.mesh_to_reference <= upper + s.error_bound
    # The other way, every vertex of the coarse mesh is one of the fine mesh: distance 0 at the
    # vertices, but not on the faces.
    s = developable.surface_deviation(V_fine, F_fine, V_coarse, F_coarse)
    assert s.max_vertex_distance < 1e-12
    assert s.mesh_to_reference > 10 * s.error_bound


def test_deviation_bound_of_the_approximation_holds_for_the_surface():
    V, F = icosphere(3, bumps=0.2)
    V_new, r = developable.developable_approximation(V, F, number_of_iterations=20)
    s = developable.surface_deviation(V, F, V_new, F)
    assert s.max_vertex_distance <= r.max_deviation_in_mesh_units * (1 + 1e-9)
    assert s.hausdorff_distance <= r.max_deviation_in_mesh_units + s.error_bound
    assert s.hausdorff_distance > 0.1 * r.max_deviation_in_mesh_units
