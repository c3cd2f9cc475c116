#!/usr/bin/env python3
# Copyright (c) 2026 The Developable_approximation authors.
# SPDX-License-Identifier: GPL-3.0-or-later
#
# Reads a cut pattern written by write_pattern_dxf() with ezdxf, an independent DXF reader, and
# prints what a test compares with the pattern it wrote, as JSON on stdout:
#   {"units": $INSUNITS,
#    "closed_cut_outlines": [{"area": signed shoelace area, "vertices": n}, ...],
#    "fold_lines": number of polylines on layer FOLD,
#    "folds": {"MOUNTAIN": {"lines", "segments", "length"}, "VALLEY": {...}}: the open polylines
#             of those layers, their segments and their total length,
#    "labels": [TEXT strings on layer LABEL],
#    "texts": [{"text", "x", "y", "height", "angle"}: each TEXT of layer LABEL, its alignment point
#              (the writer centres the text on it), cap height and rotation in degrees],
#    "cut_polygons": [[[x, y], ...], ...]: the closed polylines of layer CUT, in file order,
#    "fold_polylines": [[[x, y], ...], ...]: the polylines of layer FOLD (with an allowance, the
#                      closed outlines of the pieces),
#    "leaders": [[[x, y], ...], ...]: the open polylines of layer LABEL,
#    "sheets": [{"x0", "y0", "x1", "y1"}: bounding box of each closed polyline on layer SHEET]}
# Outlines and sheets are the closed LWPOLYLINE and POLYLINE entities of the layers CUT and
# SHEET, in file order; labels have their \U+XXXX escapes decoded. ezdxf's auditor runs first:
# any error it finds or anything it has to fix fails the script, as does any read error: exit
# status 1; 2 for a bad usage or a Python without ezdxf (Debian's
# python3-ezdxf installs it for /usr/bin/python3 only).
#
# Usage: read_dxf_pattern.py FILE.dxf

import json
import sys


def vertices_of(entity):
    """The (x, y) vertices of an LWPOLYLINE or a 2D POLYLINE, in order."""
    if entity.dxftype() == "LWPOLYLINE":
        return [(p[0], p[1]) for p in entity.get_points("xy")]
    return [(v.dxf.location.x, v.dxf.location.y) for v in entity.vertices]


def shoelace_area(points):
    """Signed area: positive for a counterclockwise polygon."""
    twice = 0.0
    for i, (x0, y0) in enumerate(points):
        x1, y1 = points[(i + 1) % len(points)]
        twice += x0 * y1 - x1 * y0
    return twice / 2


def main(argv):
    if len(argv) != 2:
        print("usage: read_dxf_pattern.py FILE.dxf", file=sys.stderr)
        return 2
    try:
        import ezdxf
    except ImportError:
        print("read_dxf_pattern.py: %s has no ezdxf module" % sys.executable, file=sys.stderr)
        return 2

    path = argv[1]
    try:
        doc = ezdxf.readfile(path)
    except Exception as e:  # IOError, ezdxf.DXFStructureError, a decoding error...
        print("read_dxf_pattern.py: cannot read %s: %s" % (path, e), file=sys.stderr)
        return 1
    auditor = doc.audit()
    if auditor.fixes:
        print("read_dxf_pattern.py: the audit fixed %d things, the first: %s"
              % (len(auditor.fixes), auditor.fixes[0].message), file=sys.stderr)
        return 1
    if auditor.has_errors:
        for e in auditor.errors:
            print("read_dxf_pattern.py: audit error: %s" % e.message, file=sys.stderr)
        return 1

    result = {
        "units": doc.header.get("$INSUNITS", 0),
        "closed_cut_outlines": [],
        "fold_lines": 0,
        "folds": {kind: {"lines": 0, "segments": 0, "length": 0.0} for kind in ("MOUNTAIN", "VALLEY")},
        "labels": [],
        "texts": [],
        "cut_polygons": [],
        "fold_polylines": [],
        "leaders": [],
        "sheets": [],
    }
    for entity in doc.modelspace():
        kind, layer = entity.dxftype(), entity.dxf.layer.upper()
        if kind in ("LWPOLYLINE", "POLYLINE"):
            if kind == "POLYLINE" and not entity.is_2d_polyline:
                continue
            points = vertices_of(entity)
            if layer == "FOLD":
                result["fold_lines"] += 1
                result["fold_polylines"].append(points + (points[:1] if entity.is_closed else []))
            elif layer == "LABEL":
                result["leaders"].append(points)
            elif layer in ("MOUNTAIN", "VALLEY"):
                folds = result["folds"][layer]
                folds["lines"] += 1
                folds["segments"] += len(points) - 1
                folds["length"] += sum(((points[i + 1][0] - points[i][0]) ** 2 +
                                        (points[i + 1][1] - points[i][1]) ** 2) ** 0.5
                                       for i in range(len(points) - 1))
            elif entity.is_closed and layer == "CUT":
                result["closed_cut_outlines"].append(
                    {"area": shoelace_area(points), "vertices": len(points)})
                result["cut_polygons"].append(points)
            elif entity.is_closed and layer == "SHEET" and points:
                xs, ys = [p[0] for p in points], [p[1] for p in points]
                result["sheets"].append(
                    {"x0": min(xs), "y0": min(ys), "x1": max(xs), "y1": max(ys)})
        elif kind in ("TEXT", "MTEXT") and layer == "LABEL":
            text = entity.dxf.text if kind == "TEXT" else entity.plain_text()
            # Before R2007 a character outside the code page is written \U+XXXX (what CAD
            # programs display decoded); ezdxf.readfile leaves it as is.
            result["labels"].append(ezdxf.decode_dxf_unicode(text))
            if kind == "TEXT":
                at = entity.dxf.align_point if entity.dxf.hasattr("align_point") else entity.dxf.insert
                result["texts"].append({"text": result["labels"][-1], "x": at.x, "y": at.y,
                                        "height": entity.dxf.height, "angle": entity.dxf.rotation})
    json.dump(result, sys.stdout)
    print()
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
