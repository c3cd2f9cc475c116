// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The cut pattern in memory, as the file writers (SVG, DXF) see it: placed pieces made of closed
// polygons, polylines and text, in the user's unit, on sheets laid side by side. Everything the
// writers draw is computed before (outline, allowance, tabs, labels, nesting), so the two writers
// draw the same pattern and differ only in syntax.

#ifndef CGAL_POLYGON_MESH_PROCESSING_INTERNAL_CUT_PATTERN_CUT_PATTERN_DATA_H
#define CGAL_POLYGON_MESH_PROCESSING_INTERNAL_CUT_PATTERN_CUT_PATTERN_DATA_H

#include <CGAL/Polygon_mesh_processing/internal/Developable_common/flat_polygon.h>

#include <cstddef>
#include <string>
#include <vector>

namespace CGAL {
namespace Polygon_mesh_processing {
namespace internal {
namespace Cut_pattern {

using Developable_common::Point_2d;
using Developable_common::Polyline_2d;
using Developable_common::signed_area;

struct Pattern_text
{
  Point_2d position; // centre of the text
  double height = 0; // cap height, in the pattern's unit
  double angle = 0;  // radians, counterclockwise from the x axis
  std::string text;
};

struct Pattern_piece
{
  std::size_t patch = 0;          // the patch id of the face_patch_map
  std::size_t sheet = 0;          // the sheet it is nested on (0-based)
  Polyline_2d cut_line;           // closed, counterclockwise: where the sheet is cut
  Polyline_2d outline;            // closed, counterclockwise: the piece's (simplified) outline, the seam line
  std::vector<Polyline_2d> fold_lines; // open: where a tab folds, or the seam line inside an allowance
  // Open: the folds inside the piece (fold_marks.h), seen from the printed side, the outside of the
  // surface: a mountain fold is convex there, a valley fold concave.
  std::vector<Polyline_2d> mountain_folds, valley_folds;
  std::vector<Pattern_text> labels;    // the piece number first, then the seam marks, then the fold angles
  std::vector<Polyline_2d> leaders;    // open: from a seam or fold to its mark, where the mark had to move away
  double area_3d = 0;             // area of the 3D piece
  double outline_area = 0;        // area of the flat outline (without allowance and tabs)
};

struct Pattern
{
  std::vector<Pattern_piece> pieces; // placed in sheet coordinates: each sheet is [0,w] x [0,h]
  double sheet_width = 0, sheet_height = 0;
  std::size_t number_of_sheets = 0;
  double sheet_gap = 0; // sheet k is drawn at x = k (sheet_width + sheet_gap)
  std::string unit;     // "mm", "cm", "m" or "in"
};

} // namespace Cut_pattern
} // namespace internal
} // namespace Polygon_mesh_processing
} // namespace CGAL

#endif // CGAL_POLYGON_MESH_PROCESSING_INTERNAL_CUT_PATTERN_CUT_PATTERN_DATA_H
