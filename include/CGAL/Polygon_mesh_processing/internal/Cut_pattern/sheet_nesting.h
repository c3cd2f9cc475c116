// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Nests the flat pieces of a cut pattern on rectangular sheets without overlap: a raster
// bottom-left placement. Each sheet is an occupancy grid of square cells; each piece, in four
// rotations, is a conservative raster mask of the cells it may touch; the pieces go largest first,
// each to the first sheet where one of its masks fits, at the position whose top is lowest, then
// leftmost; a piece that fits no open sheet opens a new one. This header is the driver: the
// rotations, the resolution of the grids, and the placement of the pieces in turn; the parts are
//   nesting_bit_rows.h         rows of cells as 64-bit words,
//   nesting_raster_mask.h      the conservative mask of a rotated polygon,
//   nesting_mask_dilation.h    the spacing, as a dilation of the placed masks,
//   nesting_occupancy_sheet.h  the sheet and the search of a position on it.
//
// Why this design:
// - libnest2d (Debian 12) was tried: its NFP placer throws on plain rectangles and its bottom-left
//   placer returns overlapping pieces. A raster packer is simple enough to be proven correct:
//   masks that share no cell hold polygons that share no point (nesting_raster_mask.h says why
//   the masks are conservative, nesting_mask_dilation.h why the spacing holds).
// - Rotations: the orientation of the minimum-area enclosing rectangle and its quarter turns. The
//   flattening leaves pieces in arbitrary orientations; the min-area rectangle is where their box
//   is tightest, and long pieces then lie along the axes.
// - Speed: masks and sheets are rows of 64-bit words, searched with the filters that
//   nesting_occupancy_sheet.h describes.
// - Deterministic: a single thread, no randomness; ties break by piece index, then rotation order.

#ifndef CGAL_POLYGON_MESH_PROCESSING_INTERNAL_CUT_PATTERN_SHEET_NESTING_H
#define CGAL_POLYGON_MESH_PROCESSING_INTERNAL_CUT_PATTERN_SHEET_NESTING_H

#include <CGAL/Polygon_mesh_processing/internal/Cut_pattern/cut_pattern_data.h>
#include <CGAL/Polygon_mesh_processing/internal/Cut_pattern/nesting_occupancy_sheet.h>
#include <CGAL/Polygon_mesh_processing/internal/Cut_pattern/nesting_raster_mask.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/convex_hull_2.h>
#include <CGAL/min_quadrilateral_2.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <iterator>
#include <numeric>
#include <utility>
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

// Applies a placement to a polygon.
inline Polyline_2d place(const Polyline_2d& polygon, double rotation, const Point_2d& translation)
{
  const double cosine = std::cos(rotation), sine = std::sin(rotation);
  Polyline_2d placed;
  placed.reserve(polygon.size());
  for(const Point_2d& p : polygon)
  {
    const Point_2d r = sheet_nesting_detail::rotate(p, cosine, sine);
    placed.push_back({ { r[0] + translation[0], r[1] + translation[1] } });
  }
  return placed;
}

namespace sheet_nesting_detail {

// The rotation that makes the min-area enclosing rectangle axis-parallel, and that rectangle's
// sides (longer first).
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
  rotated_box(polygon, rotation, min_x, min_y, max_x, max_y);
  longer = polygon.empty() ? 0 : (std::max)(max_x - min_x, max_y - min_y);
  shorter = polygon.empty() ? 0 : (std::min)(max_x - min_x, max_y - min_y);
}

// In (-pi, pi].
inline double normalized_angle(double angle)
{
  angle = std::remainder(angle, 2 * CGAL_PI);
  return angle <= -CGAL_PI ? angle + 2 * CGAL_PI : angle;
}

// The quarter turns of the min-area rectangle's orientation. The unrotated quarter turns were
// measured too: they cost twice the time and lost utilisation (diagonal strips reach low
// positions that waste the space around them).
inline std::vector<double> candidate_rotations(double rectangle_rotation)
{
  std::vector<double> rotations;
  for(int quarter = 0; quarter < 4; ++quarter)
    rotations.push_back(normalized_angle(rectangle_rotation + quarter * CGAL_PI / 2));
  return rotations;
}

// The cell of the occupancy grids at resolution N: N cells along the longer side of the sheet, or
// N / 2 along the shorter side when that is finer (a sheet more than twice as long as wide, as a
// roll), but at most 4 N along the longer side.
inline double cell_size(double width, double height, std::size_t resolution)
{
  const double longer = (std::max)(width, height), shorter = (std::min)(width, height), n = double(resolution);
  return (std::max)(longer / (4 * n), (std::min)(longer / n, shorter / (n / 2)));
}

// N = 1024, or 2048 for at most 1000 pieces whose median shorter side is under 64 cells of 1024.
// Raster waste per piece is about a cell on each side plus the spacing rounded up to cells, so it
// matters in proportion to cell / (shorter side). Measured (the check program of the nesting):
// 1024 cells along the sheet are within 0.5 % of 2048 when the pieces' median shorter side is
// about 100 cells, at a third of the time; with about 25 cells, 2048 gains 3 %. The time grows
// with the pieces times the sheets they are tried on: 2048 only up to 1000 pieces (2000 small
// pieces took 2 s at 1024 and 5 s at 2048).
inline std::size_t automatic_resolution(std::vector<double> shorter_sides, double width, double height)
{
  const std::size_t coarse = 1024, fine = 2048, most_pieces_for_fine = 1000;
  if(shorter_sides.empty() || shorter_sides.size() > most_pieces_for_fine)
    return coarse;
  std::nth_element(shorter_sides.begin(), shorter_sides.begin() + shorter_sides.size() / 2, shorter_sides.end());
  const double median = shorter_sides[shorter_sides.size() / 2];
  return median < 64 * cell_size(width, height, coarse) ? fine : coarse;
}

// The sheet size and spacing are finite, the sides > 0, the spacing >= 0, and every coordinate is
// finite; on the way, the largest absolute coordinate.
inline bool valid_input(const std::vector<Polyline_2d>& polygons, double width, double height, double spacing,
                        double& largest_coordinate)
{
  if(!(std::isfinite(width) && std::isfinite(height) && std::isfinite(spacing)) || !(width > 0) ||
     !(height > 0) || !(spacing >= 0))
    return false;
  largest_coordinate = 0;
  for(const Polyline_2d& polygon : polygons)
    for(const Point_2d& p : polygon)
    {
      if(!std::isfinite(p[0]) || !std::isfinite(p[1]))
        return false;
      largest_coordinate = (std::max)(largest_coordinate, (std::max)(std::abs(p[0]), std::abs(p[1])));
    }
  return true;
}

// The grid of every sheet: its cell, size, and the spacing as a dilation in cells.
inline Grid make_grid(double width, double height, double spacing, const std::vector<double>& shorter_sides)
{
  Grid grid;
  const std::size_t resolution = automatic_resolution(shorter_sides, width, height);
  grid.cell = cell_size(width, height, resolution);
  const double cells = 4 * double(resolution); // at most, along the longer side
  grid.columns = int((std::min)(cells, std::floor(width / grid.cell)));
  grid.rows = int((std::min)(cells, std::floor(height / grid.cell)));
  grid.words = (grid.columns + 63) / 64;
  // A dilation by the grid's size already covers the whole grid: a piece then has a sheet alone.
  grid.dilation = int((std::min)(std::ceil(spacing / grid.cell), double((std::max)(grid.columns, grid.rows))));
  if(grid.dilation * grid.cell < spacing && grid.dilation < (std::max)(grid.columns, grid.rows))
    ++grid.dilation;
  return grid;
}

// A piece as the sheets see it: the masks of its rotations that fit an empty grid or, with none, a
// placement on a sheet of its own.
struct Piece_masks
{
  std::vector<Rotated_mask> masks;
  bool alone = false;
  double alone_rotation = 0;
  Point_2d alone_translation = { { 0, 0 } };
};

// The masks of the rotations that fit an empty grid. A piece with none may still fit the sheet
// exactly (not once rounded out to cells): it gets a sheet to itself, if place() puts it inside.
// False when it fits neither way.
inline bool make_piece_masks(const Polyline_2d& polygon, double rectangle_rotation, const Grid& grid, double guard,
                             double width, double height, Piece_masks& piece)
{
  const std::vector<double> rotations = candidate_rotations(rectangle_rotation);
  for(double rotation : rotations)
  {
    Rotated_mask mask;
    if(grid.rows > 0 && grid.columns > 0 && make_mask(polygon, rotation, grid, guard, mask))
      piece.masks.push_back(std::move(mask));
  }
  for(std::size_t r = 0; r < rotations.size() && piece.masks.empty() && !piece.alone; ++r)
  {
    double min_x, min_y, max_x, max_y;
    rotated_box(polygon, rotations[r], min_x, min_y, max_x, max_y);
    const Point_2d translation = { { -min_x, -min_y } };
    bool inside = true;
    for(const Point_2d& p : place(polygon, rotations[r], translation))
      inside = inside && p[0] >= 0 && p[0] <= width && p[1] >= 0 && p[1] <= height;
    if(inside)
    {
      piece.alone = true;
      piece.alone_rotation = rotations[r];
      piece.alone_translation = translation;
    }
  }
  return !piece.masks.empty() || piece.alone;
}

// Largest first: the small pieces then fill the gaps that the large ones leave.
inline std::vector<std::size_t> placement_order(const std::vector<Polyline_2d>& polygons)
{
  const std::size_t n = polygons.size();
  std::vector<double> area(n);
  for(std::size_t i = 0; i < n; ++i)
    area[i] = std::abs(signed_area(polygons[i]));
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), std::size_t(0));
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return area[a] > area[b]; });
  return order;
}

// Places the pieces in `order`, each on the first sheet where one of its masks fits, at the best
// position of its masks there (a new sheet when none fits); sets the placements of `result` and
// returns the number of sheets opened.
inline std::size_t place_on_sheets(const std::vector<Polyline_2d>& polygons, const std::vector<Piece_masks>& pieces,
                                   const std::vector<std::size_t>& order, const Grid& grid, Nesting_result& result)
{
  const std::size_t n = polygons.size();
  result.sheet.assign(n, 0);
  result.rotation.assign(n, 0);
  result.translation.assign(n, Point_2d{ { 0, 0 } });
  std::vector<Sheet> sheets;
  for(std::size_t i : order)
  {
    if(polygons[i].empty())
      continue;
    const Piece_masks& piece = pieces[i];
    if(piece.alone)
    {
      result.sheet[i] = sheets.size();
      result.rotation[i] = piece.alone_rotation;
      result.translation[i] = piece.alone_translation;
      sheets.push_back(full_sheet());
      continue;
    }
    for(std::size_t s = 0;; ++s)
    {
      const bool new_sheet = s == sheets.size();
      if(new_sheet)
        sheets.push_back(empty_sheet(grid));
      Position best;
      std::size_t best_mask = 0;
      for(std::size_t m = 0; m < piece.masks.size(); ++m)
        if(find_position(sheets[s], grid, piece.masks[m], best))
          best_mask = m;
      if(!best.found && !new_sheet)
        continue;
      // (An empty sheet takes every mask; were it not found there, (0, 0) would still be free.)
      const Rotated_mask& mask = piece.masks[best_mask];
      occupy(sheets[s], grid, mask, best.x, best.y);
      result.sheet[i] = s;
      result.rotation[i] = mask.rotation;
      result.translation[i] = { { best.x * grid.cell - mask.origin_x, best.y * grid.cell - mask.origin_y } };
      break;
    }
  }
  return sheets.size();
}

} // namespace sheet_nesting_detail

// Places each polygon on a sheet [0,width] x [0,height] so that any two placed polygons on the same
// sheet are at least `spacing` apart (spacing >= 0) and each lies inside its sheet. Deterministic
// (no dependence on threads, no randomness).
inline Nesting_result nest_on_sheets(const std::vector<Polyline_2d>& polygons, double width, double height,
                                     double spacing)
{
  namespace d = sheet_nesting_detail;
  Nesting_result result;
  const std::size_t n = polygons.size();
  double largest_coordinate = 0;
  if(!d::valid_input(polygons, width, height, spacing, largest_coordinate))
    return result;
  std::vector<double> rectangle_rotation(n, 0), longer(n, 0), shorter(n, 0), shorter_sides;
  for(std::size_t i = 0; i < n; ++i)
    if(!polygons[i].empty())
    {
      d::min_area_rectangle(polygons[i], rectangle_rotation[i], longer[i], shorter[i]);
      shorter_sides.push_back(shorter[i]);
    }
  const d::Grid grid = d::make_grid(width, height, spacing, shorter_sides);
  // Far above the rounding of coordinates up to the input's and the sheet's (a few units in the
  // last place). A guard of one cell was measured to cost 2 to 7 points of utilisation, and a sheet
  // more for the strips, for nothing: the exact checks pass with this one.
  const double guard = 1e-9 * ((std::max)(width, height) + largest_coordinate);

  std::vector<d::Piece_masks> pieces(n);
  for(std::size_t i = 0; i < n; ++i)
    if(!polygons[i].empty() &&
       !d::make_piece_masks(polygons[i], rectangle_rotation[i], grid, guard, width, height, pieces[i]))
    {
      result.outcome = Nesting_result::Outcome::PIECE_TOO_LARGE;
      result.too_large_piece = i;
      result.too_large_width = longer[i];
      result.too_large_height = shorter[i];
      return result;
    }

  const std::size_t sheets = d::place_on_sheets(polygons, pieces, d::placement_order(polygons), grid, result);
  result.number_of_sheets = (std::max)(sheets, std::size_t(n > 0 ? 1 : 0));
  result.outcome = Nesting_result::Outcome::PLACED;
  return result;
}

} // namespace Cut_pattern
} // namespace internal
} // namespace Polygon_mesh_processing
} // namespace CGAL

#endif // CGAL_POLYGON_MESH_PROCESSING_INTERNAL_CUT_PATTERN_SHEET_NESTING_H
