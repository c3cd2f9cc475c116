# Copyright (c) 2026 The Developable_approximation authors.
# SPDX-License-Identifier: GPL-3.0-or-later
#
# The pieces: segment_developable_patches(), unfold_developable_patches(),
# refine_developable_patches() and merge_developable_patches(), checked against what the tests
# compute from (V, F) themselves (the seams from the patch ids, the strains from the flat
# corners, the folds from the dihedral angles), a cylinder unrolled in closed form; and the cut
# patterns of write_cut_pattern() read back by independent readers (xml.etree, ezdxf, pdfinfo).

import math
import shutil
import subprocess
import xml.etree.ElementTree as ET

import numpy as np
import pytest

import developable
from conftest import (assert_unchanged, copies, dihedral_angles, edge_faces, edge_set, inter_patch_edges,
                      open_cylinder, plain, signed_uv_areas, unique_edges, uv_edge_strains)

SVG = "{http://www.w3.org/2000/svg}"


def check_edge_array(rows):
    """An edge array as documented: (k, 2) int64, i < j in every row, rows sorted and distinct."""
    rows = np.asarray(rows)
    assert rows.dtype == np.int64 and rows.ndim == 2 and rows.shape[1] == 2
    assert np.all(rows[:, 0] < rows[:, 1])
    if len(rows) > 1:
        keys = rows[:, 0] * (rows.max() + 1) + rows[:, 1]
        assert np.all(np.diff(keys) > 0)


def check_layout(V, F, patches, maximum_edge_strain=0.005):
    """The flat corners: finite, continuous inside each piece (the two faces of an edge that is no
    seam put its vertices at the same place), each triangle of its 3D size within the strain bound,
    none flipped; the per-piece figures of the report recomputed."""
    uv, face_patch, report = patches.uv, patches.face_patch, patches.report
    m = len(F)
    assert uv.shape == (m, 3, 2) and uv.dtype == np.float64 and np.all(np.isfinite(uv))
    seams = edge_set(patches.seam_edges)
    scale = np.abs(uv).max()
    for (i, j), faces in edge_faces(F).items():
        if len(faces) != 2 or (i, j) in seams:
            continue
        f, g = faces
        assert face_patch[f] == face_patch[g]
        for v in (i, j):
            pf = uv[f, list(F[f]).index(v)]
            pg = uv[g, list(F[g]).index(v)]
            assert np.linalg.norm(pf - pg) <= 1e-12 * scale, "piece torn at inner edge (%d, %d)" % (i, j)
    strains = uv_edge_strains(V, F, uv)
    areas = signed_uv_areas(uv)
    assert len(report.patches) == report.number_of_patches
    for p, piece in enumerate(report.patches):
        faces = np.flatnonzero(face_patch == p)
        assert piece.number_of_faces == len(faces)
        if len(faces) == 0:
            continue
        assert piece.within_strain_bound
        assert piece.max_edge_strain <= maximum_edge_strain
        assert strains[faces].max() == pytest.approx(piece.max_edge_strain, rel=1e-9, abs=1e-14)
        assert strains[faces].max() <= maximum_edge_strain * (1 + 1e-12)
        assert piece.number_of_flipped_faces == 0
        assert np.all(areas[faces] > 0), "a flipped triangle in piece %d" % p
        assert piece.unfolded_area == pytest.approx(areas[faces].sum(), rel=1e-9)
    assert report.max_edge_strain == pytest.approx(strains.max(), rel=1e-9, abs=1e-14)


# ---------------------------------------------------------------------------------------------
# A cylinder opened by a seam: a rectangle in closed form.

def test_cylinder_opened_by_a_seam_unrolls_to_a_rectangle():
    n, k, r, h = 24, 5, 0.8, 1.7
    V, F, seam = open_cylinder(n=n, k=k, radius=r, height=h)
    face_patch = np.zeros(len(F), dtype=np.int64)
    arrays = copies(V, F, face_patch, seam)
    patches = developable.unfold_developable_patches(V, F, face_patch, seam_edges=seam)
    assert_unchanged(arrays, [V, F, face_patch, seam])
    assert np.array_equal(patches.face_patch, face_patch) and np.array_equal(patches.seam_edges, seam)
    uv = patches.uv
    # Every triangle keeps the lengths of its sides (the isometric layout is exact).
    assert uv_edge_strains(V, F, uv).max() < 1e-12
    report = patches.report
    assert report.status == "SUCCESS" and report.number_of_patches == 1
    piece = report.patches[0]
    assert piece.is_disk and piece.outline_is_simple and piece.within_strain_bound
    assert piece.method == "ISOMETRIC" and piece.max_edge_strain < 1e-12
    # The width is the perimeter of the n-gon, n 2 r sin(pi / n) (2 pi r = 5.0265 for r = 0.8;
    # the 24-gon's is 5.0121, 0.29 % shorter), the height h: the two copies of a seam vertex are
    # one perimeter apart, all along the same direction.
    perimeter = n * 2 * r * math.sin(math.pi / n)
    assert perimeter == pytest.approx(2 * math.pi * r, rel=3e-3) and perimeter < 2 * math.pi * r
    gaps = []
    for j in range(k + 1):
        v = j * n  # a vertex of the seam line
        places = {tuple(uv[f, c]) for f in range(len(F)) for c in range(3) if F[f, c] == v}
        places = np.array(sorted(places))
        assert len(places) == 2, "seam vertex %d has %d flat positions" % (v, len(places))
        gaps.append(places[1] - places[0])
    gaps = np.array(gaps)
    gaps *= np.sign(gaps @ gaps[0])[:, None]
    assert np.allclose(np.linalg.norm(gaps, axis=1), perimeter, rtol=1e-12)
    assert np.allclose(gaps, gaps[0], rtol=0, atol=1e-12)
    # In the frame of the seam's direction, the piece is the rectangle perimeter x h.
    across = gaps[0] / np.linalg.norm(gaps[0])
    along = np.array([-across[1], across[0]])
    points = uv.reshape(-1, 2)
    assert np.ptp(points @ across) == pytest.approx(perimeter, rel=1e-12)
    assert np.ptp(points @ along) == pytest.approx(h, rel=1e-12)
    assert piece.unfolded_area == pytest.approx(perimeter * h, rel=1e-12)
    assert piece.area == pytest.approx(perimeter * h, rel=1e-12)
    assert piece.outline_length == pytest.approx(2 * (perimeter + h), rel=1e-12)
    # The ring itself does not lie flat: unopened, the patch is no disk.
    closed = developable.unfold_developable_patches(V, F, face_patch)
    assert not closed.report.patches[0].is_disk and not closed.report.patches[0].within_strain_bound


def test_cylinder_segmentation_keeps_the_user_seam():
    V, F, seam = open_cylinder(n=24, k=5)
    patches = developable.segment_developable_patches(V, F, seam_edges=seam)
    assert patches.uv is None
    check_edge_array(patches.seam_edges)
    seams = edge_set(patches.seam_edges)
    assert edge_set(seam) <= seams
    assert seams == inter_patch_edges(F, patches.face_patch) | edge_set(seam)
    assert patches.report.number_of_patches == 1  # a developable surface: one piece
    flat = developable.unfold_developable_patches(V, F, patches.face_patch, seam_edges=patches.seam_edges)
    check_layout(V, F, flat)


# ---------------------------------------------------------------------------------------------
# fandisk, cut along its sharp edges.

@pytest.fixture(scope="module")
def fandisk_pieces(cgal_mesh):
    V, F = cgal_mesh("fandisk.off")
    arrays = copies(V, F)
    patches = developable.segment_developable_patches(V, F, sharp_edge_angle=60)
    assert_unchanged(arrays, [V, F])
    return V, F, patches


def test_segmentation_patch_ids_seams_and_folds(fandisk_pieces):
    V, F, patches = fandisk_pieces
    m = len(F)
    report = patches.report
    P = report.number_of_patches
    assert report.status == "SUCCESS" and P > 1
    face_patch = patches.face_patch
    assert face_patch.shape == (m,) and face_patch.dtype == np.int64
    assert face_patch.min() == 0 and face_patch.max() == P - 1
    counts = np.bincount(face_patch, minlength=P)
    assert np.all(counts > 0)
    assert isinstance(report.patches, list) and len(report.patches) == P
    assert [p.number_of_faces for p in report.patches] == counts.tolist()
    assert sum(p.number_of_faces for p in report.patches) == m
    # The seams: the edges between two patches, and the sharp edges (user seams), nothing else;
    # no border edge. Edges within 0.5 degree of the angle are left out of the comparison.
    check_edge_array(patches.seam_edges)
    seams = edge_set(patches.seam_edges)
    between = inter_patch_edges(F, face_patch)
    dihedral = dihedral_angles(V, F)
    assert between <= seams
    assert seams <= set(dihedral)  # interior edges only
    sharp = {e for e, (angle, _) in dihedral.items() if angle > 60.5}
    assert len(sharp) > 100
    assert sharp <= seams
    assert all(dihedral[e][0] > 59.5 for e in seams - between)
    lengths = {e: np.linalg.norm(V[e[0]] - V[e[1]]) for e in seams}
    assert sum(lengths[e] for e in between) * (1 - 1e-12) <= report.seam_length <= sum(lengths.values()) * (1 + 1e-12)
    # The folds: the inner edges (no seam) sharper than fold_angle = 30, with their signed angle.
    check_edge_array(patches.fold_edges)
    folds = edge_set(patches.fold_edges)
    expected = {e for e, (angle, _) in dihedral.items() if e not in seams and angle > 30}
    assert folds == expected or all(abs(dihedral[e][0] - 30) < 0.5 for e in folds ^ expected)
    assert patches.fold_angles.shape == (len(folds),) and patches.fold_angles.dtype == np.float64
    for (i, j), angle in zip(patches.fold_edges.tolist(), patches.fold_angles.tolist()):
        expected_angle, convexity = dihedral[(i, j)]
        assert abs(angle) == pytest.approx(expected_angle, abs=1e-6)
        assert np.sign(angle) == convexity
    assert report.number_of_fold_edges == len(folds)
    assert report.number_of_mountain_fold_edges == int(np.sum(patches.fold_angles > 0))
    assert report.fold_angle == 30


def test_unfolding_of_the_segmentation_is_within_the_strain_bound(fandisk_pieces):
    V, F, patches = fandisk_pieces
    arrays = copies(V, F, patches.face_patch, patches.seam_edges)
    flat = developable.unfold_developable_patches(V, F, patches.face_patch, seam_edges=patches.seam_edges)
    assert_unchanged(arrays, [V, F, patches.face_patch, patches.seam_edges])
    assert np.array_equal(flat.face_patch, patches.face_patch)
    assert np.array_equal(flat.seam_edges, patches.seam_edges)
    check_layout(V, F, flat)
    # The same patches measured by the segmentation and by the unfolding.
    assert flat.report.number_of_patches == patches.report.number_of_patches
    for a, b in zip(flat.report.patches, patches.report.patches):
        assert plain(a) == plain(b)
    # The edges are the same everywhere: the module's edge arrays are rows of unique_edges(F).
    assert edge_set(flat.seam_edges) <= edge_set(unique_edges(F))


def test_a_looser_strain_bound_gives_fewer_pieces(fandisk_pieces):
    V, F, patches = fandisk_pieces
    loose = developable.segment_developable_patches(V, F, sharp_edge_angle=60, maximum_edge_strain=0.03)
    assert loose.report.number_of_patches < patches.report.number_of_patches
    assert loose.report.maximum_edge_strain == 0.03
    flat = developable.unfold_developable_patches(V, F, loose.face_patch, seam_edges=loose.seam_edges,
                                                  maximum_edge_strain=0.03)
    check_layout(V, F, flat, maximum_edge_strain=0.03)
    # Without folds, every edge sharper than fold_angle is cut.
    no_folds = developable.segment_developable_patches(V, F, allow_folds=False, fold_angle=20)
    assert len(no_folds.fold_edges) == 0
    dihedral = dihedral_angles(V, F)
    assert {e for e, (angle, _) in dihedral.items() if angle > 20.5} <= edge_set(no_folds.seam_edges)


def test_segmentation_and_unfolding_defaults(fandisk_pieces):
    V, F, patches = fandisk_pieces
    default = developable.segment_developable_patches(V, F)
    explicit = developable.segment_developable_patches(V, F, seam_edges=None, maximum_edge_strain=0.005,
                                                       sharp_edge_angle=None, allow_folds=True, fold_angle=30)
    for name in ("face_patch", "seam_edges", "fold_edges", "fold_angles"):
        assert np.array_equal(getattr(default, name), getattr(explicit, name))
    assert plain(default.report) == plain(explicit.report)
    assert not np.array_equal(default.face_patch, patches.face_patch)  # sharp_edge_angle has an effect
    u_default = developable.unfold_developable_patches(V, F, default.face_patch)
    # Without user seams, the seams of the layout are the edges between two patches.
    assert edge_set(u_default.seam_edges) == inter_patch_edges(F, default.face_patch)
    u_explicit = developable.unfold_developable_patches(V, F, default.face_patch, seam_edges=None,
                                                        maximum_edge_strain=0.005, fold_angle=30)
    assert np.array_equal(u_default.uv, u_explicit.uv)
    assert plain(u_default.report) == plain(u_explicit.report)
    u_folds = developable.unfold_developable_patches(V, F, default.face_patch, fold_angle=10)
    assert len(u_folds.fold_edges) > len(u_default.fold_edges)


# ---------------------------------------------------------------------------------------------
# The chain on elephant: approximation, segmentation, merging, unfolding, cut patterns.

@pytest.fixture(scope="module")
def elephant_chain(cgal_mesh):
    V0, F = cgal_mesh("elephant.off")
    diagonal = np.linalg.norm(V0.max(axis=0) - V0.min(axis=0))
    d = 0.015 * diagonal
    V1, r = developable.developable_approximation(V0, F, maximum_deviation=d)
    assert r.status == "SUCCESS"
    segmented = developable.segment_developable_patches(V1, F)
    arrays = copies(V0, V1, F, segmented.face_patch, segmented.seam_edges)
    V2, merged, merging = developable.merge_developable_patches(
        V1, F, segmented.face_patch, reference_points=V0, maximum_deviation=d,
        target_number_of_patches=40)
    assert_unchanged(arrays, [V0, V1, F, segmented.face_patch, segmented.seam_edges])
    flat = developable.unfold_developable_patches(V2, F, merged.face_patch, seam_edges=merged.seam_edges)
    return dict(V0=V0, V1=V1, V2=V2, F=F, d=d, segmented=segmented, merged=merged, merging=merging, flat=flat)


def test_merging_reduces_the_pieces_within_the_bounds(elephant_chain):
    c = elephant_chain
    F, merged, merging = c["F"], c["merged"], c["merging"]
    before = c["segmented"].report.number_of_patches
    after = merged.report.number_of_patches
    assert merging.status == "SUCCESS"
    assert merging.initial_number_of_patches == before
    assert after < before and after <= 40
    assert merging.number_of_merges >= before - after
    assert merging.patches.number_of_patches == after
    assert merged.uv is None
    fp = merged.face_patch
    assert fp.min() == 0 and fp.max() == after - 1 and np.all(np.bincount(fp) > 0)
    assert inter_patch_edges(F, fp) <= edge_set(merged.seam_edges)
    # Within the deviation bound of the reference points (the input of the approximation).
    assert np.linalg.norm(c["V2"] - c["V0"], axis=1).max() <= c["d"] * (1 + 1e-9)
    assert merging.refinement.max_deviation <= c["d"] * (1 + 1e-9)
    assert merging.refinement.maximum_deviation == pytest.approx(c["d"], rel=1e-12)
    assert not np.array_equal(c["V2"], c["V1"])  # the merging moves vertices
    # The merged pieces lie flat within the strain bound.
    check_layout(c["V2"], F, c["flat"])
    assert c["flat"].report.number_of_patches == after


def test_refinement_lowers_the_inner_defects(elephant_chain):
    c = elephant_chain
    seg = c["segmented"]
    arrays = copies(c["V0"], c["V1"], c["F"], seg.face_patch, seg.seam_edges)
    V_new, refinement = developable.refine_developable_patches(
        c["V1"], c["F"], seg.face_patch, reference_points=c["V0"], maximum_deviation=c["d"],
        seam_edges=seg.seam_edges, number_of_iterations=4)
    assert_unchanged(arrays, [c["V0"], c["V1"], c["F"], seg.face_patch, seg.seam_edges])
    assert refinement.status == "SUCCESS" and refinement.number_of_iterations <= 4
    assert isinstance(refinement.max_inner_angle_defect_of_patch, list)
    assert refinement.max_inner_angle_defect < refinement.initial_max_inner_angle_defect
    assert np.linalg.norm(V_new - c["V0"], axis=1).max() <= c["d"] * (1 + 1e-9)
    assert len(refinement.max_inner_angle_defect_of_patch) == seg.report.number_of_patches
    # Its inner vertices (interior, all faces in one patch, no seam at it): the defects recomputed.
    defects, _ = developable.angle_defects(V_new, c["F"])
    F = c["F"]
    patch_of_vertex = {}
    inner = np.ones(len(V_new), dtype=bool)
    for f, tri in enumerate(F.tolist()):
        for v in tri:
            if patch_of_vertex.setdefault(v, seg.face_patch[f]) != seg.face_patch[f]:
                inner[v] = False
    for i, j in seg.seam_edges.tolist():
        inner[i] = inner[j] = False
    inner &= ~np.isnan(defects)
    assert refinement.number_of_inner_vertices == inner.sum()
    assert defects[inner].max() == pytest.approx(refinement.max_inner_angle_defect, rel=1e-6)


@pytest.fixture()
def pattern_inputs(elephant_chain):
    """The merged elephant, 300 mm long (its longest side), in millimetres."""
    c = elephant_chain
    unit = 300.0 / np.ptp(c["V0"], axis=0).max()
    return c["V2"], c["F"], c["flat"], dict(length_unit_in_millimeters=unit, seam_edges=c["merged"].seam_edges)


def svg_cut_outlines(path):
    root = ET.parse(path).getroot()
    assert root.tag == SVG + "svg"
    assert root.get("width").endswith("mm")
    groups = {g.get("id"): g for g in root.iter(SVG + "g")}
    assert "CUT" in groups
    return [p for p in groups["CUT"].iter() if p.tag in (SVG + "path", SVG + "polyline", SVG + "polygon")]


def test_svg_pattern(elephant_chain, pattern_inputs, tmp_path):
    V, F, flat, keywords = pattern_inputs
    path = tmp_path / "pattern.svg"
    arrays = copies(V, F, flat.face_patch, flat.uv)
    result = developable.write_cut_pattern(str(path), V, F, flat.face_patch, flat.uv, **keywords)
    assert_unchanged(arrays, [V, F, flat.face_patch, flat.uv])
    assert result.status == "SUCCESS" and result.unit == "mm"
    assert result.number_of_pieces == flat.report.number_of_patches
    assert len(result.pieces) == result.number_of_pieces
    assert result.number_of_pages == 0
    assert len(svg_cut_outlines(path)) == result.number_of_pieces


def test_pattern_file_name_may_be_a_path(pattern_inputs, tmp_path):
    # As open(), numpy.save() or meshio.write() take one.
    V, F, flat, keywords = pattern_inputs
    developable.write_cut_pattern(str(tmp_path / "a.svg"), V, F, flat.face_patch, flat.uv, **keywords)
    developable.write_cut_pattern(tmp_path / "b.svg", V, F, flat.face_patch, flat.uv, **keywords)
    assert (tmp_path / "a.svg").read_bytes() == (tmp_path / "b.svg").read_bytes()


def test_dxf_pattern(pattern_inputs, tmp_path):
    ezdxf = pytest.importorskip("ezdxf")
    V, F, flat, keywords = pattern_inputs
    path = tmp_path / "pattern.dxf"
    try:
        result = developable.write_cut_pattern(str(path), V, F, flat.face_patch, flat.uv, **keywords)
    except developable.Error as e:
        if e.status == "FORMAT_UNAVAILABLE":
            pytest.skip("built without dxflib")
        raise
    doc = ezdxf.readfile(str(path))
    auditor = doc.audit()
    assert not auditor.has_errors
    outlines = [e for e in doc.modelspace()
                if e.dxftype() in ("LWPOLYLINE", "POLYLINE") and e.dxf.layer.upper() == "CUT" and e.is_closed]
    assert len(outlines) == result.number_of_pieces == flat.report.number_of_patches


@pytest.mark.skipif(shutil.which("pdfinfo") is None, reason="pdfinfo (poppler-utils) is not installed")
@pytest.mark.parametrize("page", ["sheet", "a4"])
def test_pdf_pattern(pattern_inputs, tmp_path, page):
    V, F, flat, keywords = pattern_inputs
    path = tmp_path / ("pattern_%s.pdf" % page)
    try:
        # Sheets of 600 x 400 mm (their sizes are given in mesh units).
        unit = keywords["length_unit_in_millimeters"]
        result = developable.write_cut_pattern(str(path), V, F, flat.face_patch, flat.uv, pdf_page=page,
                                               sheet_width=600 / unit, sheet_height=400 / unit, **keywords)
    except developable.Error as e:
        if e.status == "FORMAT_UNAVAILABLE":
            pytest.skip("built without cairo")
        raise
    assert path.read_bytes()[:5] == b"%PDF-"
    info = subprocess.run(["pdfinfo", str(path)], capture_output=True, text=True, check=True).stdout
    pages = int([line.split()[-1] for line in info.splitlines() if line.startswith("Pages:")][0])
    assert pages == result.number_of_pages >= 1
    assert result.number_of_pieces == flat.report.number_of_patches
    assert result.unit == "mm"
    assert result.sheet_width == pytest.approx(600, rel=1e-12) and result.sheet_height == pytest.approx(400, rel=1e-12)
    if page == "sheet":
        assert result.number_of_pages == result.number_of_sheets
    else:
        assert result.number_of_pages > result.number_of_sheets  # a 600 x 400 sheet takes several A4 tiles


def test_cut_pattern_defaults(pattern_inputs, tmp_path):
    V, F, flat, keywords = pattern_inputs
    unit = keywords["length_unit_in_millimeters"]
    seams = keywords["seam_edges"]
    a = developable.write_cut_pattern(str(tmp_path / "a.svg"), V, F, flat.face_patch, flat.uv, seam_edges=seams,
                                      length_unit_in_millimeters=unit)
    b = developable.write_cut_pattern(str(tmp_path / "b.svg"), V, F, flat.face_patch, flat.uv, seam_edges=seams,
                                      length_unit_in_millimeters=unit, sheet_width=0, sheet_height=0,
                                      seam_allowance=0, glue_tab_width=0, piece_spacing=None, sheet_margin=None,
                                      minimum_text_height=None, cut_line_tolerance=None, maximum_edge_strain=0.005,
                                      fold_angle=30, pdf_page="sheet")
    assert (tmp_path / "a.svg").read_bytes() == (tmp_path / "b.svg").read_bytes()
    assert plain(a) == plain(b)
    assert a.number_of_sheets == 1 and a.number_of_tabs == 0
    # Glue tabs: one tab per seam run on one of its two pieces, drawn in the file.
    tabs = developable.write_cut_pattern(str(tmp_path / "tabs.svg"), V, F, flat.face_patch, flat.uv, seam_edges=seams,
                                         length_unit_in_millimeters=unit, glue_tab_width=5 / unit)
    assert tabs.number_of_tabs > 0 and tabs.number_of_tabs == sum(p.number_of_tabs for p in tabs.pieces)
    assert (tmp_path / "tabs.svg").read_bytes() != (tmp_path / "a.svg").read_bytes()
