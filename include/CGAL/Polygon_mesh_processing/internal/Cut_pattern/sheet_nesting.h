// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The nesting of a cut pattern's pieces on sheets, through the polygon nesting
// (Polygon_nesting/raster_nesting.h): this header only adapts the cut pattern's terms (cut lines,
// rotations in radians, the min-area rectangle of a piece too large) to it.
//
// Rotations: the orientation of each piece's minimum-area enclosing rectangle, its quarter turns,
// and the four turns halfway between (eight in all). The flattening leaves pieces in arbitrary
// orientations; the min-area rectangle is where their box is tightest, and long pieces then lie
// along the axes; the diagonal ones let pieces fill the corners that the others leave.
// The search's budget is bounded (pattern_evaluations below): the cut pattern must stay fast on a
// few hundred pieces. Its objective on sheets (bottom_left_fill.h): fewer sheets, then less on the
// last one, so that the search fills the others.

#ifndef CGAL_POLYGON_MESH_PROCESSING_INTERNAL_CUT_PATTERN_SHEET_NESTING_H
#define CGAL_POLYGON_MESH_PROCESSING_INTERNAL_CUT_PATTERN_SHEET_NESTING_H

#include <CGAL/Polygon_mesh_processing/internal/Cut_pattern/cut_pattern_data.h>
#include <CGAL/Polygon_mesh_processing/internal/Polygon_nesting/nesting_piece.h>
#include <CGAL/Polygon_mesh_processing/internal/Polygon_nesting/raster_nesting.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/convex_hull_2.h>
#include <CGAL/min_quadrilateral_2.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <iterator>
#include <vector>

namespace CGAL {
namespace Polygon_mesh_processing {
namespace internal {
namespace Cut_pattern {

struct Nesting_result
{
  // PLACED: every piece has a sheet. INVALID_INPUT: a sheet size or spacing that is not finite, a
  // sheet side not > 0, a negative spacing, or a polygon with a non-finite coordinate.
  // PIECE_TOO_LARGE: some piece fits the sheet in none of its rotations.
  enum class Outcome { PLACED, INVALID_INPUT, PIECE_TOO_LARGE };
  Outcome outcome = Outcome::INVALID_INPUT;
  std::size_t too_large_piece = 0;   // meaningful only with PIECE_TOO_LARGE: the index in `polygons` of
                                     // the first piece that fits no sheet
  double too_large_width = 0, too_large_height = 0; // its min-area rectangle, longer side first
  std::size_t number_of_sheets = 0;
  std::vector<std::size_t> sheet;     // per polygon (all three empty unless PLACED; 0 for an empty polygon)
  std::vector<double> rotation;       // per polygon, radians counterclockwise, applied first
  std::vector<Point_2d> translation;  // per polygon, applied after the rotation: placed = R(rotation) p + translation
  explicit operator bool() const { return outcome == Outcome::PLACED; }
};

namespace sheet_nesting_detail {

// The nesting turns quarter turns exactly (make_rotation()); a rotation in radians comes back to
// its quarter turn when it is within half the snapping distance of candidate_rotations() (which
// snaps degrees within 1e-7 of a multiple of 90), so that place() and the nesting agree on the
// coordinates of a piece that fits its sheet only exactly (no guard then absorbs a difference).
inline Polygon_nesting::Rotation rotation_of_radians(double radians)
{
  const double degrees = radians * (180 / CGAL_PI), quarter = 90 * std::round(degrees / 90);
  if(std::abs(degrees - quarter) < 0.5e-7)
    return Polygon_nesting::make_rotation(quarter);
  Polygon_nesting::Rotation r;
  r.degrees = degrees;
  r.cosine = std::cos(radians);
  r.sine = std::sin(radians);
  return r;
}

} // namespace sheet_nesting_detail

// Applies a placement to a polygon.
inline Polyline_2d place(const Polyline_2d& polygon, double rotation, const Point_2d& translation)
{
  return Polygon_nesting::place(polygon, sheet_nesting_detail::rotation_of_radians(rotation), translation);
}

namespace sheet_nesting_detail {

// Layouts the search evaluates: 3600 placements of a piece, 2 to 50 layouts, so that the time
// stays about the same whatever the number of pieces; none once the pieces are on as few sheets
// as their area allows. Measured on the cut_patterns benchmark (72 to 220 pieces in 8 rotations):
// 100 layouts took fandisk's tabbed pattern from 4 A3 sheets to 3 (material 44.6 % to 59.5 %),
// no other pattern lost a sheet with 24 or 100.
inline std::size_t pattern_evaluations(std::size_t pieces)
{
  return (std::max)(std::size_t(2), (std::min)(std::size_t(50), std::size_t(3600) / (std::max)(pieces, std::size_t(1))));
}

// The rotation (radians) that makes the min-area enclosing rectangle axis-parallel, and that
// rectangle's sides (longer first).
inline void min_area_rectangle(const Polyline_2d& polygon, double& rotation, double& longer, double& shorter)
{
  typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
  std::vector<K::Point_2> points, hull;
  points.reserve(polygon.size());
  for(const Point_2d& p : polygon)
    points.emplace_back(p[0], p[1]);
  CGAL::convex_hull_2(points.begin(), points.end(), std::back_inserter(hull));
  rotation = 0;
  if(hull.size() >= 3)
  {
    std::vector<K::Point_2> rectangle;
    CGAL::min_rectangle_2(hull.begin(), hull.end(), std::back_inserter(rectangle));
    if(rectangle.size() == 4)
      rotation = -std::atan2(rectangle[1].y() - rectangle[0].y(), rectangle[1].x() - rectangle[0].x());
  }
  else if(hull.size() == 2)
    rotation = -std::atan2(hull[1].y() - hull[0].y(), hull[1].x() - hull[0].x());
  // The sides measured on the rotated polygon, not on the constructed rectangle.
  double min_x, min_y, max_x, max_y;
  Polygon_nesting::Rotation r;
  r.cosine = std::cos(rotation);
  r.sine = std::sin(rotation);
  Polygon_nesting::rotated_box(polygon, r, min_x, min_y, max_x, max_y);
  longer = polygon.empty() ? 0 : (std::max)(max_x - min_x, max_y - min_y);
  shorter = polygon.empty() ? 0 : (std::min)(max_x - min_x, max_y - min_y);
}

// The eighth turns from the min-area rectangle's orientation, in degrees in (-180, 180], the
// rectangle's own first (ties between equal placements go to it).
inline std::vector<Polygon_nesting::Rotation> candidate_rotations(double rectangle_rotation)
{
  std::vector<Polygon_nesting::Rotation> rotations;
  for(int eighth : { 0, 2, 4, 6, 1, 3, 5, 7 })
  {
    double degrees = std::remainder(rectangle_rotation * (180 / CGAL_PI) + 45.0 * eighth, 360.0);
    if(degrees <= -180)
      degrees += 360;
    if(std::abs(degrees - 90 * std::round(degrees / 90)) < 1e-7)
      degrees = 90 * std::round(degrees / 90);
    rotations.push_back(Polygon_nesting::make_rotation(degrees));
  }
  return rotations;
}

// The sheet size and spacing are finite, the sides > 0, the spacing >= 0, and every coordinate is
// finite.
inline bool valid_input(const std::vector<Polyline_2d>& polygons, double width, double height, double spacing)
{
  if(!(std::isfinite(width) && std::isfinite(height) && std::isfinite(spacing)) || !(width > 0) ||
     !(height > 0) || !(spacing >= 0))
    return false;
  for(const Polyline_2d& polygon : polygons)
    for(const Point_2d& p : polygon)
      if(!std::isfinite(p[0]) || !std::isfinite(p[1]))
        return false;
  return true;
}

} // namespace sheet_nesting_detail

// Places each polygon on a sheet [0,width] x [0,height] so that any two placed polygons on the same
// sheet are at least `spacing` apart (spacing >= 0) and each lies inside its sheet. Deterministic
// (no dependence on threads, no randomness).
inline Nesting_result nest_on_sheets(const std::vector<Polyline_2d>& polygons, double width, double height,
                                     double spacing)
{
  namespace d = sheet_nesting_detail;
  namespace pn = Polygon_nesting;
  Nesting_result result;
  if(!d::valid_input(polygons, width, height, spacing))
    return result;
  std::vector<pn::Piece> pieces;
  std::vector<std::size_t> polygon_of_piece;
  std::vector<double> longer, shorter;
  for(std::size_t i = 0; i < polygons.size(); ++i)
  {
    if(polygons[i].empty())
      continue;
    double rotation = 0, l = 0, s = 0;
    d::min_area_rectangle(polygons[i], rotation, l, s);
    pn::Piece piece;
    piece.rings = { polygons[i] };
    piece.rotations = d::candidate_rotations(rotation);
    pieces.push_back(std::move(piece));
    polygon_of_piece.push_back(i);
    longer.push_back(l);
    shorter.push_back(s);
  }
  pn::Container container;
  container.width = width;
  container.height = height;
  pn::Nesting_settings settings;
  settings.spacing = spacing;
  settings.evaluations = d::pattern_evaluations(pieces.size());
  settings.stop_at_fewest_sheets = true;
  const pn::Nested_pieces nested = pn::nest_pieces(pieces, container, settings);
  if(!nested.placed)
  {
    result.outcome = Nesting_result::Outcome::PIECE_TOO_LARGE;
    result.too_large_piece = polygon_of_piece[nested.too_large_piece];
    result.too_large_width = longer[nested.too_large_piece];
    result.too_large_height = shorter[nested.too_large_piece];
    return result;
  }
  result.sheet.assign(polygons.size(), 0);
  result.rotation.assign(polygons.size(), 0);
  result.translation.assign(polygons.size(), Point_2d{ { 0, 0 } });
  for(std::size_t k = 0; k < pieces.size(); ++k)
  {
    const std::size_t i = polygon_of_piece[k];
    result.sheet[i] = nested.sheet[k];
    // place() computes the same cosines from it (rotation_of_radians()).
    result.rotation[i] = pieces[k].rotations[nested.rotation[k]].degrees * (CGAL_PI / 180);
    result.translation[i] = nested.translation[k];
  }
  result.number_of_sheets = (std::max)(nested.number_of_sheets, std::size_t(polygons.empty() ? 0 : 1));
  result.outcome = Nesting_result::Outcome::PLACED;
  return result;
}

} // namespace Cut_pattern
} // namespace internal
} // namespace Polygon_mesh_processing
} // namespace CGAL

#endif // CGAL_POLYGON_MESH_PROCESSING_INTERNAL_CUT_PATTERN_SHEET_NESTING_H
