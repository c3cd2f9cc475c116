// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The conservative raster mask of a rotated polygon: the cells of the nesting's grid that the
// polygon may touch, with the runs and filters that the search of a position reads
// (nesting_occupancy_sheet.h).
//
// Why conservative by construction, not by sampling: masks that share no cell must hold polygons
// that share no point. In each row strip [y0, y1] of cells, every point of the polygon lies either
// on a vertical segment that reaches y0 or y1 inside the polygon (so it is inside a span of the
// scanline y0 or y1) or on one that leaves the polygon through an edge within the strip (so it is
// inside the x-range of that edge's part in the strip). Marking the cells over these spans and
// ranges covers the polygon. The strip and the ranges are widened by a guard (1e-9 of the
// coordinates' magnitude) far above the rounding of the rotated and translated coordinates, so the
// polygon that place() returns stays inside its cells.

#ifndef CGAL_POLYGON_MESH_PROCESSING_INTERNAL_POLYGON_NESTING_NESTING_RASTER_MASK_H
#define CGAL_POLYGON_MESH_PROCESSING_INTERNAL_POLYGON_NESTING_NESTING_RASTER_MASK_H

#include <CGAL/Polygon_mesh_processing/internal/Polygon_nesting/nesting_piece.h>
#include <CGAL/Polygon_mesh_processing/internal/Polygon_nesting/nesting_bit_rows.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <numeric>
#include <utility>
#include <vector>

namespace CGAL {
namespace Polygon_mesh_processing {
namespace internal {
namespace Polygon_nesting {
namespace raster {

struct Cell_span
{
  int row, first, last; // cells first..last of a mask row
};

// One rotation of a piece as the grid sees it. Cell (i, j) of the mask covers
// [origin_x + i cell, origin_x + (i+1) cell] x [origin_y + j cell, origin_y + (j+1) cell] in
// rotated coordinates.
struct Rotated_mask
{
  Rotation rotation;
  double origin_x = 0, origin_y = 0;
  int width = 0, height = 0;            // in cells
  std::vector<Cell_span> spans;         // the marked cells, longest spans first (likeliest to collide)
  std::vector<int> widest_of_row;       // the longest span of each row
  std::vector<std::pair<int, int> > widest_spans; // (length, row) of the rows, longest first
  std::vector<Cell_span> filter_spans;  // a few rows' longest spans, spread over the mask
  std::vector<std::pair<int, int> > filter_columns; // (length, column) of a few columns' longest runs
  std::size_t number_of_cells = 0;
  std::vector<Word> dilated;            // the mask dilated by the spacing (nesting_mask_dilation.h),
  int dilated_words = 0;                // made once, as every placement of the mask marks it
};

struct Grid
{
  double cell = 0;
  int columns = 0, rows = 0;
  int words = 0;    // per row
  int dilation = 0; // ceil(spacing / cell), at most the grid's size (which already fills a sheet)
};

// The mask's rotation, origin and size in cells: the box of the rotated polygon grown by the
// guard; false when it is larger than the grid.
inline bool frame_mask(const Polyline_2d& outer, const Rotation& rotation, const Grid& grid, double guard,
                       Rotated_mask& mask)
{
  double min_x, min_y, max_x, max_y;
  rotated_box(outer, rotation, min_x, min_y, max_x, max_y);
  mask.rotation = rotation;
  mask.origin_x = min_x - guard;
  mask.origin_y = min_y - guard;
  const double cells_x = std::floor((max_x + guard - mask.origin_x) / grid.cell) + 1;
  const double cells_y = std::floor((max_y + guard - mask.origin_y) / grid.cell) + 1;
  if(!(cells_x <= grid.columns && cells_y <= grid.rows))
    return false;
  mask.width = int(cells_x);
  mask.height = int(cells_y);
  return true;
}

// The marked cells of a mask being made, as rows of words, and the strips they are marked in.
struct Mask_raster
{
  Mask_raster(const Rotated_mask& framed_mask, double cell_size, double guard_size)
    : mask(framed_mask), cell(cell_size), guard(guard_size), words((framed_mask.width + 63) / 64),
      cells(std::size_t(framed_mask.height) * std::size_t(words), 0)
  {}

  // Strip j, widened by the guard, is [strip_bottom(j), strip_top(j)].
  double strip_bottom(int j) const { return mask.origin_y + j * cell - guard; }
  double strip_top(int j) const { return mask.origin_y + (j + 1) * cell + guard; }
  int clamp_strip(double j) const { return int((std::max)(0., (std::min)(j, double(mask.height - 1)))); }

  // Marks the cells of row j over [from_x, to_x] widened by the guard.
  void mark(int j, double from_x, double to_x)
  {
    const double first = std::floor((from_x - guard - mask.origin_x) / cell);
    const double last = std::floor((to_x + guard - mask.origin_x) / cell);
    const int a = int((std::max)(first, 0.)), b = int((std::min)(last, double(mask.width - 1)));
    if(a <= b)
      set_bits(&cells[std::size_t(j) * words], a, b);
  }

  const Rotated_mask& mask;
  double cell, guard;
  int words; // per row
  std::vector<Word> cells;
};

// (b) The part of each edge of the rotated rings (outer boundary and holes) within each strip. On
// the way, the crossings of the scanlines (the strip bottoms are lines 2j, the strip tops 2j + 1),
// half-open in y so that each line has an even number: returned as (line, x).
inline std::vector<std::pair<std::size_t, double> > mark_edge_parts(Mask_raster& raster,
                                                                    const std::vector<Polyline_2d>& rings)
{
  std::vector<std::pair<std::size_t, double> > crossings;
  const Rotated_mask& mask = raster.mask;
  const double cell = raster.cell, guard = raster.guard;
  for(const Polyline_2d& q : rings)
  {
    const std::size_t n = q.size();
    for(std::size_t i = 0; i < n; ++i)
    {
      const Point_2d& a = q[i];
      const Point_2d& b = q[(i + 1) % n];
      const double low = (std::min)(a[1], b[1]), high = (std::max)(a[1], b[1]);
      const double left = (std::min)(a[0], b[0]), right = (std::max)(a[0], b[0]);
      auto x_at = [&](double y) {
        return (std::min)(right, (std::max)(left, a[0] + (y - a[1]) * (b[0] - a[0]) / (b[1] - a[1])));
      };
      const int j_first = raster.clamp_strip(std::floor((low - guard - mask.origin_y) / cell) - 1);
      const int j_last = raster.clamp_strip(std::floor((high + guard - mask.origin_y) / cell) + 1);
      for(int j = j_first; j <= j_last; ++j)
      {
        const double bottom = raster.strip_bottom(j), top = raster.strip_top(j);
        const double from_y = (std::max)(low, bottom), to_y = (std::min)(high, top);
        if(from_y > to_y)
          continue;
        if(high == low)
        {
          raster.mark(j, left, right);
          continue;
        }
        const double x0 = x_at(from_y), x1 = x_at(to_y);
        raster.mark(j, (std::min)(x0, x1), (std::max)(x0, x1));
        if(low <= bottom && bottom < high)
          crossings.emplace_back(2 * std::size_t(j), x_at(bottom));
        if(low <= top && top < high)
          crossings.emplace_back(2 * std::size_t(j) + 1, x_at(top));
      }
    }
  }
  return crossings;
}

// (a) The spans of the scanlines inside the piece (even-odd over its rings); the crossings bucketed by line (a counting
// sort), then sorted along each line.
inline void mark_scanline_spans(Mask_raster& raster, const std::vector<std::pair<std::size_t, double> >& crossings)
{
  std::vector<std::size_t> line_start(2 * std::size_t(raster.mask.height) + 1, 0);
  for(const std::pair<std::size_t, double>& c : crossings)
    ++line_start[c.first + 1];
  std::partial_sum(line_start.begin(), line_start.end(), line_start.begin());
  std::vector<double> xs(crossings.size());
  {
    std::vector<std::size_t> next(line_start.begin(), line_start.end() - 1);
    for(const std::pair<std::size_t, double>& c : crossings)
      xs[next[c.first]++] = c.second;
  }
  for(std::size_t line = 0; line + 1 < line_start.size(); ++line)
  {
    const std::size_t first = line_start[line], last = line_start[line + 1];
    if(first == last)
      continue;
    std::sort(xs.begin() + first, xs.begin() + last);
    if((last - first) % 2 != 0) // cannot happen with the half-open rule; stay conservative anyway
      raster.mark(int(line / 2), xs[first], xs[last - 1]);
    else
      for(std::size_t k = first; k < last; k += 2)
        raster.mark(int(line / 2), xs[k], xs[k + 1]);
  }
}

// The runs of marked cells, in rows (the mask's spans, longest first, and the longest of each
// row) and in columns (the tallest run of each column).
inline void collect_runs(const Mask_raster& raster, Rotated_mask& mask, std::vector<Cell_span>& longest_of_row,
                         std::vector<int>& tallest_of_column)
{
  const int width = mask.width, height = mask.height, words = raster.words;
  mask.spans.clear();
  mask.number_of_cells = 0;
  std::vector<int>& widest_of_row = mask.widest_of_row;
  widest_of_row.assign(std::size_t(height), 0);
  longest_of_row.clear();
  std::vector<int> column_run(std::size_t(width), 0);
  tallest_of_column.assign(std::size_t(width), 0);
  for(int j = 0; j < height; ++j)
  {
    const Word* row = &raster.cells[std::size_t(j) * words];
    Cell_span longest = { j, 0, -1 };
    for(int x = next_bit(row, words, 0, true); x < width;)
    {
      const int end = (std::min)(next_bit(row, words, x, false), width) - 1;
      mask.spans.push_back({ j, x, end });
      mask.number_of_cells += std::size_t(end - x + 1);
      if(end - x > longest.last - longest.first)
        longest = mask.spans.back();
      x = next_bit(row, words, end + 1, true);
    }
    widest_of_row[std::size_t(j)] = longest.last - longest.first + 1;
    if(longest.last >= longest.first)
      longest_of_row.push_back(longest);
    for(int x = 0; x < width; ++x)
    {
      int& run = column_run[std::size_t(x)];
      run = ((row[x >> 6] >> (x & 63)) & 1) ? run + 1 : 0;
      tallest_of_column[std::size_t(x)] = (std::max)(tallest_of_column[std::size_t(x)], run);
    }
  }
  std::stable_sort(mask.spans.begin(), mask.spans.end(), [](const Cell_span& s, const Cell_span& t) {
    return s.last - s.first > t.last - t.first;
  });
}

// The rows, widest first; among rows as wide (a rectangle's), spread over the mask (in
// bit-reversed order), so that the row check of find_position() finds a blocked row early.
inline void order_widest_spans(Rotated_mask& mask)
{
  mask.widest_spans.clear();
  for(int j = 0; j < mask.height; ++j)
    if(mask.widest_of_row[std::size_t(j)] > 0)
      mask.widest_spans.emplace_back(mask.widest_of_row[std::size_t(j)], j);
  auto bit_reversed = [](int j) {
    unsigned r = 0;
    for(int b = 0; b < 16; ++b)
      r |= ((unsigned(j) >> b) & 1u) << (15 - b);
    return r;
  };
  std::sort(mask.widest_spans.begin(), mask.widest_spans.end(),
            [&](const std::pair<int, int>& s, const std::pair<int, int>& t) {
              return s.first != t.first ? s.first > t.first : bit_reversed(s.second) < bit_reversed(t.second);
            });
}

// The filters: a few rows and columns spread over the mask, the longest (most selective) first.
inline void choose_filters(Rotated_mask& mask, const std::vector<Cell_span>& longest_of_row,
                           const std::vector<int>& tallest_of_column)
{
  const std::size_t filter_size = 8;
  mask.filter_spans.clear();
  for(std::size_t i = 0; i < filter_size && !longest_of_row.empty(); ++i)
  {
    const Cell_span& s = longest_of_row[i * (longest_of_row.size() - 1) / (filter_size - 1)];
    if(mask.filter_spans.empty() || mask.filter_spans.back().row != s.row)
      mask.filter_spans.push_back(s);
  }
  std::stable_sort(mask.filter_spans.begin(), mask.filter_spans.end(), [](const Cell_span& s, const Cell_span& t) {
    return s.last - s.first > t.last - t.first;
  });
  mask.filter_columns.clear();
  for(std::size_t i = 0; i < filter_size; ++i)
  {
    const int x = int(i * std::size_t(mask.width - 1) / (filter_size - 1));
    if(tallest_of_column[std::size_t(x)] > 0 && (mask.filter_columns.empty() || mask.filter_columns.back().second != x))
      mask.filter_columns.emplace_back(tallest_of_column[std::size_t(x)], x);
  }
  std::stable_sort(mask.filter_columns.begin(), mask.filter_columns.end(),
                   [](const std::pair<int, int>& s, const std::pair<int, int>& t) { return s.first > t.first; });
}

// The conservative mask of the piece `rings` (outer boundary first, then its holes) rotated by
// `rotation`, each point grown by `guard` in x and y; false when it is larger than the grid. The
// argument of the header holds with holes too: the scanline spans are inside the region by the
// even-odd rule over all rings, and a vertical segment leaves the region through an edge of any
// ring. Cells that lie entirely inside a hole stay free, so other pieces may go there.
inline bool make_mask(const std::vector<Polyline_2d>& rings, const Rotation& rotation, const Grid& grid,
                      double guard, Rotated_mask& mask)
{
  if(rings.empty() || !frame_mask(rings.front(), rotation, grid, guard, mask))
    return false;
  std::vector<Polyline_2d> rotated;
  for(const Polyline_2d& ring : rings)
    rotated.push_back(place(ring, rotation, Point_2d{ { 0, 0 } }));
  Mask_raster raster(mask, grid.cell, guard);
  mark_scanline_spans(raster, mark_edge_parts(raster, rotated));
  std::vector<Cell_span> longest_of_row;
  std::vector<int> tallest_of_column;
  collect_runs(raster, mask, longest_of_row, tallest_of_column);
  order_widest_spans(mask);
  choose_filters(mask, longest_of_row, tallest_of_column);
  return true;
}

} // namespace raster
} // namespace Polygon_nesting
} // namespace internal
} // namespace Polygon_mesh_processing
} // namespace CGAL

#endif // CGAL_POLYGON_MESH_PROCESSING_INTERNAL_POLYGON_NESTING_NESTING_RASTER_MASK_H
