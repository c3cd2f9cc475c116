// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The cut pattern in memory, as the file writers (SVG, DXF) see it: placed pieces made of closed
// polygons, polylines and text, in the user's unit, on sheets laid side by side. Everything the
// writers draw is computed before (outline, allowance, tabs, labels, nesting), so the two writers
// draw the same pattern and differ only in syntax.

#ifndef CGAL_POLYGON_MESH_PROCESSING_INTERNAL_CUT_PATTERN_CUT_PATTERN_DATA_H
#define CGAL_POLYGON_MESH_PROCESSING_INTERNAL_CUT_PATTERN_CUT_PATTERN_DATA_H

#include <array>
#include <cstddef>
#include <string>
#include <vector>

namespace CGAL {
namespace Polygon_mesh_processing {
namespace internal {
namespace Cut_pattern {

typedef std::array<double, 2> Point_2d;
// A closed polygon lists each vertex once (the last joins the first); an open polyline lists its
// ends.
typedef std::vector<Point_2d> Polyline_2d;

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
  std::vector<Polyline_2d> fold_lines; // open: where a tab folds, or the seam line inside an allowance
  std::vector<Pattern_text> labels;    // the piece number first, then the seam marks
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

// Positive for a counterclockwise polygon.
inline double signed_area(const Polyline_2d& polygon)
{
  double twice = 0;
  for(std::size_t i = 0, n = polygon.size(); i < n; ++i)
  {
    const Point_2d& a = polygon[i];
    const Point_2d& b = polygon[(i + 1) % n];
    twice += a[0] * b[1] - a[1] * b[0];
  }
  return twice / 2;
}

} // namespace Cut_pattern
} // namespace internal
} // namespace Polygon_mesh_processing
} // namespace CGAL

#endif // CGAL_POLYGON_MESH_PROCESSING_INTERNAL_CUT_PATTERN_CUT_PATTERN_DATA_H
