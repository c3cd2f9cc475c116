// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Nests the flat pieces of a cut pattern on rectangular sheets without overlap: a raster
// bottom-left placement. Each sheet is an occupancy grid of square cells; each piece, in four
// rotations, is a conservative raster mask of the cells it may touch; the pieces go largest first,
// each to the first sheet where one of its masks fits, at the position whose top is lowest, then
// leftmost; a piece that fits no open sheet opens a new one.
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
//   widened by a guard (1e-9 of the coordinates' magnitude) far above the rounding of the rotated
//   and translated coordinates, so the polygon that place() returns stays inside its cells.
// - Spacing: the sheet stores each placed mask dilated by k = ceil(spacing / cell) cells; a new
//   mask must not meet it. Cells k apart in x or y are at least k cells apart, so the pieces are
//   at least `spacing` apart, losing less than a cell to the rounding up. The sheet border needs
//   no spacing: a piece only has to lie inside its sheet.
// - Rotations: the orientation of the minimum-area enclosing rectangle and its quarter turns. The
//   flattening leaves pieces in arbitrary orientations; the min-area rectangle is where their box
//   is tightest, and long pieces then lie along the axes.
// - Speed: masks and sheets are rows of 64-bit words. For each row of positions, a sheet row whose
//   longest free run is narrower than the mask row over it rules the row out (and the next rows
//   that put as wide a mask row over it); runs of free cells kept as bits (cells x .. x + 2^l - 1
//   free) test a few spans at 64 positions per word operation; the positions left are checked span
//   by span, each a "highest occupied cell in [a, b]" query whose answer tells how far right the
//   piece must jump. Free vertical runs per sheet column rule out columns the same way.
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
#include <utility>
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

// The resolution N of the occupancy grids: N cells along the longer side of the sheet, or N / 2
// along the shorter side when that is finer (a sheet more than twice as long as wide, as a roll),
// but at most 4 N along the longer side; N <= 4096. 0 chooses N from the pieces (see
// automatic_resolution()).
struct Nesting_parameters
{
  std::size_t resolution = 0;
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
  std::vector<std::pair<int, int> > filter_columns; // (length, column) of a few columns' longest runs
  std::size_t number_of_cells = 0;
};

struct Grid
{
  double cell = 0;
  int columns = 0, rows = 0;
  int words = 0;    // per row
  int dilation = 0; // ceil(spacing / cell), at most the grid's size (which already fills a sheet)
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

  // The runs of marked cells, in rows and in columns.
  mask.spans.clear();
  mask.number_of_cells = 0;
  std::vector<int>& widest_of_row = mask.widest_of_row;
  widest_of_row.assign(std::size_t(height), 0);
  std::vector<Cell_span> longest_of_row;
  std::vector<int> column_run(std::size_t(width), 0), tallest_of_column(std::size_t(width), 0);
  for(int j = 0; j < height; ++j)
  {
    const Word* row = &core[std::size_t(j) * words];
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
  // Widest first; among rows as wide (a rectangle's), spread over the mask (in bit-reversed
  // order), so that the row check below finds a blocked row early.
  mask.widest_spans.clear();
  for(int j = 0; j < height; ++j)
    if(widest_of_row[std::size_t(j)] > 0)
      mask.widest_spans.emplace_back(widest_of_row[std::size_t(j)], j);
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
  // The filters: a few rows and columns spread over the mask, the longest (most selective) first.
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
    const int x = int(i * std::size_t(width - 1) / (filter_size - 1));
    if(tallest_of_column[std::size_t(x)] > 0 && (mask.filter_columns.empty() || mask.filter_columns.back().second != x))
      mask.filter_columns.emplace_back(tallest_of_column[std::size_t(x)], x);
  }
  std::stable_sort(mask.filter_columns.begin(), mask.filter_columns.end(),
                   [](const std::pair<int, int>& s, const std::pair<int, int>& t) { return s.first > t.first; });
  return true;
}

// The mask dilated by k cells (the spacing), in rows of `words` words for cells -k .. width + k - 1
// and rows -k .. height + k - 1: each span widened by k cells on both sides, then each row ORed
// over the 2k + 1 rows up to it, by doubling windows (`window[g]` holds the OR of rows
// g - size + 1 .. g, and two overlapping windows make any length).
inline std::vector<Word> dilated(const Rotated_mask& mask, int k, int& words)
{
  const int grown_width = mask.width + 2 * k, grown_height = mask.height + 2 * k;
  const std::size_t gw = std::size_t((grown_width + 63) / 64);
  words = int(gw);
  std::vector<Word> window(std::size_t(grown_height) * gw, 0);
  for(const Cell_span& s : mask.spans)
    set_bits(&window[std::size_t(s.row) * gw], s.first, s.last + 2 * k);
  const int length = 2 * k + 1;
  int size = 1;
  for(; 2 * size <= length; size *= 2)
    for(int g = grown_height - 1; g >= size; --g)
      for(std::size_t w = 0; w < gw; ++w)
        window[std::size_t(g) * gw + w] |= window[std::size_t(g - size) * gw + w];
  std::vector<Word> grown = window;
  const int rest = length - size;
  if(rest > 0)
    for(int g = rest; g < grown_height; ++g)
      for(std::size_t w = 0; w < gw; ++w)
        grown[std::size_t(g) * gw + w] |= window[std::size_t(g - rest) * gw + w];
  return grown;
}

// Runs of free cells as bits, to test 64 positions of a span at once: in level l (0..6) of a
// row, bit x is set when the cells x .. x + 2^l - 1 are all free.
const int free_levels = 7;

struct Sheet
{
  std::vector<Word> occupied;    // rows of grid.words words: the dilated masks of the placed pieces
  std::vector<Word> free_from;   // per row, its free_levels levels of grid.words words
  std::vector<int> longest_free; // per row, the longest run of free cells
  std::vector<Word> occupied_columns; // `occupied` transposed: columns of column_words(grid) words
  std::vector<int> longest_free_column; // per column, the longest run of free cells
  std::size_t free_cells = 0;
};

inline int column_words(const Grid& grid) { return (grid.rows + 63) / 64; }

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
  sheet.occupied_columns.assign(std::size_t(grid.columns) * column_words(grid), 0);
  sheet.longest_free_column.assign(std::size_t(grid.columns), grid.rows);
  sheet.free_cells = std::size_t(grid.rows) * std::size_t(grid.columns);
  return sheet;
}

// A sheet that takes no more pieces: no free cell, so find_position() stops at once.
inline Sheet full_sheet() { return Sheet(); }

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
  // The positions allowed by a few columns: a column of the mask needs a free run at least as long
  // in the sheet column under it.
  const int last_column = grid.columns - mask.width;
  std::vector<Word> allowed(std::size_t(grid.words), 0);
  set_bits(allowed.data(), 0, last_column);
  for(const std::pair<int, int>& column : mask.filter_columns)
    for(int x = 0; x <= last_column; ++x)
      if(sheet.longest_free_column[std::size_t(x + column.second)] < column.first)
        allowed[std::size_t(x >> 6)] &= ~(Word(1) << (x & 63));
  if(std::all_of(allowed.begin(), allowed.end(), [](Word w) { return w == 0; }))
    return false;
  std::size_t last_collider = 0, last_filter = 0;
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
      candidates[std::size_t(w)] = allowed[std::size_t(w)];
    if(last_x % 64 != 63)
      candidates[std::size_t(candidate_words - 1)] &= (Word(2) << (last_x % 64)) - 1;
    bool any = true;
    const std::size_t first_filter = last_filter;
    for(std::size_t t = 0; t <= mask.filter_spans.size() && any; ++t)
    {
      // The span that emptied the last row's candidates is the likeliest to empty these.
      const std::size_t f = (t == 0) ? first_filter : t - 1;
      if(t != 0 && f == first_filter)
        continue;
      const Cell_span& span = mask.filter_spans[f];
      last_filter = f;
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

// Marks the mask placed at (x, y), dilated by the spacing, as occupied.
inline void occupy(Sheet& sheet, const Grid& grid, const Rotated_mask& mask, int x, int y)
{
  const int k = grid.dilation;
  int grown_words = 0;
  const std::vector<Word> grown = dilated(mask, k, grown_words);
  const long long shift_x = (long long)(x) - k;
  const Word last_word_bits = grid.columns % 64 ? (Word(1) << (grid.columns % 64)) - 1 : ~Word(0);
  const std::size_t words_per_column = std::size_t(column_words(grid));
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
      Word added = bits & ~row[w];
      sheet.free_cells -= std::size_t(number_of_bits(added));
      row[w] |= bits;
      for(; added; added &= added - 1)
      {
        const std::size_t column = std::size_t(64 * w + lowest_bit(added));
        sheet.occupied_columns[column * words_per_column + std::size_t(row_index >> 6)] |= Word(1) << (row_index & 63);
      }
    };
    for(int w = 0; w < grown_words; ++w)
    {
      const Word bits = grown[std::size_t(g) * grown_words + w];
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
  for(int column = (std::max)(0, x - k); column < (std::min)(grid.columns, x + mask.width + k); ++column)
    sheet.longest_free_column[std::size_t(column)] =
      longest_free_run(&sheet.occupied_columns[std::size_t(column) * words_per_column], grid.rows);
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
// matters in proportion to cell / (shorter side). Measured (the check program of the nesting):
// 1024 cells along the sheet are within 0.5 % of 2048 when the pieces' median shorter side is
// about 100 cells, at a third of the time; with about 25 cells, 2048 gains 3 %. The time grows
// with the pieces times the sheets they are tried on: 2048 only up to 1000 pieces (2000 small
// pieces took 2 s at 1024 and 5 s at 2048).
inline double cell_size(double width, double height, std::size_t resolution)
{
  const double longer = (std::max)(width, height), shorter = (std::min)(width, height), n = double(resolution);
  return (std::max)(longer / (4 * n), (std::min)(longer / n, shorter / (n / 2)));
}

inline std::size_t automatic_resolution(std::vector<double> shorter_sides, double width, double height)
{
  const std::size_t coarse = 1024, fine = 2048, most_pieces_for_fine = 1000;
  if(shorter_sides.empty() || shorter_sides.size() > most_pieces_for_fine)
    return coarse;
  std::nth_element(shorter_sides.begin(), shorter_sides.begin() + shorter_sides.size() / 2, shorter_sides.end());
  const double median = shorter_sides[shorter_sides.size() / 2];
  return median < 64 * cell_size(width, height, coarse) ? fine : coarse;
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
  const std::size_t max_resolution = 4096; // a sheet's grid then stays under about 20 MB
  const double sheet_longer_side = (std::max)(width, height);
  const std::size_t resolution = parameters.resolution > 0 ? (std::min)(parameters.resolution, max_resolution)
                                                           : d::automatic_resolution(shorter_sides, width, height);
  grid.cell = d::cell_size(width, height, resolution);
  const double cells = 4 * double(resolution); // at most, along the longer side
  grid.columns = int((std::min)(cells, std::floor(width / grid.cell)));
  grid.rows = int((std::min)(cells, std::floor(height / grid.cell)));
  grid.words = (grid.columns + 63) / 64;
  // A dilation by the grid's size already covers the whole grid: a piece then has a sheet alone.
  grid.dilation = int((std::min)(std::ceil(spacing / grid.cell), double((std::max)(grid.columns, grid.rows))));
  if(grid.dilation * grid.cell < spacing && grid.dilation < (std::max)(grid.columns, grid.rows))
    ++grid.dilation;
  // Far above the rounding of coordinates up to the input's and the sheet's (a few units in the
  // last place). A guard of one cell was measured to cost 2 to 7 points of utilisation, and a sheet
  // more for the strips, for nothing: the exact checks pass with this one.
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
    area[i] = std::abs(signed_area(polygons[i]));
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
      sheets.push_back(d::full_sheet());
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
      // (An empty sheet takes every mask; were it not found there, (0, 0) would still be free.)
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
