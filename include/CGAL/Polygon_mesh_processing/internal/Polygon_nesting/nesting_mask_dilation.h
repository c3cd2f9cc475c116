// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The spacing between nested pieces, as a dilation of their raster masks: the sheet stores each
// placed mask dilated by k = ceil(spacing / cell) cells, and a new mask must not meet it. Cells k
// apart in x or y are at least k cells apart, so the pieces are at least `spacing` apart, losing
// less than a cell to the rounding up. The sheet border needs no spacing: a piece only has to lie
// inside its sheet. Dilating the placed mask once, rather than every candidate mask at each try,
// leaves the search of positions as it is without spacing.

#ifndef CGAL_POLYGON_MESH_PROCESSING_INTERNAL_POLYGON_NESTING_NESTING_MASK_DILATION_H
#define CGAL_POLYGON_MESH_PROCESSING_INTERNAL_POLYGON_NESTING_NESTING_MASK_DILATION_H

#include <CGAL/Polygon_mesh_processing/internal/Polygon_nesting/nesting_bit_rows.h>
#include <CGAL/Polygon_mesh_processing/internal/Polygon_nesting/nesting_raster_mask.h>

#include <cstddef>
#include <vector>

namespace CGAL {
namespace Polygon_mesh_processing {
namespace internal {
namespace Polygon_nesting {
namespace raster {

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

} // namespace raster
} // namespace Polygon_nesting
} // namespace internal
} // namespace Polygon_mesh_processing
} // namespace CGAL

#endif // CGAL_POLYGON_MESH_PROCESSING_INTERNAL_POLYGON_NESTING_NESTING_MASK_DILATION_H
