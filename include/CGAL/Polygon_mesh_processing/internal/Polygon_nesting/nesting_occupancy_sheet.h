// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// A sheet of the nesting as an occupancy grid of square cells, and the search on it: the position
// with the lowest top, then leftmost, where a raster mask (nesting_raster_mask.h) meets no
// occupied cell, and the marking of a placed mask, dilated by the spacing
// (nesting_mask_dilation.h), as occupied.
//
// Why these structures (speed; the search is where the nesting spends its time): the sheet is rows
// of 64-bit words. For each row of positions, a sheet row whose longest free run is narrower than
// the mask row over it rules the row out (and the next rows that put as wide a mask row over it);
// runs of free cells kept as bits (cells x .. x + 2^l - 1 free) test a few spans at 64 positions
// per word operation; the positions left are checked span by span, each a "highest occupied cell
// in [a, b]" query whose answer tells how far right the piece must jump. Free vertical runs per
// sheet column rule out columns the same way.

#ifndef CGAL_POLYGON_MESH_PROCESSING_INTERNAL_POLYGON_NESTING_NESTING_OCCUPANCY_SHEET_H
#define CGAL_POLYGON_MESH_PROCESSING_INTERNAL_POLYGON_NESTING_NESTING_OCCUPANCY_SHEET_H

#include <CGAL/Polygon_mesh_processing/internal/Polygon_nesting/nesting_bit_rows.h>
#include <CGAL/Polygon_mesh_processing/internal/Polygon_nesting/nesting_mask_dilation.h>
#include <CGAL/Polygon_mesh_processing/internal/Polygon_nesting/nesting_raster_mask.h>

#include <algorithm>
#include <cstddef>
#include <utility>
#include <vector>

namespace CGAL {
namespace Polygon_mesh_processing {
namespace internal {
namespace Polygon_nesting {
namespace raster {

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

// The positions allowed by a few columns, as bits x: a column of the mask needs a free run at
// least as long in the sheet column under it.
inline std::vector<Word> allowed_columns(const Sheet& sheet, const Grid& grid, const Rotated_mask& mask)
{
  const int last_column = grid.columns - mask.width;
  std::vector<Word> allowed(std::size_t(grid.words), 0);
  set_bits(allowed.data(), 0, last_column);
  for(const std::pair<int, int>& column : mask.filter_columns)
    for(int x = 0; x <= last_column; ++x)
      if(sheet.longest_free_column[std::size_t(x + column.second)] < column.first)
        allowed[std::size_t(x >> 6)] &= ~(Word(1) << (x & 63));
  return allowed;
}

// A sheet row whose longest free run is shorter than the mask row over it rules out y, and every
// y after it that puts a mask row as wide over that sheet row: true when y is ruled out, with the
// next y worth trying.
inline bool ruled_out_by_a_row(const Sheet& sheet, const Rotated_mask& mask, int y, int& next_y)
{
  int blocked_row = -1;
  for(const std::pair<int, int>& widest : mask.widest_spans)
    if(sheet.longest_free[std::size_t(y + widest.second)] < widest.first)
    {
      blocked_row = widest.second;
      break;
    }
  if(blocked_row < 0)
    return false;
  const int sheet_row = y + blocked_row, free_run = sheet.longest_free[std::size_t(sheet_row)];
  int r = blocked_row - 1;
  while(r >= 0 && mask.widest_of_row[std::size_t(r)] > free_run)
    --r;
  next_y = sheet_row - r; // the first y that puts row r there
  return true;
}

// The positions x <= last_x of row y where a few spans fit, 64 at a time: `allowed` ANDed with the
// starts of the filter spans, in the first `candidate_words` words of `candidates`; false when
// none is left.
inline bool filter_candidates(const Sheet& sheet, const Grid& grid, const Rotated_mask& mask, int y, int last_x,
                              int candidate_words, const std::vector<Word>& allowed, std::vector<Word>& candidates,
                              std::size_t& last_filter)
{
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
  return any;
}

// The first of the candidates x <= last_x of row y where every span of the mask is free, or -1.
inline int first_free_candidate(const Sheet& sheet, const Grid& grid, const Rotated_mask& mask, int y, int last_x,
                                const std::vector<Word>& candidates, int candidate_words, std::size_t& last_collider)
{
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
      return x;
  }
  return -1;
}

// The best position of `mask` on `sheet` if it beats `best`.
inline bool find_position(const Sheet& sheet, const Grid& grid, const Rotated_mask& mask, Position& best)
{
  if(mask.number_of_cells > sheet.free_cells || mask.spans.empty())
    return false;
  int last_y = grid.rows - mask.height;
  if(best.found)
    last_y = (std::min)(last_y, best.top - mask.height);
  const std::vector<Word> allowed = allowed_columns(sheet, grid, mask);
  if(std::all_of(allowed.begin(), allowed.end(), [](Word w) { return w == 0; }))
    return false;
  std::size_t last_collider = 0, last_filter = 0;
  std::vector<Word> candidates(std::size_t(grid.words));
  for(int y = 0; y <= last_y; ++y)
  {
    int next_y = 0;
    if(ruled_out_by_a_row(sheet, mask, y, next_y))
    {
      y = next_y - 1; // for the loop's ++y
      continue;
    }
    const bool tie = best.found && y + mask.height == best.top;
    const int last_x = tie ? (std::min)(best.x - 1, grid.columns - mask.width) : grid.columns - mask.width;
    if(last_x < 0)
      continue;
    // The positions where a few spans fit, 64 at a time, then each of them against all the spans.
    const int candidate_words = last_x / 64 + 1;
    if(!filter_candidates(sheet, grid, mask, y, last_x, candidate_words, allowed, candidates, last_filter))
      continue;
    const int x = first_free_candidate(sheet, grid, mask, y, last_x, candidates, candidate_words, last_collider);
    if(x >= 0)
    {
      best.x = x;
      best.y = y;
      best.top = y + mask.height;
      best.found = true;
      return true;
    }
  }
  return false;
}

// Marks the mask placed at (x, y), dilated by the spacing, as occupied.
inline void occupy(Sheet& sheet, const Grid& grid, const Rotated_mask& mask, int x, int y)
{
  const int k = grid.dilation;
  int grown_words = mask.dilated_words;
  std::vector<Word> made;
  if(mask.dilated.empty())
    made = dilated(mask, k, grown_words);
  const std::vector<Word>& grown = mask.dilated.empty() ? made : mask.dilated;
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

} // namespace raster
} // namespace Polygon_nesting
} // namespace internal
} // namespace Polygon_mesh_processing
} // namespace CGAL

#endif // CGAL_POLYGON_MESH_PROCESSING_INTERNAL_POLYGON_NESTING_NESTING_OCCUPANCY_SHEET_H
