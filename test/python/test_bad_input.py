# Copyright (c) 2026 The Developable_approximation authors.
# SPDX-License-Identifier: GPL-3.0-or-later
#
# Every bad input raises developable.Error (a ValueError) with a message that says what is wrong,
# and a status; no call crashes, no refused call touches its inputs or leaves a file behind.
# Each bad mesh is given to every function; each bad parameter to the functions that take it.

import math
import re

import numpy as np
import pytest

import developable
from conftest import assert_unchanged, copies, icosphere

V_GOOD, F_GOOD = icosphere(1)  # 42 vertices, 80 faces
N, M = len(V_GOOD), len(F_GOOD)


def bad_meshes():
    """(name, V, F, pattern the message must match, status)."""
    V, F = V_GOOD, F_GOOD
    nan, inf = V.copy(), V.copy()
    nan[5, 1] = np.nan
    inf[7, 2] = -np.inf
    # A fourth face on an edge of two (an edge of three faces): not a 2-manifold.
    a, b, c = F[0]
    far = int(np.argmax(np.linalg.norm(V - V[a], axis=1)))
    non_manifold = np.vstack([F, [[a, b, far]]])
    beyond = np.vstack([F, [[0, 1, 2]]]).astype(np.uint64)
    beyond[-1, 2] = 2 ** 63  # wraps to a negative int64
    # The messages name the argument (V or F; V_reference or F_reference for the reference of
    # surface_deviation()) and what is wrong with it.
    v_shape, f_shape = r"\bV(_reference)? .*shape", r"\bF(_reference)? .*shape"
    return [
        ("V n x 2", V[:, :2].copy(), F, v_shape, "INVALID_ARRAY"),
        ("V 1-D", V.ravel().copy(), F, v_shape, "INVALID_ARRAY"),
        ("V n x 3 x 1", V[:, :, None].copy(), F, v_shape, "INVALID_ARRAY"),
        ("V bool", V > 0, F, r"\bV(_reference)? .*(dtype|real)", "INVALID_ARRAY"),
        ("V strings", V.astype(str), F, r"\bV(_reference)? .*(dtype|real)", "INVALID_ARRAY"),
        ("V None", None, F, r"None|array", "INVALID_ARRAY"),
        ("F m x 4 quads", V, np.hstack([F, F[:, :1]]), f_shape, "INVALID_ARRAY"),
        ("F 1-D", V, F.ravel().copy(), f_shape, "INVALID_ARRAY"),
        ("F float", V, F.astype(np.float64), r"\bF(_reference)? .*(dtype|integer)", "INVALID_ARRAY"),
        ("F bool", V, F > 10, r"\bF(_reference)? .*(dtype|integer)", "INVALID_ARRAY"),
        ("F index n", V, np.vstack([F, [[0, 1, N]]]), r"out of|range|index", "INVALID_ARRAY"),
        ("F index -1", V, np.vstack([F, [[0, -1, 2]]]), r"out of|range|index|negative", "INVALID_ARRAY"),
        ("F uint64 beyond int64", V, beyond, r"out of|range|index", "INVALID_ARRAY"),
        ("V NaN", nan, F, r"finite|nan", "NON_FINITE_COORDINATES"),
        ("V inf", inf, F, r"finite|inf", "NON_FINITE_COORDINATES"),
        ("V and F empty", np.zeros((0, 3)), np.zeros((0, 3), dtype=np.int64), r"no face|empty", "EMPTY_MESH"),
        ("F empty", V, np.zeros((0, 3), dtype=np.int64), r"no face|empty", "EMPTY_MESH"),
        ("V empty", np.zeros((0, 3)), F, r"out of|range|index", "INVALID_ARRAY"),
        ("non-manifold edge", V, non_manifold, r"manifold|edge|valid", "INVALID_MESH"),
        ("repeated index", V, np.vstack([F, [[3, 3, 4]]]), r"same vertex|twice|degenerate|repeated", "INVALID_MESH"),
        ("face twice", V, np.vstack([F, F[:1]]), r"manifold|edge|valid|orient", "INVALID_MESH"),
    ]


def mesh_calls(tmp_path):
    """(name, function taking V and F) for every function of the module that takes a mesh."""
    def patch(F):
        return np.zeros(len(F) if np.ndim(F) >= 1 else 0, dtype=np.int64)

    def uv(F):
        return np.zeros((len(F) if np.ndim(F) >= 1 else 0, 3, 2))

    no_edge = np.zeros((0, 2), dtype=np.int64)
    return [
        ("developable_approximation", lambda V, F: developable.developable_approximation(V, F, number_of_iterations=2)),
        ("angle_defects", lambda V, F: developable.angle_defects(V, F)),
        ("angle_defect_statistics", lambda V, F: developable.angle_defect_statistics(V, F)),
        ("surface_deviation mesh", lambda V, F: developable.surface_deviation(V_GOOD, F_GOOD, V, F)),
        ("surface_deviation reference", lambda V, F: developable.surface_deviation(V, F, V_GOOD, F_GOOD)),
        ("segment_developable_patches", lambda V, F: developable.segment_developable_patches(V, F)),
        ("unfold_developable_patches", lambda V, F: developable.unfold_developable_patches(V, F, patch(F))),
        ("refine_developable_patches",
         lambda V, F: developable.refine_developable_patches(V, F, patch(F), number_of_iterations=1)),
        ("merge_developable_patches",
         lambda V, F: developable.merge_developable_patches(V, F, patch(F), seam_edges=no_edge, number_of_iterations=1)),
        ("write_cut_pattern",
         lambda V, F: developable.write_cut_pattern(str(tmp_path / "p.svg"), V, F, patch(F), uv(F))),
    ]


def check_refusal(call, arrays, pattern, status=None, tmp_path=None):
    before = copies(*[a for a in arrays if isinstance(a, np.ndarray)])
    with pytest.raises(developable.Error) as info:
        call()
    error = info.value
    assert isinstance(error, ValueError)
    message = str(error)
    assert len(message) > 15, "a message too short to help: %r" % message
    assert re.search(pattern, message, re.IGNORECASE), "the message %r does not say %r" % (message, pattern)
    assert isinstance(error.status, str) and re.fullmatch(r"[A-Z_]+", error.status)
    assert error.status != "SUCCESS"
    if status is not None:
        assert error.status == status, message
    assert_unchanged(before, [a for a in arrays if isinstance(a, np.ndarray)])
    if tmp_path is not None:
        assert not any(tmp_path.iterdir()), "a refused call left a file: %s" % list(tmp_path.iterdir())
    return error


def test_error_is_a_value_error():
    assert issubclass(developable.Error, ValueError)


@pytest.mark.parametrize("mesh", bad_meshes(), ids=lambda m: m[0])
def test_bad_meshes_are_refused_by_every_function(mesh, tmp_path):
    name, V, F, pattern, status = mesh
    for function, call in mesh_calls(tmp_path):
        try:
            check_refusal(lambda: call(V, F), [V, F], pattern, status=status, tmp_path=tmp_path)
        except AssertionError as e:
            raise AssertionError("%s, %s: %s" % (function, name, e)) from None
        except pytest.fail.Exception as e:
            raise AssertionError("%s, %s: %s" % (function, name, e)) from None


def test_non_finite_coordinates_have_their_status():
    V = V_GOOD.copy()
    V[3, 0] = np.nan
    error = check_refusal(lambda: developable.angle_defects(V, F_GOOD), [V], r"finite")
    assert error.status == "NON_FINITE_COORDINATES"


# ---------------------------------------------------------------------------------------------
# Parameters out of range. (function, keyword arguments, the pattern of the message)

def approximation(**kw):
    return lambda: developable.developable_approximation(V_GOOD, F_GOOD, number_of_iterations=kw.pop("number_of_iterations", 2), **kw)


BAD_APPROXIMATION = [
    dict(minimum_cone_angle=-1.0), dict(minimum_cone_angle=0.0), dict(minimum_cone_angle=181.0),
    dict(minimum_cone_angle=math.nan), dict(initial_cone_angle=2.0), dict(initial_cone_angle=200.0),
    dict(minimum_cone_angle=10.0, initial_cone_angle=5.0), dict(cone_angle_decay=0.0), dict(cone_angle_decay=1.5),
    dict(cone_angle_decay=math.nan), dict(neighborhood_radius=math.nan), dict(neighborhood_radius=0.0),
    dict(neighborhood_radius=-0.1), dict(neighborhood_radius=math.inf), dict(neighborhood_radius_in_edge_lengths=0.0),
    dict(neighborhood_radius_in_edge_lengths=-3.0), dict(weight_falloff=0.0), dict(position_weight=-1.0),
    dict(fairing_weight=-1e-5), dict(fairing_weight=math.inf), dict(convergence_threshold=-1.0),
    dict(convergence_threshold=math.nan), dict(input_position_weight=-1.0), dict(maximum_deviation=0.0),
    dict(maximum_deviation=-1.0), dict(maximum_deviation=math.nan),
    dict(maximum_deviation_ratio=0.0), dict(maximum_deviation_ratio=-1.0), dict(maximum_deviation_ratio=math.inf),
    dict(number_of_iterations=-1),
]


@pytest.mark.parametrize("keywords", BAD_APPROXIMATION, ids=lambda k: ",".join("%s=%r" % i for i in k.items()))
def test_bad_approximation_parameters(keywords):
    name = [k for k in keywords if k != "number_of_iterations" or len(keywords) == 1][0]
    if "initial_cone_angle" in keywords and "minimum_cone_angle" in keywords:
        name = "cone_angle"
    error = check_refusal(approximation(**dict(keywords)), [V_GOOD, F_GOOD], re.escape(name))
    assert error.status == "INVALID_PARAMETER"


def test_bad_approximation_arguments():
    V, F = V_GOOD.copy(), F_GOOD.copy()
    arrays = [V, F]
    # Without a data term, the system needs a constrained vertex in every component.
    check_refusal(lambda: developable.developable_approximation(V, F, position_weight=0), arrays, r"position_weight",
                  status="INVALID_PARAMETER")
    mask = np.zeros(N - 1, dtype=bool)
    check_refusal(lambda: developable.developable_approximation(V, F, vertex_is_constrained=mask), arrays + [mask],
                  r"vertex_is_constrained")
    for indices in (np.array([0, N]), np.array([-1]), np.array([[0, 1]])):
        check_refusal(lambda: developable.developable_approximation(V, F, vertex_is_constrained=indices),
                      arrays + [indices], r"vertex_is_constrained")
    check_refusal(lambda: developable.developable_approximation(V, F, vertex_is_constrained=np.array([0.5, 1.0])),
                  arrays, r"vertex_is_constrained")
    check_refusal(lambda: developable.developable_approximation(V, F, number_of_threads=-1), arrays,
                  r"number_of_threads")
    check_refusal(lambda: developable.developable_approximation(V, F, callback=5), arrays, r"callback")
    with pytest.raises(TypeError):  # not a number: pybind11's own error
        developable.developable_approximation(V, F, minimum_cone_angle="five")
    with pytest.raises(TypeError):
        developable.developable_approximation(V, F, 100)  # keyword-only
    with pytest.raises(TypeError):
        developable.developable_approximation(V, F, number_of_iteration=3)  # a misspelt keyword
    # The quality preset with a deviation bound that is not > 0: refused by the run.
    preset = developable.developable_approximation_quality_parameters(0.0)
    check_refusal(lambda: developable.developable_approximation(V, F, **preset), arrays, r"maximum_deviation",
                  status="INVALID_PARAMETER")


def test_bad_measure_parameters():
    for value in (-1.0, math.nan):
        check_refusal(lambda: developable.angle_defects(V_GOOD, F_GOOD, angle_defect_threshold=value),
                      [V_GOOD, F_GOOD], r"angle_defect_threshold", status="INVALID_PARAMETER")
        check_refusal(lambda: developable.angle_defect_statistics(V_GOOD, F_GOOD, angle_defect_threshold=value),
                      [V_GOOD, F_GOOD], r"angle_defect_threshold", status="INVALID_PARAMETER")
    for value in (0.0, -1e-4, math.nan, math.inf):
        check_refusal(lambda: developable.surface_deviation(V_GOOD, F_GOOD, V_GOOD, F_GOOD,
                                                            relative_hausdorff_error_bound=value),
                      [V_GOOD, F_GOOD], r"relative_hausdorff_error_bound", status="INVALID_PARAMETER")
    # All vertices of the reference at one point.
    same = np.zeros_like(V_GOOD)
    check_refusal(lambda: developable.surface_deviation(same, F_GOOD, V_GOOD, F_GOOD), [same], r"reference|point")


def test_bad_patch_parameters():
    V, F = V_GOOD.copy(), F_GOOD.copy()
    arrays = [V, F]
    zeros = np.zeros(M, dtype=np.int64)
    for value in (0.0, 1.0, -0.1, math.nan):
        check_refusal(lambda: developable.segment_developable_patches(V, F, maximum_edge_strain=value), arrays,
                      r"maximum_edge_strain", status="INVALID_PARAMETER")
        check_refusal(lambda: developable.unfold_developable_patches(V, F, zeros, maximum_edge_strain=value),
                      arrays, r"maximum_edge_strain", status="INVALID_PARAMETER")
        check_refusal(lambda: developable.merge_developable_patches(V, F, zeros,
                                                                    maximum_edge_strain=value),
                      arrays, r"maximum_edge_strain", status="INVALID_PARAMETER")
    for value in (0.0, 180.0, -5.0, math.nan):
        check_refusal(lambda: developable.segment_developable_patches(V, F, sharp_edge_angle=value), arrays,
                      r"sharp_edge_angle", status="INVALID_PARAMETER")
        check_refusal(lambda: developable.segment_developable_patches(V, F, fold_angle=value), arrays,
                      r"fold_angle", status="INVALID_PARAMETER")
        check_refusal(lambda: developable.unfold_developable_patches(V, F, zeros, fold_angle=value), arrays,
                      r"fold_angle", status="INVALID_PARAMETER")
    # Seams: not an edge of F, an index out of range, a wrong shape, floats.
    not_an_edge = None
    edges = {tuple(sorted(e)) for t in F.tolist() for e in ((t[0], t[1]), (t[1], t[2]), (t[2], t[0]))}
    for j in range(1, N):
        if (0, j) not in edges:
            not_an_edge = np.array([[0, j]])
            break
    for seams, pattern in ((not_an_edge, r"seam_edges.*not an edge"), (np.array([[0, N]]), r"seam_edges.*out of"),
                           (np.array([[-1, 0]]), r"seam_edges.*out of"), (np.array([[0, 1, 2]]), r"seam_edges.*shape"),
                           (np.array([[0.0, 1.0]]), r"seam_edges.*(dtype|integer)")):
        check_refusal(lambda: developable.segment_developable_patches(V, F, seam_edges=seams), arrays + [seams],
                      pattern)
        check_refusal(lambda: developable.unfold_developable_patches(V, F, zeros, seam_edges=seams),
                      arrays + [seams], pattern)
        check_refusal(lambda: developable.merge_developable_patches(V, F, zeros, seam_edges=seams), arrays + [seams], pattern)
    # Patch ids: out of range, negative, wrong length, wrong dtype.
    for face_patch, pattern, status in ((np.full(M, M), r"face_patch", "INVALID_PARAMETER"),
                                        (np.r_[zeros[1:], -1], r"face_patch", "INVALID_PARAMETER"),
                                        (zeros[1:], r"face_patch.*shape", "INVALID_ARRAY"),
                                        (np.zeros((M, 1), dtype=np.int64), r"face_patch.*shape", "INVALID_ARRAY"),
                                        (zeros.astype(float), r"face_patch.*(dtype|integer)", "INVALID_ARRAY")):
        for call in (lambda: developable.unfold_developable_patches(V, F, face_patch),
                     lambda: developable.refine_developable_patches(V, F, face_patch),
                     lambda: developable.merge_developable_patches(V, F, face_patch),
                     lambda: developable.write_cut_pattern("never.svg", V, F, face_patch, np.zeros((M, 3, 2)))):
            check_refusal(call, arrays + [face_patch], pattern, status=status)
    # The refinement's and merging's own parameters.
    for keywords, name in ((dict(maximum_angle_defect=0.0), "maximum_angle_defect"),
                           (dict(maximum_angle_defect=-1.0), "maximum_angle_defect"),
                           (dict(maximum_deviation=0.0), "maximum_deviation"),
                           (dict(maximum_deviation=math.nan), "maximum_deviation"),
                           (dict(number_of_iterations=-1), "number_of_iterations"),
                           (dict(reference_points=V[:-1]), "reference_points"),
                           (dict(reference_points=np.full_like(V, np.nan)), "reference_points|finite"),
                           (dict(vertex_is_constrained=np.array([N])), "vertex_is_constrained"),
                           (dict(sharp_edge_angle=-1.0), "sharp_edge_angle"),
                           (dict(seam_edges=np.array([[0, N]])), "seam_edges")):
        check_refusal(lambda: developable.refine_developable_patches(V, F, zeros, **keywords), arrays, name)
        check_refusal(lambda: developable.merge_developable_patches(V, F, zeros,
                                                                    **keywords), arrays, name)
    check_refusal(lambda: developable.merge_developable_patches(V, F, zeros,
                                                                target_number_of_patches=0),
                  arrays, r"target_number_of_patches", status="INVALID_PARAMETER")
    for keywords, name in ((dict(maximum_edge_strain=1.0), "maximum_edge_strain"), (dict(fold_angle=180.0), "fold_angle"),
                           (dict(target_number_of_patches=-1), "target_number_of_patches")):
        check_refusal(lambda: developable.merge_developable_patches(V, F, zeros, **keywords), arrays, name,
                      status="INVALID_PARAMETER")


def test_bad_cut_pattern_parameters(tmp_path):
    V, F = V_GOOD.copy(), F_GOOD.copy()
    flat = developable.unfold_developable_patches(V, F, developable.segment_developable_patches(V, F).face_patch)
    fp, uv = flat.face_patch.copy(), flat.uv.copy()
    arrays = [V, F, fp, uv]
    good = tmp_path / "good.svg"
    developable.write_cut_pattern(str(good), V, F, fp, uv)  # the inputs are fine
    assert good.exists()
    good.unlink()
    for name in ("pattern.png", "pattern", "pattern.svg.txt", "pattern.SVGX"):
        check_refusal(lambda: developable.write_cut_pattern(str(tmp_path / name), V, F, fp, uv), arrays,
                      r"extension|\.svg", status="INVALID_PARAMETER", tmp_path=tmp_path)
    path = str(tmp_path / "pattern.svg")
    failures = []
    for keywords, name in ((dict(piece_spacing=-1.0), "piece_spacing"),
                           (dict(piece_spacing=-2.0), "piece_spacing"),
                           (dict(piece_spacing=math.nan), "piece_spacing"),
                           (dict(length_unit_in_millimeters=0.0), "length_unit_in_millimeters"),
                           (dict(length_unit_in_millimeters=-2.0), "length_unit_in_millimeters"),
                           (dict(sheet_width=-1.0, sheet_height=10.0), "sheet_width"),
                           (dict(sheet_width=100.0), "sheet_height|sheet_width"),
                           (dict(seam_allowance=-1.0), "seam_allowance"),
                           (dict(glue_tab_width=-1.0), "glue_tab_width"),
                           (dict(cut_line_tolerance=-1.0), "cut_line_tolerance"),
                           (dict(cut_line_tolerance=-0.5), "cut_line_tolerance"),
                           (dict(minimum_text_height=0.0), "minimum_text_height"),
                           (dict(minimum_text_height=-1.0), "minimum_text_height"),
                           (dict(sheet_margin=-1.0), "sheet_margin"),
                           (dict(sheet_margin=-3.0), "sheet_margin"),
                           (dict(maximum_edge_strain=0.0), "maximum_edge_strain"),
                           (dict(fold_angle=0.0), "fold_angle"),
                           (dict(pdf_page="a3"), "pdf_page")):
        try:
            check_refusal(lambda: developable.write_cut_pattern(path, V, F, fp, uv, **keywords), arrays, name,
                          tmp_path=tmp_path)
        except (AssertionError, pytest.fail.Exception) as e:
            failures.append("%s: %s" % (keywords, str(e).splitlines()[0]))
        for leftover in tmp_path.iterdir():
            leftover.unlink()
    assert not failures, "\n".join(failures)
    for bad_uv, pattern in ((uv[:, :, :1].copy(), r"uv.*shape"), (np.concatenate([uv, uv[:, :, :1]], axis=2), r"uv.*shape"),
                            (uv[:, :2].copy(), r"uv.*shape"), (uv[1:].copy(), r"uv.*shape"),
                            (uv.reshape(-1, 2), r"uv.*shape")):
        check_refusal(lambda: developable.write_cut_pattern(path, V, F, fp, bad_uv), arrays + [bad_uv], pattern,
                      tmp_path=tmp_path)
    nan_uv = uv.copy()
    nan_uv[4, 1, 0] = np.nan
    check_refusal(lambda: developable.write_cut_pattern(path, V, F, fp, nan_uv), arrays + [nan_uv], r"finite|nan",
                  tmp_path=tmp_path)
    # A file that cannot be written: its folder does not exist.
    missing = str(tmp_path / "no_such_folder" / "pattern.svg")
    check_refusal(lambda: developable.write_cut_pattern(missing, V, F, fp, uv), arrays, r"writ|open|cannot",
                  tmp_path=tmp_path)
