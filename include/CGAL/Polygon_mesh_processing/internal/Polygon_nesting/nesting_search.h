// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The local search over the order in which bottom-left fill places the pieces (the
// "2-exchange" neighbourhood of Gomes and Oliveira, 2002, with rotation changes): from the best of
// a few greedy orders, swap two pieces, move one earlier, or force one's rotation, place them
// again, and keep the change when the layout is no worse. Accepting equal layouts lets the search
// drift over the plateaus that a raster cost has.
//
// Why an order search, not a search over positions: bottom-left fill is a good decoder (every
// order gives a legal, compact layout, holes and gaps filled), and the order is where greedy
// placement goes wrong (a large piece left for last). The decoder chooses each piece's rotation
// greedily unless the search forces one.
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

// What the search changes: the order of the pieces, and for some of them the rotation (a mask
// index) that bottom-left fill must use (`any` lets it choose the best).
struct Genome
{
  static constexpr std::size_t any = std::size_t(-1);
  std::vector<std::size_t> order;
  std::vector<std::size_t> forced;
};

// A neighbour: two pieces swapped, or one moved earlier, or a piece's rotation forced (or freed).
// Swaps of pieces close in the order are likelier (they change the layout less). Placing a
// neighbour again only from its first change, from saved states of the fill, was measured slower:
// a strip's state is megabytes, and copying it costs more than the placements it saves.
inline Genome neighbour(const Genome& genome, const raster::Bottom_left_fill& fill, Split_mix_64& random)
{
  Genome next = genome;
  const std::size_t n = genome.order.size();
  const std::size_t move = random.below(8);
  if(move == 0)
  {
    const std::size_t piece = next.order[random.below(n)];
    const std::size_t masks = fill.masks(piece).masks.size();
    const std::size_t choice = random.below(masks + 1);
    next.forced[piece] = choice == masks ? Genome::any : choice;
    return next;
  }
  const std::size_t a = random.below(n);
  const std::size_t reach = random.below(4) == 0 ? n : (std::max)(std::size_t(2), n / 8);
  std::size_t b = (a + 1 + random.below(reach)) % n;
  if(a == b)
    b = (a + 1) % n;
  if(move <= 2)
  {
    // Move the later of the two just before the earlier one.
    const std::size_t from = (std::max)(a, b), to = (std::min)(a, b);
    std::rotate(next.order.begin() + std::ptrdiff_t(to), next.order.begin() + std::ptrdiff_t(from),
                next.order.begin() + std::ptrdiff_t(from + 1));
  }
  else
    std::swap(next.order[a], next.order[b]);
  return next;
}

// Improves `best`, the layout of `genome`, in `evaluations` placements; `genome` becomes the
// best one's. The search keeps a neighbour when its layout is no worse than the current one (the
// cost as one number, raster::scalar_cost()), and restarts from the best when it is stuck
// (iterated local search). Late acceptance hill climbing (Burke and Bykov, 2017: keep a neighbour
// no worse than the layout of h steps before) was measured on the ESICUP instances with h = 20 to
// 1000: 0.5 to 2 points of density less than this plain acceptance.
inline void improve(const raster::Bottom_left_fill& fill, std::size_t evaluations, std::uint64_t seed, Genome& genome,
                    raster::Layout& best)
{
  const std::size_t n = genome.order.size();
  Genome current = genome;
  double current_cost = raster::scalar_cost(best, fill.grid(), fill.sheet_area());
  std::size_t last_improvement = 0;
  // Restarts after this many layouts without a better one, from the best shaken by `kick` moves.
  // Measured on the ESICUP instances (4 000 layouts): 0.5 to 2 points of density more than without
  // restarts, with patience 100 to 400 and kicks of 2 to 5 moves alike.
  const std::size_t patience = (std::max)(std::size_t(100), 8 * n), kick = (std::max)(std::size_t(3), n / 8);
  Split_mix_64 random(seed);
  for(std::size_t done = 0; done < evaluations && n > 1; ++done)
  {
    Genome candidate;
    const bool restart = done - last_improvement >= patience;
    if(restart)
    {
      // Stuck: start again from the best order, shaken by a few moves, whatever its cost.
      candidate = genome;
      for(std::size_t k = 0; k < kick; ++k)
        candidate = neighbour(candidate, fill, random);
      last_improvement = done;
    }
    else
      candidate = neighbour(current, fill, random);
    raster::Layout layout = fill.place_in_order(candidate.order, candidate.forced);
    const double cost = raster::scalar_cost(layout, fill.grid(), fill.sheet_area());
    if(restart || cost <= current_cost)
    {
      current = std::move(candidate);
      current_cost = cost;
      if(raster::better(layout, best))
      {
        best = std::move(layout);
        genome = current;
        last_improvement = done;
      }
    }
  }
}

// The best layout found in `evaluations` placements (at least the greedy orders'), from the best
// greedy order; with `enough_sheets` > 0, none once a layout has that many sheets or fewer.
inline raster::Layout search_order(const raster::Bottom_left_fill& fill, const std::vector<Piece>& pieces,
                                   std::size_t evaluations, std::size_t enough_sheets = 0,
                                   std::uint64_t seed = 20260101)
{
  const std::size_t n = pieces.size();
  raster::Layout best;
  Genome current;
  current.forced.assign(n, Genome::any);
  std::size_t done = 0;
  for(const std::vector<std::size_t>& order : greedy_orders(pieces))
  {
    raster::Layout layout = fill.place_in_order(order);
    ++done;
    if(current.order.empty() || raster::better(layout, best))
    {
      best = std::move(layout);
      current.order = order;
    }
  }
  if(enough_sheets > 0 && best.complete && best.number_of_sheets <= enough_sheets)
    return best;
  if(best.complete && n > 1 && done < evaluations)
    improve(fill, evaluations - done, seed, current, best);
  return best;
}

} // namespace Polygon_nesting
} // namespace internal
} // namespace Polygon_mesh_processing
} // namespace CGAL

#endif // CGAL_POLYGON_MESH_PROCESSING_INTERNAL_POLYGON_NESTING_NESTING_SEARCH_H
