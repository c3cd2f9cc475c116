// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Nests pieces (polygons, with holes) on sheets or along a strip, without overlap and at least a
// spacing apart: a raster bottom-left fill (bottom_left_fill.h) whose placement order a local
// search improves (nesting_search.h). This header is the driver: the container's frame, the
// resolution of the grids, the guard, and the layout back in the caller's frame. The parts:
//   nesting_piece.h            the pieces, their rotations, and the one place() expression,
//   nesting_bit_rows.h         rows of cells as 64-bit words,
//   nesting_raster_mask.h      the conservative mask of a rotated piece (holes left free),
//   nesting_mask_dilation.h    the spacing, as a dilation of the placed masks,
//   nesting_occupancy_sheet.h  the sheet and the search of a position on it,
//   bottom_left_fill.h         the placement of the pieces in an order,
//   nesting_search.h           the search over orders.
//
// Why a raster rather than exact no-fit polygons (Minkowski_sum_2), measured and weighed here:
// - Correct by construction: masks that share no cell hold pieces that share no point
//   (nesting_raster_mask.h proves it, holes included), and the spacing is a dilation
//   (nesting_mask_dilation.h). No-fit polygons of non-convex pieces need a decomposition, the union
//   of the parts' sums, and their intersections with the others' for every candidate: each of
//   these is exact (Epeck) and costs milliseconds per pair, so a layout of 100 pieces costs seconds
//   and a local search that evaluates hundreds of layouts is out of reach in the time allowed.
// - Fast enough to search: one layout of the ESICUP instances takes 0.2 ms (fu, 12 pieces) to
//   10 ms (shirts, 99 pieces) at 40 cells across the median piece, 0.7 to 57 ms at 100, so
//   hundreds to thousands of orders are tried within seconds.
// - The price: each piece is rounded out to whole cells (about one cell per side), a few points of
//   density at 40 cells across the median piece. The benchmark (nesting_esicup.cpp) reports the
//   densities against the best-known layouts: 7 to 10 points below them at 100 cells, 9 to 15
//   points with the greedy order alone.
// - Tried and dropped: strip-length shrinking (cut the strip 1 % shorter and search an order that
//   fits every piece, leaving out those that do not fit) gained nothing for the same budget: the
//   smallest piece never fitted a strip even two cells shorter.
// - libnest2d (Debian 12) was tried before: its NFP placer throws on plain rectangles and its
//   bottom-left placer returns overlapping pieces.
//
// A strip (fixed height, length to minimise) is nested as a sheet turned a quarter: the strip's
// height becomes the sheet's width and its length the sheet's height, so that "lowest top" means
// "shortest strip". The pieces are turned a quarter the other way first, so the rotations the
// caller allows are the ones the pieces get.

#ifndef CGAL_POLYGON_MESH_PROCESSING_INTERNAL_POLYGON_NESTING_RASTER_NESTING_H
#define CGAL_POLYGON_MESH_PROCESSING_INTERNAL_POLYGON_NESTING_RASTER_NESTING_H

#include <CGAL/Polygon_mesh_processing/internal/Polygon_nesting/bottom_left_fill.h>
#include <CGAL/Polygon_mesh_processing/internal/Polygon_nesting/nesting_piece.h>
#include <CGAL/Polygon_mesh_processing/internal/Polygon_nesting/nesting_search.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <utility>
#include <vector>

namespace CGAL {
namespace Polygon_mesh_processing {
namespace internal {
namespace Polygon_nesting {

// Sheets of width x height (as many as needed), or a strip of the given height.
struct Container
{
  bool strip = false;
  double width = 0, height = 0; // for a strip, only the height
};

struct Nesting_settings
{
  double spacing = 0;
  // Cells across the median piece's shorter side that the grid aims at (then bounded, see
  // choose_cell()); 0: the sheets' grid of 1024 or 2048 cells along the longer side.
  double cells_per_piece = 0;
  std::size_t evaluations = 1; // layouts the search evaluates (1: the greedy order by area only)
  // On sheets: no search once the pieces are on as few sheets as their area allows (the cut
  // pattern's choice: its measure of material counts the last sheet whole).
  bool stop_at_fewest_sheets = false;
};

struct Nested_pieces
{
  bool placed = false;
  std::size_t too_large_piece = 0; // meaningful unless `placed`
  std::vector<std::size_t> sheet, rotation; // per piece; rotation indexes the piece's rotations
  std::vector<Point_2d> translation;        // placed = R(rotation) p + translation
  std::size_t number_of_sheets = 0;
  double strip_length = 0; // for a strip: the largest x of the placed pieces
};

namespace raster {

// The cell of the sheets' grid at resolution N: N cells along the longer side of the sheet, or
// N / 2 along the shorter side when that is finer (a sheet more than twice as long as wide, as a
// roll), but at most 4 N along the longer side.
inline double sheet_cell_size(double width, double height, std::size_t resolution)
{
  const double longer = (std::max)(width, height), shorter = (std::min)(width, height), n = double(resolution);
  return (std::max)(longer / (4 * n), (std::min)(longer / n, shorter / (n / 2)));
}

// N = 1024, or 2048 for at most 1000 pieces whose median shorter side is under 64 cells of 1024.
// Raster waste per piece is about a cell on each side plus the spacing rounded up to cells, so it
// matters in proportion to cell / (shorter side). Measured on cut patterns: 1024 cells along the
// sheet are within 0.5 % of 2048 when the pieces' median shorter side is about 100 cells, at a
// third of the time; with about 25 cells, 2048 gains 3 %.
inline std::size_t automatic_resolution(std::vector<double> shorter_sides, double width, double height)
{
  const std::size_t coarse = 1024, fine = 2048, most_pieces_for_fine = 1000;
  if(shorter_sides.empty() || shorter_sides.size() > most_pieces_for_fine)
    return coarse;
  std::nth_element(shorter_sides.begin(), shorter_sides.begin() + shorter_sides.size() / 2, shorter_sides.end());
  const double median = shorter_sides[shorter_sides.size() / 2];
  return median < 64 * sheet_cell_size(width, height, coarse) ? fine : coarse;
}

// The shorter side of each piece's box in its first rotation.
inline std::vector<double> shorter_sides(const std::vector<Piece>& pieces)
{
  std::vector<double> sides;
  for(const Piece& piece : pieces)
  {
    double min_x, min_y, max_x, max_y;
    rotated_box(piece.rings.front(), piece.rotations.front(), min_x, min_y, max_x, max_y);
    sides.push_back((std::min)(max_x - min_x, max_y - min_y));
  }
  return sides;
}

// The grid's cell: `cells_per_piece` cells across the median shorter side, but no more than 4096
// cells across the sheet's shorter side (the strip's height) nor fewer than 256, so that memory and
// time stay bounded whatever the pieces.
inline double choose_cell(const std::vector<Piece>& pieces, double width, double height, double cells_per_piece)
{
  std::vector<double> sides = shorter_sides(pieces);
  if(!(cells_per_piece > 0))
    return sheet_cell_size(width, height, automatic_resolution(sides, width, height));
  std::nth_element(sides.begin(), sides.begin() + sides.size() / 2, sides.end());
  const double shorter = (std::min)(width, height);
  return (std::min)(shorter / 256, (std::max)(shorter / 4096, sides[sides.size() / 2] / cells_per_piece));
}

inline Grid make_grid(double width, double height, double spacing, double cell)
{
  Grid grid;
  grid.cell = cell;
  grid.columns = int(std::floor(width / cell));
  grid.rows = int(std::floor(height / cell));
  grid.words = (grid.columns + 63) / 64;
  // A dilation by the grid's size already covers the whole grid: a piece then has a sheet alone.
  grid.dilation = int((std::min)(std::ceil(spacing / cell), double((std::max)(grid.columns, grid.rows))));
  if(grid.dilation * cell < spacing && grid.dilation < (std::max)(grid.columns, grid.rows))
    ++grid.dilation;
  return grid;
}

// Far above the rounding of coordinates up to the input's and the container's magnitude (a few
// units in the last place). A guard of one cell was measured to cost 2 to 7 points of utilisation
// for nothing: the exact checks pass with this one.
inline double guard_for(const std::vector<Piece>& pieces, double width, double height)
{
  double largest = (std::max)(width, height);
  for(const Piece& piece : pieces)
    for(const Polyline_2d& ring : piece.rings)
      for(const Point_2d& p : ring)
        largest = (std::max)(largest, (std::max)(std::abs(p[0]), std::abs(p[1])));
  return 1e-9 * 2 * largest;
}

inline void keep_layout(const Layout& layout, Nested_pieces& out)
{
  const std::size_t n = layout.placements.size();
  out.sheet.resize(n);
  out.rotation.resize(n);
  out.translation.resize(n);
  for(std::size_t i = 0; i < n; ++i)
  {
    out.sheet[i] = layout.placements[i].sheet;
    out.rotation[i] = layout.placements[i].rotation;
    out.translation[i] = layout.placements[i].translation;
  }
  out.number_of_sheets = layout.number_of_sheets;
  out.placed = true;
}

inline Nested_pieces nest_on_sheets(const std::vector<Piece>& pieces, double width, double height,
                                    const Nesting_settings& settings)
{
  Nested_pieces out;
  const Grid grid = make_grid(width, height, settings.spacing,
                              choose_cell(pieces, width, height, settings.cells_per_piece));
  Bottom_left_fill fill(pieces, grid, guard_for(pieces, width, height), width, height, pieces.size());
  out.too_large_piece = fill.make_masks();
  if(out.too_large_piece < pieces.size())
    return out;
  std::size_t fewest = 0;
  if(settings.stop_at_fewest_sheets)
  {
    double total_area = 0;
    for(const Piece& piece : pieces)
      total_area += piece_area(piece);
    fewest = (std::max)(std::size_t(1), std::size_t(std::ceil(total_area / (width * height) * (1 - 1e-12))));
  }
  keep_layout(search_order(fill, pieces, settings.evaluations, fewest), out);
  return out;
}

// Whether some rotation of a (turned) piece gets a mask as wide as the strip's grid at most: the
// computation of frame_mask(), with the guard.
inline bool fits_strip_grid(const Piece& turned, const Grid& grid, double guard)
{
  for(const Rotation& r : turned.rotations)
  {
    double min_x, min_y, max_x, max_y;
    rotated_box(turned.rings.front(), r, min_x, min_y, max_x, max_y);
    const double origin = min_x - guard;
    if(std::floor((max_x + guard - origin) / grid.cell) + 1 <= grid.columns)
      return true;
  }
  return false;
}

// The rotation in which a piece is at most as high as the strip, exactly; or its rotations' count.
inline std::size_t exact_fit_rotation(const Piece& piece, double strip_height)
{
  for(std::size_t r = 0; r < piece.rotations.size(); ++r)
  {
    double min_x, min_y, max_x, max_y;
    rotated_box(piece.rings.front(), piece.rotations[r], min_x, min_y, max_x, max_y);
    if(max_y - min_y <= strip_height)
      return r;
  }
  return piece.rotations.size();
}

// The strip, as a sheet turned a quarter (see the header's comment): its length grows (doubles)
// until every piece fits. A piece that fits the strip's height only exactly, not once rounded out
// to cells, is laid after the others, beside them (`exact_fits`: its index and rotation).
inline Nested_pieces nest_along_strip(const std::vector<Piece>& pieces, double strip_height,
                                      const Nesting_settings& settings)
{
  Nested_pieces out;
  const Rotation quarter = make_rotation(90);
  std::vector<Piece> turned = pieces;
  double total_area = 0, longest = 0;
  for(Piece& piece : turned)
  {
    for(Polyline_2d& ring : piece.rings)
      ring = place(ring, quarter, Point_2d{ { 0, 0 } });
    total_area += piece_area(piece);
    double min_x, min_y, max_x, max_y;
    rotated_box(piece.rings.front(), make_rotation(0), min_x, min_y, max_x, max_y);
    longest = (std::max)(longest, (std::max)(max_x - min_x, max_y - min_y));
  }
  const double cell = choose_cell(turned, strip_height, strip_height, settings.cells_per_piece);
  std::vector<std::size_t> rastered;                         // indices of the pieces nested on the grid
  std::vector<std::pair<std::size_t, std::size_t> > exact_fits; // (piece, rotation)
  out.sheet.assign(pieces.size(), 0);
  out.rotation.assign(pieces.size(), 0);
  out.translation.assign(pieces.size(), Point_2d{ { 0, 0 } });
  double guard = 0;
  for(double length = 2 * total_area / strip_height + longest + settings.spacing + 4 * cell;; length *= 2)
  {
    const Grid grid = make_grid(strip_height, length, settings.spacing, cell);
    guard = guard_for(turned, strip_height, length);
    rastered.clear();
    exact_fits.clear();
    std::vector<Piece> on_grid;
    for(std::size_t i = 0; i < pieces.size(); ++i)
    {
      if(fits_strip_grid(turned[i], grid, guard))
      {
        rastered.push_back(i);
        on_grid.push_back(turned[i]);
        continue;
      }
      const std::size_t r = exact_fit_rotation(pieces[i], strip_height);
      if(r == pieces[i].rotations.size())
      {
        out.too_large_piece = i;
        return out;
      }
      exact_fits.emplace_back(i, r);
    }
    if(on_grid.empty())
      break;
    Bottom_left_fill fill(on_grid, grid, guard, strip_height, length, 1);
    if(fill.make_masks() < on_grid.size())
      continue; // a piece longer than this length: double it
    const Layout layout = search_order(fill, on_grid, settings.evaluations);
    if(!layout.complete)
      continue;
    // Back to the strip's frame: placed = R(-90) (R(r) R(90) p + t') + (0, H) = R(r) p + (t'y, H - t'x).
    for(std::size_t k = 0; k < rastered.size(); ++k)
    {
      const Placement& placement = layout.placements[k];
      out.rotation[rastered[k]] = placement.rotation;
      out.translation[rastered[k]] = { { placement.translation[1], strip_height - placement.translation[0] } };
    }
    break;
  }
  out.strip_length = 0;
  for(std::size_t i : rastered)
    for(const Point_2d& p : place(pieces[i].rings.front(), pieces[i].rotations[out.rotation[i]], out.translation[i]))
      out.strip_length = (std::max)(out.strip_length, p[0]);
  for(const std::pair<std::size_t, std::size_t>& fit : exact_fits)
  {
    const Piece& piece = pieces[fit.first];
    double min_x, min_y, max_x, max_y;
    rotated_box(piece.rings.front(), piece.rotations[fit.second], min_x, min_y, max_x, max_y);
    // -min_y puts the lowest point at 0 exactly and the highest at the rounded height, <= H; the
    // guard keeps the spacing despite the rounding of the sum.
    const double start = out.strip_length > 0 ? out.strip_length + settings.spacing + guard : 0;
    out.rotation[fit.first] = fit.second;
    out.translation[fit.first] = { { start - min_x, -min_y } };
    for(const Point_2d& p : place(piece.rings.front(), piece.rotations[fit.second], out.translation[fit.first]))
      out.strip_length = (std::max)(out.strip_length, p[0]);
  }
  out.number_of_sheets = 1;
  out.placed = true;
  return out;
}

} // namespace raster

// Nests `pieces` (valid: finite coordinates, simple rings, at least one rotation each) in the
// container; deterministic.
inline Nested_pieces nest_pieces(const std::vector<Piece>& pieces, const Container& container,
                                 const Nesting_settings& settings)
{
  if(pieces.empty())
  {
    Nested_pieces none;
    none.placed = true;
    return none;
  }
  return container.strip ? raster::nest_along_strip(pieces, container.height, settings)
                         : raster::nest_on_sheets(pieces, container.width, container.height, settings);
}

} // namespace Polygon_nesting
} // namespace internal
} // namespace Polygon_mesh_processing
} // namespace CGAL

#endif // CGAL_POLYGON_MESH_PROCESSING_INTERNAL_POLYGON_NESTING_RASTER_NESTING_H
