// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// A picture as its writers (picture_svg.h, picture_png.h) draw it, in millimetres from the top-left
// corner: filled polygons in drawing order, each followed by the lines drawn with it (so that a
// nearer face drawn later hides them too), then the texts. Every polygon is counter-clockwise on
// the page (as seen), so that overlapping polygons of one fill merged into one path stay filled.

#ifndef CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABILITY_MEASURES_PICTURE_DRAWING_H
#define CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABILITY_MEASURES_PICTURE_DRAWING_H

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace CGAL {
namespace Polygon_mesh_processing {
namespace internal {
namespace Developability_measures {

typedef std::array<double, 2> Page_point;

// The kinds of lines: the outline of the model (a thin grey line where it ends on the page or
// against what lies behind), the border between two pieces (a thick dark line), and the folds
// inside a piece in the cut pattern's papercraft conventions: mountain dash-dot (brown), valley
// dashed (green).
enum class Line_kind
{
  OUTLINE,
  PIECE_BORDER,
  MOUNTAIN_FOLD,
  VALLEY_FOLD
};

struct Picture_line
{
  Page_point from, to;
  Line_kind kind;
};

struct Picture_polygon
{
  std::vector<Page_point> corners;
  std::uint32_t fill = 0xffffff; // 0xRRGGBB
  std::vector<Picture_line> lines;
};

struct Picture_text
{
  Page_point at;       // the start of the baseline, or its middle if `centred`
  double size = 4;     // the font size, mm
  std::string text;    // plain ASCII
  bool centred = false;
  bool bold = false;
};

struct Picture_drawing
{
  double width = 0, height = 0; // mm
  std::vector<Picture_polygon> polygons;
  std::vector<Picture_text> texts;
};

struct Line_style
{
  const char* css_class;
  double width;          // mm
  std::uint32_t colour;  // 0xRRGGBB
  std::vector<double> dashes; // mm, on and off in turn; empty: solid
};

inline Line_style line_style(Line_kind kind)
{
  switch(kind)
  {
    case Line_kind::PIECE_BORDER: return { "border", 0.35, 0x1a1a1a, {} };
    case Line_kind::MOUNTAIN_FOLD: return { "mountain", 0.3, 0xa05000, { 1.8, 0.6, 0.3, 0.6 } };
    case Line_kind::VALLEY_FOLD: return { "valley", 0.3, 0x008040, { 1.2, 0.6 } };
    case Line_kind::OUTLINE: break;
  }
  return { "outline", 0.18, 0x707070, {} };
}

// In the order the writers draw them after a polygon.
constexpr Line_kind all_line_kinds[4] = { Line_kind::OUTLINE, Line_kind::MOUNTAIN_FOLD, Line_kind::VALLEY_FOLD,
                                          Line_kind::PIECE_BORDER };

} // namespace Developability_measures
} // namespace internal
} // namespace Polygon_mesh_processing
} // namespace CGAL

#endif // CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABILITY_MEASURES_PICTURE_DRAWING_H
