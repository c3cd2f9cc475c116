// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Rows of cells as rows of 64-bit words, bit x of word w being cell 64 w + x: setting a range of
// cells, finding the highest set cell in a range or the next set (or clear) one, reading the 64
// cells from any position, and the longest run of clear cells. The nesting's masks and sheets are
// such rows: a word operation then tests 64 cells, or 64 positions, at once (see sheet_nesting.h).
// The scans of one word (lowest and highest set bit, number of set bits) are the package's shared
// ones, in Developable_common/bit_operations.h.

#ifndef CGAL_POLYGON_MESH_PROCESSING_INTERNAL_POLYGON_NESTING_NESTING_BIT_ROWS_H
#define CGAL_POLYGON_MESH_PROCESSING_INTERNAL_POLYGON_NESTING_NESTING_BIT_ROWS_H

#include <CGAL/Polygon_mesh_processing/internal/Developable_common/bit_operations.h>

#include <algorithm>

namespace CGAL {
namespace Polygon_mesh_processing {
namespace internal {
namespace Polygon_nesting {
namespace raster {

using Developable_common::Word;
using Developable_common::highest_bit;
using Developable_common::lowest_bit;
using Developable_common::number_of_bits;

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

// The longest run of clear bits among the first `columns` bits of a row.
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

} // namespace raster
} // namespace Polygon_nesting
} // namespace internal
} // namespace Polygon_mesh_processing
} // namespace CGAL

#endif // CGAL_POLYGON_MESH_PROCESSING_INTERNAL_POLYGON_NESTING_NESTING_BIT_ROWS_H
