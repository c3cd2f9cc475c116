# Copyright (c) 2026 The Developable_approximation authors.
# SPDX-License-Identifier: GPL-3.0-or-later
#
# developable_approximation() from Python: the same points, to the last bit, as the command-line
# program (the C++ function); the same results whatever the number of threads, the dtype or the
# memory layout of the arrays; the Python defaults are the C++ defaults, and every keyword reaches
# the C++ function; the quality preset; the constrained vertices; the result object.

import math
import subprocess

import numpy as np
import pytest

import developable
from conftest import (assert_unchanged, copies, icosphere, open_cylinder, read_off, write_off)

# The documented defaults (python_api.md, and the C++ named parameters).
DEFAULTS = dict(number_of_iterations=100, minimum_cone_angle=2.5, initial_cone_angle=25,
                cone_angle_decay=0.95, neighborhood_radius=0.1, neighborhood_radius_in_edge_lengths=None,
                weight_falloff=2, position_weight=1e-3, fairing_weight=1e-5, convergence_threshold=1e-3,
                input_position_weight=0, maximum_deviation=math.inf, maximum_deviation_ratio=None,
                vertex_is_constrained=None,
                callback=None, number_of_threads=0)


def run_cli(cli, tmp_path, input_off, options):
    output = tmp_path / "cli_output.off"
    done = subprocess.run([cli, "--quiet"] + options + [str(input_off), str(output)],
                          capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, "the program failed: %s\n%s" % (done.stdout, done.stderr)
    return read_off(output)


# The program's options and the module's keyword arguments for the same run.
NON_DEFAULT_CLI = ["--iterations", "30", "--min-angle", "5", "--start-angle", "30", "--decay", "0.9",
                   "--radius", "0.12", "--sigma", "1.5", "--lambda-pos", "0.002", "--lambda-fair", "2e-5",
                   "--threshold", "0", "--lambda-input", "0.5", "--max-deviation", "0.02", "--threads", "1"]
NON_DEFAULT_KW = dict(number_of_iterations=30, minimum_cone_angle=5, initial_cone_angle=30, cone_angle_decay=0.9,
                      neighborhood_radius=0.12, weight_falloff=1.5, position_weight=0.002, fairing_weight=2e-5,
                      convergence_threshold=0, input_position_weight=0.5, maximum_deviation=0.02)


@pytest.mark.parametrize("mesh, options, keywords", [
    ("fandisk.off", [], {}),
    ("elephant.off", NON_DEFAULT_CLI, NON_DEFAULT_KW),
    ("elephant.off", ["--radius-edges", "4", "--iterations", "25"],
     dict(neighborhood_radius_in_edge_lengths=4, number_of_iterations=25)),
])
def test_same_points_as_the_program_on_cgal_meshes(cli, cgal_mesh, cgal_meshes, tmp_path, mesh, options, keywords):
    V, F = cgal_mesh(mesh)
    V_cli, F_cli = run_cli(cli, tmp_path, cgal_meshes / mesh, options)
    V0, F0 = copies(V, F)
    V_new, result = developable.developable_approximation(V, F, **keywords)
    assert_unchanged([V0, F0], [V, F])
    assert result.status == "SUCCESS"
    assert np.array_equal(F_cli, F), "the program changed the connectivity or the order of the faces"
    assert V_new.shape == V.shape and V_new.dtype == np.float64
    assert not np.array_equal(V_new, V), "nothing moved"
    assert np.array_equal(V_new, V_cli), "largest difference to the program: %g" % np.abs(V_new - V_cli).max()


def test_same_points_as_the_program_on_a_generated_mesh_and_the_quality_preset(cli, tmp_path):
    V, F = icosphere(3, bumps=0.15)
    path = tmp_path / "bumpy.off"
    write_off(path, V, F)
    assert np.array_equal(read_off(path)[0], V)  # repr() round-trips
    V_cli, _ = run_cli(cli, tmp_path, path, ["--quality", "--max-deviation", "0.03", "--iterations", "40"])
    V_new, result = developable.developable_approximation(
        V, F, **{**developable.developable_approximation_quality_parameters(0.03), "number_of_iterations": 40})
    assert result.status == "SUCCESS"
    assert np.array_equal(V_new, V_cli)
    # The preset without argument, whose bound follows the mesh: --quality alone.
    V_cli, _ = run_cli(cli, tmp_path, path, ["--quality"])
    V_new, result = developable.developable_approximation(V, F, **developable.developable_approximation_quality_parameters())
    assert result.status == "SUCCESS" and result.reference_run_iterations > 0
    assert np.array_equal(V_new, V_cli)


def test_same_result_whatever_the_number_of_threads():
    V, F = icosphere(4, bumps=0.2)  # 5120 faces
    keywords = dict(number_of_iterations=15, convergence_threshold=0)
    runs = [developable.developable_approximation(V, F, number_of_threads=t, **keywords) for t in (1, 2, 0)]
    for V_new, result in runs:
        assert result.number_of_iterations == 15
        assert np.array_equal(V_new, runs[0][0])
        assert result.max_displacement == runs[0][1].max_displacement
    assert not np.array_equal(runs[0][0], V)


def test_defaults_are_the_documented_ones_and_every_keyword_has_an_effect(cgal_mesh):
    V, F = cgal_mesh("elephant.off")
    V_default, r_default = developable.developable_approximation(V, F)
    V_explicit, r_explicit = developable.developable_approximation(V, F, **DEFAULTS)
    assert np.array_equal(V_default, V_explicit)
    assert r_default.as_dict() == r_explicit.as_dict()
    assert r_default.converged and r_default.number_of_iterations < 100
    # Each keyword, away from its default, changes the result: it reaches the C++ function.
    changed = dict(number_of_iterations=20, minimum_cone_angle=6, initial_cone_angle=30, cone_angle_decay=0.9,
                   neighborhood_radius=0.15, neighborhood_radius_in_edge_lengths=3, weight_falloff=1.5,
                   position_weight=2e-3, fairing_weight=1e-3, convergence_threshold=1e-4,
                   input_position_weight=1.0, maximum_deviation=0.01, maximum_deviation_ratio=0.5,
                   vertex_is_constrained=[0, 1, 2])
    for name, value in changed.items():
        V_other, _ = developable.developable_approximation(V, F, **{name: value})
        assert not np.array_equal(V_other, V_default), "%s=%r changed nothing" % (name, value)


def test_quality_preset_is_the_documented_dict_and_bounds_the_deviation():
    d = 0.02
    preset = developable.developable_approximation_quality_parameters(d)
    assert preset == dict(minimum_cone_angle=5, position_weight=0, input_position_weight=10,
                          convergence_threshold=1e-4, maximum_deviation=d)
    V, F = icosphere(3, bumps=0.25)
    V_new, result = developable.developable_approximation(V, F, **preset)
    distance = np.linalg.norm(V_new - V, axis=1)
    assert distance.max() <= d * (1 + 1e-9)
    assert distance.max() > 0.5 * d  # the bound is reached: the test would see it broken
    assert result.max_deviation_in_mesh_units <= d * (1 + 1e-9)
    # Without the bound the same run goes farther: the bound is what holds it.
    free = dict(preset, maximum_deviation=math.inf)
    V_free, _ = developable.developable_approximation(V, F, **free)
    assert np.linalg.norm(V_free - V, axis=1).max() > d * 1.01


def test_quality_preset_without_argument_follows_the_mesh():
    preset = developable.developable_approximation_quality_parameters()
    assert preset == dict(minimum_cone_angle=5, initial_cone_angle=20, position_weight=0, input_position_weight=10,
                          convergence_threshold=2e-4, number_of_iterations=36, maximum_deviation_ratio=0.37)
    V, F = icosphere(3, bumps=0.25)
    V_default, r_default = developable.developable_approximation(V, F)
    D = np.linalg.norm(V_default - V, axis=1).max()
    seen = []
    V_new, result = developable.developable_approximation(V, F, callback=lambda it: seen.append(it), **preset)
    # The first run is the default run; the bound is 0.37 times its largest deviation.
    assert result.reference_run_iterations == r_default.number_of_iterations
    assert math.isclose(result.reference_run_max_deviation / result.normalization_scale, D, rel_tol=1e-9)
    distance = np.linalg.norm(V_new - V, axis=1).max()
    assert 0.9 * 0.37 * D < distance <= 0.37 * D * (1 + 1e-9)
    assert [it.iteration for it in seen] == list(range(1, result.number_of_iterations + 1))
    assert [it.in_reference_run for it in seen] == [k < result.reference_run_iterations for k in range(len(seen))]
    assert result.number_of_iterations <= result.reference_run_iterations + 36
    # A tolerance of the user's, smaller than the bound, wins.
    V_tight, _ = developable.developable_approximation(V, F, **{**preset, "maximum_deviation": 0.1 * D})
    assert np.linalg.norm(V_tight - V, axis=1).max() <= 0.1 * D * (1 + 1e-9)


def test_float32_non_contiguous_and_integer_dtypes_give_the_same_result():
    V, F = icosphere(3, bumps=0.2)
    keywords = dict(number_of_iterations=8)
    V32 = V.astype(np.float32)
    reference32, _ = developable.developable_approximation(V32.astype(np.float64), F, **keywords)
    got32, _ = developable.developable_approximation(V32, F, **keywords)
    assert got32.dtype == np.float64 and np.array_equal(got32, reference32)

    reference, _ = developable.developable_approximation(np.ascontiguousarray(V), F.astype(np.int64), **keywords)
    wide = np.zeros((len(V), 7))
    wide[:, 1::2] = V
    read_only = V.copy()
    read_only.setflags(write=False)
    variants_V = [np.asfortranarray(V), wide[:, 1::2], np.ascontiguousarray(V.T).T, V[::-1][::-1], read_only]
    for Vv in variants_V:
        before = copies(Vv)
        got, _ = developable.developable_approximation(Vv, F, **keywords)
        assert_unchanged(before, [Vv])
        assert np.array_equal(got, reference)
    F_strided = np.zeros((len(F), 6), dtype=np.int32)
    F_strided[:, ::2] = F
    variants_F = [F.astype(np.int32), F.astype(np.uint16), F.astype(np.uint32), F.astype(np.int16),
                  np.asfortranarray(F), F_strided[:, ::2], F.astype(np.uint64), F.tolist()]
    for Fv in variants_F:
        before = copies(Fv)
        got, _ = developable.developable_approximation(V, Fv, **keywords)
        assert_unchanged(before, [np.asarray(Fv)])
        assert np.array_equal(got, reference), "F of dtype %s, strides %s" % (np.asarray(Fv).dtype,
                                                                            np.asarray(Fv).strides)


def test_constrained_vertices_keep_their_exact_coordinates():
    V, F, _ = open_cylinder(n=32, k=8)
    V[:, 0] *= 1.0 + 0.3 * V[:, 2]  # a cone-like, not developable everywhere after the bumps
    V[:, 1] += 0.05 * np.sin(4 * V[:, 2])
    fixed = np.zeros(len(V), dtype=bool)
    fixed[:32] = True  # the bottom ring
    V0, f0 = copies(V, fixed)
    V_mask, result = developable.developable_approximation(V, F, vertex_is_constrained=fixed,
                                                           number_of_iterations=10)
    assert_unchanged([V0, f0], [V, fixed])
    assert np.array_equal(V_mask[fixed], V[fixed])
    assert not np.array_equal(V_mask[~fixed], V[~fixed])
    V_index, _ = developable.developable_approximation(V, F, vertex_is_constrained=np.arange(32),
                                                       number_of_iterations=10)
    assert np.array_equal(V_index, V_mask)
    # With a constrained vertex per component, position_weight = 0 is allowed.
    V_zero, r = developable.developable_approximation(V, F, vertex_is_constrained=fixed, position_weight=0,
                                                      number_of_iterations=5)
    assert r.status == "SUCCESS" and np.array_equal(V_zero[fixed], V[fixed])


def test_result_fields():
    V, F = icosphere(3, bumps=0.2)
    V_new, r = developable.developable_approximation(V, F, number_of_iterations=12, convergence_threshold=0)
    assert r.status == "SUCCESS" and r.message == ""
    assert r.number_of_iterations == 12 and not r.converged and not r.stopped_by_visitor
    assert r.final_cone_angle == pytest.approx(max(25 * 0.95 ** 11, 2.5), rel=1e-12)
    center = V.mean(axis=0)
    assert isinstance(r.normalization_center, tuple) and len(r.normalization_center) == 3
    assert np.allclose(r.normalization_center, center, rtol=0, atol=1e-12)
    scale = 0.5 / np.linalg.norm(V - np.array(r.normalization_center), axis=1).max()
    assert r.normalization_scale == pytest.approx(scale, rel=1e-12)
    deviation = np.linalg.norm(V_new - V, axis=1).max()
    assert r.max_deviation_in_mesh_units == pytest.approx(deviation, rel=1e-9)
    assert r.max_deviation == pytest.approx(deviation * scale, rel=1e-9)
    assert r.max_displacement_in_mesh_units == pytest.approx(r.max_displacement / r.normalization_scale, rel=1e-12)
    d = r.as_dict()
    for name in ("status", "message", "number_of_iterations", "converged", "stopped_by_visitor",
                 "max_displacement", "final_cone_angle", "normalization_center", "normalization_scale",
                 "max_deviation", "reference_run_iterations", "reference_run_max_deviation"):
        assert d[name] == getattr(r, name)
    assert r.reference_run_iterations == 0 and r.reference_run_max_deviation == 0  # one run
    assert "Developable_approximation_result" in repr(r)
    with pytest.raises(AttributeError):
        r.number_of_iterations = 3  # read-only
    # Zero iterations: success, nothing moves.
    V_same, r0 = developable.developable_approximation(V, F, number_of_iterations=0)
    assert r0.status == "SUCCESS" and r0.number_of_iterations == 0 and np.array_equal(V_same, V)
    assert V_same is not V


def test_other_functions_take_any_dtype_and_layout():
    V, F = icosphere(2, bumps=0.2)
    d_ref, s_ref = developable.angle_defects(V, F)
    seg_ref = developable.segment_developable_patches(V, F)
    flat_ref = developable.unfold_developable_patches(V, F, seg_ref.face_patch)
    dev_ref = developable.surface_deviation(V, F, 1.01 * V, F)
    for Vv, Fv in ((np.asfortranarray(V), F.astype(np.int32)), (V.T.copy().T, F.astype(np.uint16)),
                   (np.repeat(V, 2, axis=0)[::2], np.asfortranarray(F.astype(np.uint32)))):
        arrays = copies(Vv, Fv)
        d, _ = developable.angle_defects(Vv, Fv)
        assert np.array_equal(d, d_ref, equal_nan=True)
        seg = developable.segment_developable_patches(Vv, Fv)
        assert np.array_equal(seg.face_patch, seg_ref.face_patch) and np.array_equal(seg.seam_edges, seg_ref.seam_edges)
        patch = seg.face_patch.astype(np.int16)[::-1][::-1]
        flat = developable.unfold_developable_patches(Vv, Fv, patch)
        assert np.array_equal(flat.uv, flat_ref.uv)
        dev = developable.surface_deviation(Vv, Fv, 1.01 * V, Fv)
        assert dev.hausdorff_distance == dev_ref.hausdorff_distance
        assert_unchanged(arrays, [Vv, Fv])
    # float32: as the float64 array of the same values.
    V32 = V.astype(np.float32)
    assert np.array_equal(developable.angle_defects(V32, F)[0], developable.angle_defects(V32.astype(float), F)[0],
                          equal_nan=True)
