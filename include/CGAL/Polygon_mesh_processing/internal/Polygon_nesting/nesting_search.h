// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The local search over the order in which bottom-left fill places the pieces (the
// "2-exchange" neighbourhood of Gomes and Oliveira, 2002): from the best of a few greedy orders,
// swap two pieces, or move one earlier, place them all again, and keep the new order when its
// layout is no worse (bottom_left_fill.h compares layouts). Accepting equal layouts lets the
// search drift over the plateaus that a raster cost has.
//
// Why an order search, not a search over positions: bottom-left fill is a good decoder (every
// order gives a legal, compact layout, holes and gaps filled), and the order is where greedy
// placement goes wrong (a large piece left for last). The pieces' orientation is chosen by the
// decoder among the allowed ones; the search changes it indirectly through the order.
//
// Deterministic: the budget is a number of evaluated layouts, not a time, and the moves come from
// a fixed-seed SplitMix64 generator whose output the C++ standard does not leave to the library
// (unlike std::uniform_int_distribution). One thread.

#ifndef CGAL_POLYGON_MESH_PROCESSING_INTERNAL_POLYGON_NESTING_NESTING_SEARCH_H
#define CGAL_POLYGON_MESH_PROCESSING_INTERNAL_POLYGON_NESTING_NESTING_SEARCH_H

#include <CGAL/Polygon_mesh_processing/internal/Polygon_nesting/bottom_left_fill.h>
#include <CGAL/Polygon_mesh_processing/internal/Polygon_nesting/nesting_piece.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <numeric>
#include <vector>

namespace CGAL {
namespace Polygon_mesh_processing {
namespace internal {
namespace Polygon_nesting {

class Split_mix_64
{
public:
  explicit Split_mix_64(std::uint64_t seed) : state_(seed) {}
  std::uint64_t next()
  {
    std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  // In [0, n), n > 0 (the modulo bias is far below what matters here, and deterministic).
  std::size_t below(std::size_t n) { return std::size_t(next() % std::uint64_t(n)); }

private:
  std::uint64_t state_;
};

// The greedy orders the search starts from: by decreasing area, and by decreasing longest side of
// the box in the first rotation (long pieces laid first along the sheet); ties by index.
inline std::vector<std::vector<std::size_t> > greedy_orders(const std::vector<Piece>& pieces)
{
  const std::size_t n = pieces.size();
  std::vector<double> area(n), length(n);
  for(std::size_t i = 0; i < n; ++i)
  {
    area[i] = piece_area(pieces[i]);
    double min_x, min_y, max_x, max_y;
    rotated_box(pieces[i].rings.front(), pieces[i].rotations.front(), min_x, min_y, max_x, max_y);
    length[i] = (std::max)(max_x - min_x, max_y - min_y);
  }
  std::vector<std::vector<std::size_t> > orders;
  for(const std::vector<double>* key : { &area, &length })
  {
    std::vector<std::size_t> order(n);
    std::iota(order.begin(), order.end(), std::size_t(0));
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return (*key)[a] > (*key)[b]; });
    orders.push_back(order);
  }
  return orders;
}

// A neighbour of `order`: two pieces swapped, or one moved earlier. Swaps of pieces close in the
// order are likelier (they change the layout less, so more of them are kept).
inline std::vector<std::size_t> neighbour(const std::vector<std::size_t>& order, Split_mix_64& random)
{
  std::vector<std::size_t> next = order;
  const std::size_t n = order.size();
  const std::size_t a = random.below(n);
  const std::size_t reach = random.below(4) == 0 ? n : (std::max)(std::size_t(2), n / 8);
  std::size_t b = (a + 1 + random.below(reach)) % n;
  if(a == b)
    b = (a + 1) % n;
  if(random.below(3) == 0)
  {
    // Move the later of the two just before the earlier one.
    const std::size_t from = (std::max)(a, b), to = (std::min)(a, b);
    std::rotate(next.begin() + std::ptrdiff_t(to), next.begin() + std::ptrdiff_t(from),
                next.begin() + std::ptrdiff_t(from + 1));
  }
  else
    std::swap(next[a], next[b]);
  return next;
}

// The best layout found in `evaluations` placements (at least the greedy orders').
inline raster::Layout search_order(const raster::Bottom_left_fill& fill, const std::vector<Piece>& pieces,
                                   std::size_t evaluations, std::uint64_t seed = 20260101)
{
  raster::Layout best;
  std::vector<std::size_t> best_order;
  std::size_t done = 0;
  for(const std::vector<std::size_t>& order : greedy_orders(pieces))
  {
    raster::Layout layout = fill.place_in_order(order);
    ++done;
    if(best_order.empty() || raster::better(layout, best))
    {
      best = std::move(layout);
      best_order = order;
    }
  }
  Split_mix_64 random(seed);
  for(; done < evaluations && pieces.size() > 1; ++done)
  {
    std::vector<std::size_t> order = neighbour(best_order, random);
    raster::Layout layout = fill.place_in_order(order);
    if(!raster::better(best, layout))
    {
      best = std::move(layout);
      best_order = std::move(order);
    }
  }
  return best;
}

} // namespace Polygon_nesting
} // namespace internal
} // namespace Polygon_mesh_processing
} // namespace CGAL

#endif // CGAL_POLYGON_MESH_PROCESSING_INTERNAL_POLYGON_NESTING_NESTING_SEARCH_H
