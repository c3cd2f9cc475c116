// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Nests the flat pieces of a cut pattern on rectangular sheets without overlap: a raster
// bottom-left placement. Each sheet is an occupancy grid of square cells; each piece, in a few
// rotations, is a conservative raster mask of the cells it may touch; the pieces go largest first,
// each to the first sheet where a mask fits, at the lowest, then leftmost, free position of any of
// its rotations; a piece that fits no open sheet opens a new one.
//
// Why this design:
// - libnest2d (Debian 12) was tried: its NFP placer throws on plain rectangles and its bottom-left
//   placer returns overlapping pieces. A raster packer is simple enough to be proven correct:
//   masks that share no cell hold polygons that share no point.
// - The mask is conservative by construction, not by sampling: in each row strip [y0, y1] of cells,
//   every point of the polygon lies either on a vertical segment that reaches y0 or y1 inside the
//   polygon (so it is inside a span of the scanline y0 or y1) or on one that leaves the polygon
//   through an edge within the strip (so it is inside the x-range of that edge's part in the strip).
//   Marking the cells over these spans and ranges covers the polygon. The strip and the ranges are
//   widened by a guard far larger than the rounding of the rotated and translated coordinates, so
//   the polygon that place() returns stays inside its cells.
// - Spacing: the sheet stores each placed mask dilated by k = ceil(spacing / cell) cells; a new
//   mask must not meet it. Cells k apart in x or y are k cells apart in distance, so the pieces are
//   at least `spacing` apart, losing less than a cell to rounding up. The sheet border gets no
//   spacing (the brief: a piece only has to lie inside its sheet).
// - Rotations: the orientation of the minimum-area enclosing rectangle and its quarter turns, and
//   the unrotated quarter turns; flat pieces come out of the flattening in arbitrary orientations,
//   and the min-area rectangle is where their bounding box is tightest.
// - Speed: masks and sheets are rows of 64-bit words; a mask is tested span by span, each span a
//   word-wise "highest occupied cell in [a, b]" query whose answer also tells how far right the
//   piece must jump, and a sheet row whose longest free run is shorter than the piece's widest span
//   rules the row out at once.
// - Deterministic: a single thread, no randomness; ties break by piece index, then rotation order.

#ifndef CGAL_POLYGON_MESH_PROCESSING_INTERNAL_CUT_PATTERN_SHEET_NESTING_H
#define CGAL_POLYGON_MESH_PROCESSING_INTERNAL_CUT_PATTERN_SHEET_NESTING_H

#include <CGAL/Polygon_mesh_processing/internal/Cut_pattern/cut_pattern_data.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/convex_hull_2.h>
#include <CGAL/min_quadrilateral_2.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <iterator>
#include <limits>
#include <numeric>
#include <vector>

namespace CGAL {
namespace Polygon_mesh_processing {
namespace internal {
namespace Cut_pattern {

struct Nesting_result
{
  bool ok = false;                    // false: some piece fits no sheet in any rotation (or bad input)
  std::size_t too_large_piece = 0;    // when !ok: the index of the first piece that fits no sheet
                                      // (the number of pieces when the sheet or spacing is invalid)
  double too_large_width = 0, too_large_height = 0; // its min-area rectangle, longer side first
  std::size_t number_of_sheets = 0;
  std::vector<std::size_t> sheet;     // per piece
  std::vector<double> rotation;       // per piece, radians counterclockwise, applied first
  std::vector<Point_2d> translation;  // per piece, applied after the rotation: placed = R(rotation) p + translation
};

// The resolution of the occupancy grids, in cells along the longer side of the sheet; 0 chooses it
// from the pieces (see automatic_resolution()).
struct Nesting_parameters
{
  std::size_t cells_along_longer_side = 0;
};

namespace sheet_nesting_detail {

typedef std::uint64_t Word;

// std::countl_zero, std::countr_zero and std::popcount are C++20; the package builds as C++17.
inline int highest_bit(Word word) // word != 0
{
#if defined(__GNUC__) || defined(__clang__)
  return 63 - __builtin_clzll(word);
#else
  int i = 63;
  while(!(word >> i))
    --i;
  return i;
#endif
}

inline int lowest_bit(Word word) // word != 0
{
#if defined(__GNUC__) || defined(__clang__)
  return __builtin_ctzll(word);
#else
  int i = 0;
  while(!((word >> i) & 1))
    ++i;
  return i;
#endif
}

inline int number_of_bits(Word word)
{
#if defined(__GNUC__) || defined(__clang__)
  return __builtin_popcountll(word);
#else
  int n = 0;
  for(; word; word &= word - 1)
    ++n;
  return n;
#endif
}

// Sets the bits first..last (inclusive) of a row of words.
inline void set_bits(Word* row, int first, int last)
{
  for(int w = first >> 6; w <= (last >> 6); ++w)
  {
    Word bits = ~Word(0);
    if(w == (first >> 6))
      bits &= ~Word(0) << (first & 63);
    if(w == (last >> 6) && (last & 63) != 63)
      bits &= (Word(2) << (last & 63)) - 1;
    row[w] |= bits;
  }
}

// The highest set bit among first..last, or -1.
inline int highest_set_bit(const Word* row, int first, int last)
{
  for(int w = last >> 6; w >= (first >> 6); --w)
  {
    Word bits = row[w];
    if(w == (last >> 6) && (last & 63) != 63)
      bits &= (Word(2) << (last & 63)) - 1;
    if(w == (first >> 6))
      bits &= ~Word(0) << (first & 63);
    if(bits)
      return 64 * w + highest_bit(bits);
  }
  return -1;
}

// The first bit at or after `from` that is set (or clear), or 64 words.
inline int next_bit(const Word* row, int words, int from, bool set)
{
  for(int w = from >> 6; w < words; ++w)
  {
    Word bits = set ? row[w] : ~row[w];
    if(w == (from >> 6))
      bits &= ~Word(0) << (from & 63);
    if(bits)
      return 64 * w + lowest_bit(bits);
  }
  return 64 * words;
}

// The same expression in the masks and in place(), so that both see the same rotated coordinates.
inline Point_2d rotate(const Point_2d& p, double cosine, double sine)
{
  return { { cosine * p[0] - sine * p[1], sine * p[0] + cosine * p[1] } };
}

inline void rotated_box(const Polyline_2d& polygon, double rotation, double& min_x, double& min_y,
                        double& max_x, double& max_y)
{
  const double cosine = std::cos(rotation), sine = std::sin(rotation);
  min_x = min_y = std::numeric_limits<double>::infinity();
  max_x = max_y = -min_x;
  for(const Point_2d& p : polygon)
  {
    const Point_2d r = rotate(p, cosine, sine);
    min_x = (std::min)(min_x, r[0]);
    max_x = (std::max)(max_x, r[0]);
    min_y = (std::min)(min_y, r[1]);
    max_y = (std::max)(max_y, r[1]);
  }
}

struct Cell_span
{
  int row, first, last; // cells first..last of a mask row
};

// One rotation of a piece as the grid sees it. Cell (i, j) of the mask covers
// [origin_x + i cell, origin_x + (i+1) cell] x [origin_y + j cell, origin_y + (j+1) cell] in
// rotated coordinates.
struct Rotated_mask
{
  double rotation = 0;
  double origin_x = 0, origin_y = 0;
  int width = 0, height = 0;            // in cells
  std::vector<Cell_span> spans;         // the marked cells, longest spans first (likeliest to collide)
  std::vector<int> widest_of_row;       // the longest span of each row
  std::vector<std::pair<int, int> > widest_spans; // (length, row) of the rows, longest first
  std::vector<Cell_span> filter_spans;  // a few rows' longest spans, spread over the mask
  std::size_t number_of_cells = 0;
  int dilation = 0;                     // the spacing in cells
  int grown_words = 0;                  // words per row of `grown`
  std::vector<Word> grown;              // the mask dilated by `dilation`: height + 2 dilation rows
};

struct Grid
{
  double cell = 0;
  int columns = 0, rows = 0;
  int words = 0;    // per row
  int dilation = 0; // ceil(spacing / cell)
};

// The conservative mask of `polygon` rotated by `rotation`, each point grown by `guard` in x and y;
// false when it is larger than the grid.
inline bool make_mask(const Polyline_2d& polygon, double rotation, const Grid& grid, double guard,
                      Rotated_mask& mask)
{
  const double cosine = std::cos(rotation), sine = std::sin(rotation);
  std::vector<Point_2d> q;
  q.reserve(polygon.size());
  for(const Point_2d& p : polygon)
    q.push_back(rotate(p, cosine, sine));
  double min_x, min_y, max_x, max_y;
  rotated_box(polygon, rotation, min_x, min_y, max_x, max_y);
  const double cell = grid.cell;
  mask.rotation = rotation;
  mask.origin_x = min_x - guard;
  mask.origin_y = min_y - guard;
  const double cells_x = std::floor((max_x + guard - mask.origin_x) / cell) + 1;
  const double cells_y = std::floor((max_y + guard - mask.origin_y) / cell) + 1;
  if(!(cells_x <= grid.columns && cells_y <= grid.rows))
    return false;
  const int width = int(cells_x), height = int(cells_y);
  mask.width = width;
  mask.height = height;
  const int words = (width + 63) / 64;
  std::vector<Word> core(std::size_t(height) * words, 0);

  // Strip j, widened by the guard, is [strip_bottom(j), strip_top(j)].
  auto strip_bottom = [&](int j) { return mask.origin_y + j * cell - guard; };
  auto strip_top = [&](int j) { return mask.origin_y + (j + 1) * cell + guard; };
  auto mark = [&](int j, double from_x, double to_x) {
    const double first = std::floor((from_x - guard - mask.origin_x) / cell);
    const double last = std::floor((to_x + guard - mask.origin_x) / cell);
    const int a = int((std::max)(first, 0.)), b = int((std::min)(last, double(width - 1)));
    if(a <= b)
      set_bits(&core[std::size_t(j) * words], a, b);
  };
  auto clamp_strip = [&](double j) { return int((std::max)(0., (std::min)(j, double(height - 1)))); };

  // (b) The part of each edge within each strip. On the way, the crossings of the scanlines (the
  // strip bottoms are lines 2j, the strip tops 2j + 1), half-open in y so that each line has an
  // even number.
  std::vector<std::pair<std::size_t, double> > crossings; // (line, x)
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
    const int j_first = clamp_strip(std::floor((low - guard - mask.origin_y) / cell) - 1);
    const int j_last = clamp_strip(std::floor((high + guard - mask.origin_y) / cell) + 1);
    for(int j = j_first; j <= j_last; ++j)
    {
      const double bottom = strip_bottom(j), top = strip_top(j);
      const double from_y = (std::max)(low, bottom), to_y = (std::min)(high, top);
      if(from_y > to_y)
        continue;
      if(high == low)
      {
        mark(j, left, right);
        continue;
      }
      const double x0 = x_at(from_y), x1 = x_at(to_y);
      mark(j, (std::min)(x0, x1), (std::max)(x0, x1));
      if(low <= bottom && bottom < high)
        crossings.emplace_back(2 * std::size_t(j), x_at(bottom));
      if(low <= top && top < high)
        crossings.emplace_back(2 * std::size_t(j) + 1, x_at(top));
    }
  }
  // (a) The spans of the scanlines inside the polygon; the crossings bucketed by line (a counting
  // sort), then sorted along each line.
  std::vector<std::size_t> line_start(2 * std::size_t(height) + 1, 0);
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
      mark(int(line / 2), xs[first], xs[last - 1]);
    else
      for(std::size_t k = first; k < last; k += 2)
        mark(int(line / 2), xs[k], xs[k + 1]);
  }

  // The runs of marked cells.
  mask.spans.clear();
  mask.number_of_cells = 0;
  std::vector<int>& widest_of_row = mask.widest_of_row;
  widest_of_row.assign(std::size_t(height), 0);
  for(int j = 0; j < height; ++j)
  {
    const Word* row = &core[std::size_t(j) * words];
    for(int x = next_bit(row, words, 0, true); x < width;)
    {
      const int end = (std::min)(next_bit(row, words, x, false), width) - 1;
      mask.spans.push_back({ j, x, end });
      mask.number_of_cells += std::size_t(end - x + 1);
      widest_of_row[std::size_t(j)] = (std::max)(widest_of_row[std::size_t(j)], end - x + 1);
      x = next_bit(row, words, end + 1, true);
    }
  }
  std::stable_sort(mask.spans.begin(), mask.spans.end(), [](const Cell_span& s, const Cell_span& t) {
    return s.last - s.first > t.last - t.first;
  });
  mask.widest_spans.clear();
  for(int j = 0; j < height; ++j)
    if(widest_of_row[std::size_t(j)] > 0)
      mask.widest_spans.emplace_back(widest_of_row[std::size_t(j)], j);
  std::stable_sort(mask.widest_spans.begin(), mask.widest_spans.end(),
                   [](const std::pair<int, int>& s, const std::pair<int, int>& t) { return s.first > t.first; });
  std::vector<Cell_span> longest_of_row; // by row
  for(const Cell_span& s : mask.spans) // longest first, so the first of each row is its longest
    if(std::none_of(longest_of_row.begin(), longest_of_row.end(), [&](const Cell_span& t) { return t.row == s.row; }))
      longest_of_row.push_back(s);
  std::sort(longest_of_row.begin(), longest_of_row.end(),
            [](const Cell_span& s, const Cell_span& t) { return s.row < t.row; });
  const std::size_t filter_size = 8;
  mask.filter_spans.clear();
  for(std::size_t i = 0; i < filter_size && !longest_of_row.empty(); ++i)
  {
    const Cell_span& s = longest_of_row[i * (longest_of_row.size() - 1) / (filter_size - 1)];
    if(mask.filter_spans.empty() || mask.filter_spans.back().row != s.row)
      mask.filter_spans.push_back(s);
  }

  // The mask dilated by the spacing: each span widened by k cells on both sides, then each row
  // ORed over the 2k + 1 rows up to it (in grown rows), by doubling windows: `window[g]` holds
  // the OR of rows g - size + 1 .. g, and two overlapping windows make any length.
  const int k = grid.dilation;
  const int grown_width = width + 2 * k, grown_height = height + 2 * k;
  const std::size_t gw = std::size_t((grown_width + 63) / 64);
  mask.dilation = k;
  mask.grown_words = int(gw);
  std::vector<Word> window(std::size_t(grown_height) * gw, 0);
  for(const Cell_span& s : mask.spans)
    set_bits(&window[std::size_t(s.row) * gw], s.first, s.last + 2 * k);
  const int length = 2 * k + 1;
  int size = 1;
  for(; 2 * size <= length; size *= 2)
    for(int g = grown_height - 1; g >= size; --g)
      for(std::size_t w = 0; w < gw; ++w)
        window[std::size_t(g) * gw + w] |= window[std::size_t(g - size) * gw + w];
  mask.grown = window;
  const int rest = length - size;
  if(rest > 0)
    for(int g = rest; g < grown_height; ++g)
      for(std::size_t w = 0; w < gw; ++w)
        mask.grown[std::size_t(g) * gw + w] |= window[std::size_t(g - rest) * gw + w];
  return true;
}

// Runs of free cells as bits, to test 64 positions of a span at once: in level l (0..6) of a
// row, bit x is set when the cells x .. x + 2^l - 1 are all free.
const int free_levels = 7;

struct Sheet
{
  std::vector<Word> occupied;    // rows of grid.words words: the dilated masks of the placed pieces
  std::vector<Word> free_from;   // per row, its free_levels levels of grid.words words
  std::vector<int> longest_free; // per row, the longest run of free cells
  std::size_t free_cells = 0;
};

inline void update_free_levels(Sheet& sheet, const Grid& grid, int row)
{
  const std::size_t words = std::size_t(grid.words);
  const Word* occupied = &sheet.occupied[std::size_t(row) * words];
  Word* level = &sheet.free_from[std::size_t(row) * free_levels * words];
  for(std::size_t w = 0; w < words; ++w)
    level[w] = ~occupied[w];
  if(grid.columns % 64 != 0)
    level[words - 1] &= (Word(1) << (grid.columns % 64)) - 1; // past the grid counts as occupied
  for(int l = 1; l < free_levels; ++l, level += words)
  {
    const int shift = 1 << (l - 1);
    for(std::size_t w = 0; w < words; ++w)
      level[words + w] = level[w] & ((level[w] >> shift) | (w + 1 < words ? level[w + 1] << (64 - shift) : 0));
  }
}

// The 64 bits of a row from bit `position` on (0 past the end).
inline Word bits_from(const Word* row, int words, long long position)
{
  const long long w = position >> 6;
  if(w >= words)
    return 0;
  const int offset = int(position & 63);
  Word bits = row[w] >> offset;
  if(offset != 0 && w + 1 < words)
    bits |= row[w + 1] << (64 - offset);
  return bits;
}

// Bit i is set when cells first + i .. first + i + length - 1 of the row are all free.
inline Word free_span_starts(const Sheet& sheet, const Grid& grid, int row, long long first, int length)
{
  const Word* levels = &sheet.free_from[std::size_t(row) * free_levels * std::size_t(grid.words)];
  if(length <= 64)
  {
    const int l = highest_bit(Word(length));
    const Word* level = levels + std::size_t(l) * grid.words;
    return bits_from(level, grid.words, first) & bits_from(level, grid.words, first + length - (1 << l));
  }
  const Word* level = levels + std::size_t(free_levels - 1) * grid.words;
  Word bits = bits_from(level, grid.words, first + length - 64);
  for(int i = 0; 64 * (i + 1) <= length && bits; ++i)
    bits &= bits_from(level, grid.words, first + 64 * i);
  return bits;
}

inline int longest_free_run(const Word* row, int columns)
{
  int longest = 0, run = 0; // `run`: the free cells that end where the current word starts
  for(int w = 0; 64 * w < columns; ++w)
  {
    Word free = ~row[w];
    if(columns - 64 * w < 64)
      free &= (Word(1) << (columns - 64 * w)) - 1; // past the grid counts as occupied
    if(free == ~Word(0))
    {
      run += 64;
      continue;
    }
    // The run from bit 0 continues the previous one; runs that reach bit 63 go on in the next word.
    const int head = lowest_bit(~free);
    longest = (std::max)(longest, run + head);
    run = 0;
    if(head > 0)
      free &= ~((Word(1) << head) - 1);
    while(free)
    {
      const int begin = lowest_bit(free);
      const int length = lowest_bit(~(free >> begin)); // begin > 0, so the top bits of ~ are set
      if(begin + length == 64)
      {
        run = length;
        break;
      }
      longest = (std::max)(longest, length);
      free &= ~((Word(1) << (begin + length)) - 1);
    }
  }
  return (std::max)(longest, run);
}

inline Sheet empty_sheet(const Grid& grid)
{
  Sheet sheet;
  sheet.occupied.assign(std::size_t(grid.rows) * grid.words, 0);
  sheet.free_from.assign(std::size_t(grid.rows) * free_levels * grid.words, 0);
  if(grid.rows > 0)
  {
    update_free_levels(sheet, grid, 0);
    for(int row = 1; row < grid.rows; ++row)
      std::copy(sheet.free_from.begin(), sheet.free_from.begin() + free_levels * grid.words,
                sheet.free_from.begin() + std::ptrdiff_t(row) * free_levels * grid.words);
  }
  sheet.longest_free.assign(std::size_t(grid.rows), grid.columns);
  sheet.free_cells = std::size_t(grid.rows) * std::size_t(grid.columns);
  return sheet;
}

// A sheet that takes no more pieces.
inline Sheet full_sheet(const Grid& grid)
{
  Sheet sheet;
  sheet.occupied.assign(std::size_t(grid.rows) * grid.words, ~Word(0));
  sheet.free_from.assign(std::size_t(grid.rows) * free_levels * grid.words, 0);
  sheet.longest_free.assign(std::size_t(grid.rows), 0);
  return sheet;
}

// Where the mask's cell (0, 0) goes, ranked by the row of the mask's top, then by column: "lowest"
// by the top rather than by the bottom lays long pieces flat (measured: up to one sheet in six
// fewer with strips, the same with blobs).
struct Position
{
  int x = 0, y = 0, top = 0;
  bool found = false;
};

// The best position of `mask` on `sheet` if it beats `best`.
inline bool find_position(const Sheet& sheet, const Grid& grid, const Rotated_mask& mask, Position& best)
{
  if(mask.number_of_cells > sheet.free_cells || mask.spans.empty())
    return false;
  int last_y = grid.rows - mask.height;
  if(best.found)
    last_y = (std::min)(last_y, best.top - mask.height);
  std::size_t last_collider = 0;
  std::vector<Word> candidates(std::size_t(grid.words));
  for(int y = 0; y <= last_y; ++y)
  {
    // A sheet row whose longest free run is shorter than the mask row over it rules out y, and
    // every y after it that puts a mask row as wide over that sheet row.
    int blocked_row = -1;
    for(const std::pair<int, int>& widest : mask.widest_spans)
      if(sheet.longest_free[std::size_t(y + widest.second)] < widest.first)
      {
        blocked_row = widest.second;
        break;
      }
    if(blocked_row >= 0)
    {
      const int sheet_row = y + blocked_row, free_run = sheet.longest_free[std::size_t(sheet_row)];
      int r = blocked_row - 1;
      while(r >= 0 && mask.widest_of_row[std::size_t(r)] > free_run)
        --r;
      y = sheet_row - r - 1; // the loop's ++y makes it the first y that puts row r there
      continue;
    }
    const bool tie = best.found && y + mask.height == best.top;
    const int last_x = tie ? (std::min)(best.x - 1, grid.columns - mask.width) : grid.columns - mask.width;
    if(last_x < 0)
      continue;
    // The positions where a few spans fit, 64 at a time...
    const int candidate_words = last_x / 64 + 1;
    for(int w = 0; w < candidate_words; ++w)
      candidates[std::size_t(w)] = ~Word(0);
    if(last_x % 64 != 63)
      candidates[std::size_t(candidate_words - 1)] = (Word(2) << (last_x % 64)) - 1;
    bool any = true;
    for(std::size_t f = 0; f < mask.filter_spans.size() && any; ++f)
    {
      const Cell_span& span = mask.filter_spans[f];
      any = false;
      for(int w = 0; w < candidate_words; ++w)
        if(candidates[std::size_t(w)])
        {
          candidates[std::size_t(w)] &= free_span_starts(sheet, grid, y + span.row, 64LL * w + span.first,
                                                         span.last - span.first + 1);
          any = any || candidates[std::size_t(w)] != 0;
        }
    }
    if(!any)
      continue;
    // ... then each of them against all the spans.
    for(int x = next_bit(candidates.data(), candidate_words, 0, true); x <= last_x;)
    {
      bool collided = false;
      // The span that collided last is the likeliest to collide again.
      for(std::size_t t = 0; t <= mask.spans.size(); ++t)
      {
        const std::size_t s = (t == 0) ? last_collider : t - 1;
        if(t != 0 && s == last_collider)
          continue;
        const Cell_span& span = mask.spans[s];
        const int hit = highest_set_bit(&sheet.occupied[std::size_t(y + span.row) * grid.words],
                                        x + span.first, x + span.last);
        if(hit >= 0)
        {
          // Every position up to this one covers `hit` with this span.
          x = hit - span.first + 1 > last_x ? last_x + 1
                                             : next_bit(candidates.data(), candidate_words, hit - span.first + 1, true);
          last_collider = s;
          collided = true;
          break;
        }
      }
      if(!collided)
      {
        best.x = x;
        best.y = y;
        best.top = y + mask.height;
        best.found = true;
        return true;
      }
    }
  }
  return false;
}

inline void occupy(Sheet& sheet, const Grid& grid, const Rotated_mask& mask, int x, int y)
{
  const int k = mask.dilation;
  const long long shift_x = (long long)(x) - k;
  const Word last_word_bits = grid.columns % 64 ? (Word(1) << (grid.columns % 64)) - 1 : ~Word(0);
  for(int g = 0; g < mask.height + 2 * k; ++g)
  {
    const int row_index = y - k + g;
    if(row_index < 0 || row_index >= grid.rows)
      continue;
    Word* row = &sheet.occupied[std::size_t(row_index) * grid.words];
    auto add = [&](long long w, Word bits) {
      if(w < 0 || w >= grid.words)
        return;
      if(w == grid.words - 1)
        bits &= last_word_bits;
      sheet.free_cells -= std::size_t(number_of_bits(bits & ~row[w]));
      row[w] |= bits;
    };
    for(int w = 0; w < mask.grown_words; ++w)
    {
      const Word bits = mask.grown[std::size_t(g) * mask.grown_words + w];
      if(!bits)
        continue;
      const long long start = shift_x + 64LL * w; // the grid column of bit 0 of this word
      const long long word = start >= 0 ? start / 64 : -((-start + 63) / 64);
      const int offset = int(start - 64 * word);
      add(word, bits << offset);
      if(offset != 0)
        add(word + 1, bits >> (64 - offset));
    }
    sheet.longest_free[std::size_t(row_index)] = longest_free_run(row, grid.columns);
    update_free_levels(sheet, grid, row_index);
  }
}

inline double polygon_area(const Polyline_2d& polygon)
{
  double twice = 0;
  for(std::size_t i = 0, n = polygon.size(); i < n; ++i)
  {
    const Point_2d& a = polygon[i];
    const Point_2d& b = polygon[(i + 1) % n];
    twice += a[0] * b[1] - a[1] * b[0];
  }
  return std::abs(twice) / 2;
}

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

// Raster waste per piece is about a cell on each side plus the spacing rounded up to cells, so it
// matters in proportion to cell / (shorter side). Measured: 1024 cells along the sheet are within
// 1 % of 2048 when the pieces' median shorter side is about 100 cells, at a third of the time;
// with a median of about 25 cells, 2048 gains 3 %. Finer than 2048 costs seconds.
inline std::size_t automatic_resolution(std::vector<double> shorter_sides, double sheet_longer_side)
{
  const std::size_t coarse = 1024, fine = 2048;
  if(shorter_sides.empty())
    return coarse;
  std::nth_element(shorter_sides.begin(), shorter_sides.begin() + shorter_sides.size() / 2, shorter_sides.end());
  const double median = shorter_sides[shorter_sides.size() / 2];
  return median < 64 * sheet_longer_side / coarse ? fine : coarse;
}

} // namespace sheet_nesting_detail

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

// Places each polygon on a sheet [0,width] x [0,height] so that any two placed polygons on the same
// sheet are at least `spacing` apart (spacing >= 0) and each lies inside its sheet. Deterministic
// (no dependence on threads, no randomness).
inline Nesting_result nest_on_sheets(const std::vector<Polyline_2d>& polygons, double width, double height,
                                     double spacing, const Nesting_parameters& parameters)
{
  namespace d = sheet_nesting_detail;
  Nesting_result result;
  const std::size_t n = polygons.size();
  result.too_large_piece = n;
  if(!(std::isfinite(width) && std::isfinite(height) && std::isfinite(spacing)) || !(width > 0) ||
     !(height > 0) || !(spacing >= 0))
    return result;
  double largest_coordinate = 0;
  for(std::size_t i = 0; i < n; ++i)
    for(const Point_2d& p : polygons[i])
    {
      if(!std::isfinite(p[0]) || !std::isfinite(p[1]))
      {
        result.too_large_piece = i;
        return result;
      }
      largest_coordinate = (std::max)(largest_coordinate, (std::max)(std::abs(p[0]), std::abs(p[1])));
    }
  std::vector<double> rectangle_rotation(n, 0), longer(n, 0), shorter(n, 0), shorter_sides;
  for(std::size_t i = 0; i < n; ++i)
    if(!polygons[i].empty())
    {
      d::min_area_rectangle(polygons[i], rectangle_rotation[i], longer[i], shorter[i]);
      shorter_sides.push_back(shorter[i]);
    }

  d::Grid grid;
  const double sheet_longer_side = (std::max)(width, height);
  const std::size_t resolution = parameters.cells_along_longer_side > 0
                                   ? parameters.cells_along_longer_side
                                   : d::automatic_resolution(shorter_sides, sheet_longer_side);
  const double cells = double((std::min)(resolution, std::size_t(1) << 14)); // a sheet stays under 32 MB
  grid.cell = sheet_longer_side / cells;
  grid.columns = int((std::min)(cells, std::floor(width / grid.cell)));
  grid.rows = int((std::min)(cells, std::floor(height / grid.cell)));
  grid.words = (grid.columns + 63) / 64;
  // More than the grid's size means "alone on its sheet" already.
  const double dilation = (std::min)(std::ceil(spacing / grid.cell), cells + 1);
  grid.dilation = int(dilation);
  if(grid.dilation * grid.cell < spacing && grid.dilation <= cells)
    ++grid.dilation;
  // Far above the rounding of coordinates up to the input's and the sheet's: a few units in the
  // last place. One cell, as first planned, was measured to cost 2 to 9 % of utilisation for
  // nothing: the exact checks pass with this guard.
  const double guard = 1e-9 * (sheet_longer_side + largest_coordinate);

  // The masks of the rotations that fit an empty grid. A piece with none may still fit the sheet
  // exactly (not once rounded out to cells): it gets a sheet to itself, if place() puts it inside.
  std::vector<std::vector<d::Rotated_mask> > masks(n);
  std::vector<char> alone(n, 0);
  std::vector<double> alone_rotation(n, 0);
  std::vector<Point_2d> alone_translation(n, Point_2d{ { 0, 0 } });
  for(std::size_t i = 0; i < n; ++i)
  {
    if(polygons[i].empty())
      continue;
    const std::vector<double> rotations = d::candidate_rotations(rectangle_rotation[i]);
    for(double rotation : rotations)
    {
      d::Rotated_mask mask;
      if(grid.rows > 0 && grid.columns > 0 && d::make_mask(polygons[i], rotation, grid, guard, mask))
        masks[i].push_back(std::move(mask));
    }
    for(std::size_t r = 0; r < rotations.size() && masks[i].empty() && !alone[i]; ++r)
    {
      double min_x, min_y, max_x, max_y;
      d::rotated_box(polygons[i], rotations[r], min_x, min_y, max_x, max_y);
      const Point_2d translation = { { -min_x, -min_y } };
      bool inside = true;
      for(const Point_2d& p : place(polygons[i], rotations[r], translation))
        inside = inside && p[0] >= 0 && p[0] <= width && p[1] >= 0 && p[1] <= height;
      if(inside)
      {
        alone[i] = 1;
        alone_rotation[i] = rotations[r];
        alone_translation[i] = translation;
      }
    }
    if(masks[i].empty() && !alone[i])
    {
      result.too_large_piece = i;
      result.too_large_width = longer[i];
      result.too_large_height = shorter[i];
      return result;
    }
  }

  // Largest first: the small pieces then fill the gaps that the large ones leave.
  std::vector<double> area(n);
  for(std::size_t i = 0; i < n; ++i)
    area[i] = d::polygon_area(polygons[i]);
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), std::size_t(0));
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return area[a] > area[b]; });

  result.sheet.assign(n, 0);
  result.rotation.assign(n, 0);
  result.translation.assign(n, Point_2d{ { 0, 0 } });
  std::vector<d::Sheet> sheets;
  for(std::size_t i : order)
  {
    if(polygons[i].empty())
      continue;
    if(alone[i])
    {
      result.sheet[i] = sheets.size();
      result.rotation[i] = alone_rotation[i];
      result.translation[i] = alone_translation[i];
      sheets.push_back(d::full_sheet(grid));
      continue;
    }
    for(std::size_t s = 0;; ++s)
    {
      const bool new_sheet = s == sheets.size();
      if(new_sheet)
        sheets.push_back(d::empty_sheet(grid));
      d::Position best;
      std::size_t best_mask = 0;
      for(std::size_t m = 0; m < masks[i].size(); ++m)
        if(d::find_position(sheets[s], grid, masks[i][m], best))
          best_mask = m;
      if(!best.found && !new_sheet)
        continue;
      if(!best.found) // cannot happen: an empty grid takes every mask; never loop anyway
        best.found = true;
      const d::Rotated_mask& mask = masks[i][best_mask];
      d::occupy(sheets[s], grid, mask, best.x, best.y);
      result.sheet[i] = s;
      result.rotation[i] = mask.rotation;
      result.translation[i] = { { best.x * grid.cell - mask.origin_x, best.y * grid.cell - mask.origin_y } };
      break;
    }
  }
  result.number_of_sheets = (std::max)(sheets.size(), std::size_t(n > 0 ? 1 : 0));
  result.too_large_piece = 0;
  result.ok = true;
  return result;
}

inline Nesting_result nest_on_sheets(const std::vector<Polyline_2d>& polygons, double width, double height,
                                     double spacing)
{
  return nest_on_sheets(polygons, width, height, spacing, Nesting_parameters());
}

} // namespace Cut_pattern
} // namespace internal
} // namespace Polygon_mesh_processing
} // namespace CGAL

#endif // CGAL_POLYGON_MESH_PROCESSING_INTERNAL_CUT_PATTERN_SHEET_NESTING_H
