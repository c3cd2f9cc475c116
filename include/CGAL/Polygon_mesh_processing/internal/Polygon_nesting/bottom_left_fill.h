// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Bottom-left fill on raster sheets: the pieces, in a given order, each go to the first sheet
// where one of the masks of its rotations fits, at the position whose top is lowest, then
// leftmost, over all its rotations (nesting_occupancy_sheet.h); a piece that fits no open sheet
// opens a new one. "Fill": the search scans every free position from the bottom up, so a piece
// goes into a gap between placed pieces, or into the hole of one (its mask leaves the cells inside
// the hole free), whenever that is lower than the top of the pile. The masks are made once; one
// placement of an order is then what the local search (nesting_search.h) evaluates many times.
//
// The cost of a layout, compared lexicographically: the number of sheets, then the area on the
// last sheet (the less, the fuller the others: the way to one sheet less), then the top of the
// last sheet (for a strip, its length), then the sum of the tops of all pieces (a denser pile has
// lower tops: the search can tell apart layouts of the same length, and moves on plateaus).

#ifndef CGAL_POLYGON_MESH_PROCESSING_INTERNAL_POLYGON_NESTING_BOTTOM_LEFT_FILL_H
#define CGAL_POLYGON_MESH_PROCESSING_INTERNAL_POLYGON_NESTING_BOTTOM_LEFT_FILL_H

#include <CGAL/Polygon_mesh_processing/internal/Polygon_nesting/nesting_mask_dilation.h>
#include <CGAL/Polygon_mesh_processing/internal/Polygon_nesting/nesting_occupancy_sheet.h>
#include <CGAL/Polygon_mesh_processing/internal/Polygon_nesting/nesting_piece.h>
#include <CGAL/Polygon_mesh_processing/internal/Polygon_nesting/nesting_raster_mask.h>

#include <algorithm>
#include <cstddef>
#include <limits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Polygon_mesh_processing {
namespace internal {
namespace Polygon_nesting {
namespace raster {

// Where a piece went; `rotation` indexes the piece's rotations.
struct Placement
{
  std::size_t sheet = 0;
  std::size_t rotation = 0;
  Point_2d translation = { { 0, 0 } };
};

struct Layout
{
  std::vector<Placement> placements; // per piece
  std::size_t number_of_sheets = 0;
  double last_sheet_area = 0; // of the pieces on the last sheet
  long long last_top = 0;     // the top row of the last sheet's pieces
  long long sum_of_tops = 0;  // of every piece, in rows (sheet s counts s times the grid's rows more)
  bool complete = false;      // every piece placed within the grid's sheets (see Bottom_left_fill::place_in_order)
};

// The cost as one number (for the search's acceptance test), in the same order: `sheet_area` (of a
// sheet, which holds at most that much) weighs the last sheet's area between the sheets and the
// last top; the sum of the tops is scaled into [0, 1).
inline double scalar_cost(const Layout& layout, const Grid& grid, double sheet_area)
{
  if(!layout.complete)
    return std::numeric_limits<double>::infinity();
  const double rows = double(grid.rows) + 1, n = double(layout.placements.size()) + 1;
  return double(layout.number_of_sheets) * rows * (rows + 1) + rows * (layout.last_sheet_area / sheet_area) +
         double(layout.last_top) + double(layout.sum_of_tops) / (n * rows * (double(layout.number_of_sheets) + 1));
}

inline bool better(const Layout& a, const Layout& b)
{
  if(a.complete != b.complete)
    return a.complete;
  if(a.number_of_sheets != b.number_of_sheets)
    return a.number_of_sheets < b.number_of_sheets;
  if(a.last_sheet_area != b.last_sheet_area)
    return a.last_sheet_area < b.last_sheet_area;
  if(a.last_top != b.last_top)
    return a.last_top < b.last_top;
  return a.sum_of_tops < b.sum_of_tops;
}

// The masks of the rotations of a piece that fit an empty grid, with the index of each rotation;
// with none, the piece may still fit the sheet exactly (not once rounded out to cells): it then
// gets a sheet to itself, `alone`.
struct Piece_masks
{
  std::vector<Rotated_mask> masks;
  std::vector<std::size_t> rotation_of_mask;
  bool alone = false;
  Placement alone_placement;
};

class Bottom_left_fill
{
public:
  // `width` x `height` is the sheet the grid covers (the grid may be a little smaller);
  // `most_sheets` bounds a layout (a strip is a single sheet: a piece that does not fit leaves
  // the layout incomplete).
  Bottom_left_fill(const std::vector<Piece>& pieces, const Grid& grid, double guard, double width, double height,
                   std::size_t most_sheets)
    : pieces_(pieces), grid_(grid), guard_(guard), width_(width), height_(height), most_sheets_(most_sheets)
  {
    for(const Piece& piece : pieces)
      areas_.push_back(piece_area(piece));
  }

  // The masks of every piece; the index of the first piece that fits the sheet in none of its
  // rotations, or the number of pieces.
  std::size_t make_masks()
  {
    masks_.assign(pieces_.size(), Piece_masks());
    for(std::size_t i = 0; i < pieces_.size(); ++i)
      if(!make_piece_masks(pieces_[i], masks_[i]))
        return i;
    return pieces_.size();
  }

  const Grid& grid() const { return grid_; }
  double sheet_area() const { return width_ * height_; }
  const Piece_masks& masks(std::size_t piece) const { return masks_[piece]; }

  // A layout being made: the first `placed` pieces of an order are on `sheets`.
  struct Fill_state
  {
    Layout layout;
    std::vector<Sheet> sheets;
    std::vector<long long> top; // per sheet
    std::vector<double> area;   // per sheet
    std::size_t placed = 0;
  };

  Fill_state start() const
  {
    Fill_state state;
    state.layout.placements.assign(pieces_.size(), Placement());
    state.layout.complete = true;
    return state;
  }

  // Places order[state.placed] .. order[until - 1], each in the best of its rotations, or in mask
  // `forced[i]` when piece i has it (`forced` may be empty: none forced). False, with the layout
  // marked incomplete, when a piece does not fit within `most_sheets` sheets.
  bool place_next(Fill_state& state, const std::vector<std::size_t>& order, const std::vector<std::size_t>& forced,
                  std::size_t until) const
  {
    Layout& layout = state.layout;
    std::vector<Sheet>& sheets = state.sheets;
    std::vector<long long>& top = state.top;
    std::vector<double>& area = state.area;
    for(; state.placed < until; ++state.placed)
    {
      const std::size_t i = order[state.placed];
      const Piece_masks& piece = masks_[i];
      if(piece.alone)
      {
        if(sheets.size() >= most_sheets_)
          return incomplete(layout);
        layout.placements[i] = piece.alone_placement;
        layout.placements[i].sheet = sheets.size();
        sheets.push_back(full_sheet());
        top.push_back(grid_.rows);
        area.push_back(areas_[i]);
        layout.sum_of_tops += (long long)(sheets.size()) * grid_.rows;
        continue;
      }
      bool placed = false;
      for(std::size_t s = 0; s <= sheets.size() && !placed; ++s)
      {
        if(s == sheets.size())
        {
          if(sheets.size() >= most_sheets_)
            return incomplete(layout);
          sheets.push_back(empty_sheet(grid_));
          top.push_back(0);
          area.push_back(0);
        }
        Position best;
        std::size_t best_mask = 0;
        const bool force = !forced.empty() && forced[i] < piece.masks.size();
        for(std::size_t m = force ? forced[i] : 0; m < (force ? forced[i] + 1 : piece.masks.size()); ++m)
          if(find_position(sheets[s], grid_, piece.masks[m], best))
            best_mask = m;
        if(!best.found)
          continue; // (an empty sheet takes every mask: this ends with a sheet at the latest)
        const Rotated_mask& mask = piece.masks[best_mask];
        occupy(sheets[s], grid_, mask, best.x, best.y);
        Placement& placement = layout.placements[i];
        placement.sheet = s;
        placement.rotation = piece.rotation_of_mask[best_mask];
        placement.translation = { { best.x * grid_.cell - mask.origin_x, best.y * grid_.cell - mask.origin_y } };
        top[s] = (std::max)(top[s], (long long)(best.top));
        area[s] += areas_[i];
        layout.sum_of_tops += (long long)(s) * grid_.rows + best.top;
        placed = true;
      }
    }
    return true;
  }

  // The finished layout of a state that placed every piece (or an incomplete one).
  static Layout finish(Fill_state&& state)
  {
    Layout layout = std::move(state.layout);
    layout.number_of_sheets = state.sheets.size();
    layout.last_top = state.top.empty() ? 0 : state.top.back();
    layout.last_sheet_area = state.area.empty() ? 0 : state.area.back();
    return layout;
  }

  // The layout of the pieces placed in `order` (a permutation of the pieces).
  Layout place_in_order(const std::vector<std::size_t>& order, const std::vector<std::size_t>& forced = {}) const
  {
    Fill_state state = start();
    place_next(state, order, forced, order.size());
    return finish(std::move(state));
  }

private:
  static bool incomplete(Layout& layout)
  {
    layout.complete = false;
    return false;
  }

  bool make_piece_masks(const Piece& piece, Piece_masks& out) const
  {
    for(std::size_t r = 0; r < piece.rotations.size(); ++r)
    {
      Rotated_mask mask;
      if(grid_.rows > 0 && grid_.columns > 0 && make_mask(piece.rings, piece.rotations[r], grid_, guard_, mask))
      {
        mask.dilated = dilated(mask, grid_.dilation, mask.dilated_words);
        out.masks.push_back(std::move(mask));
        out.rotation_of_mask.push_back(r);
      }
    }
    // (Not on a strip: a piece alone would end it.)
    for(std::size_t r = 0; r < piece.rotations.size() && out.masks.empty() && !out.alone && most_sheets_ > 1; ++r)
    {
      double min_x, min_y, max_x, max_y;
      rotated_box(piece.rings.front(), piece.rotations[r], min_x, min_y, max_x, max_y);
      const Point_2d translation = { { -min_x, -min_y } };
      bool inside = true;
      for(const Point_2d& p : place(piece.rings.front(), piece.rotations[r], translation))
        inside = inside && p[0] >= 0 && p[0] <= width_ && p[1] >= 0 && p[1] <= height_;
      if(inside)
      {
        out.alone = true;
        out.alone_placement.rotation = r;
        out.alone_placement.translation = translation;
      }
    }
    return !out.masks.empty() || out.alone;
  }

  const std::vector<Piece>& pieces_;
  Grid grid_;
  double guard_, width_, height_;
  std::size_t most_sheets_;
  std::vector<Piece_masks> masks_;
  std::vector<double> areas_;
};

} // namespace raster
} // namespace Polygon_nesting
} // namespace internal
} // namespace Polygon_mesh_processing
} // namespace CGAL

#endif // CGAL_POLYGON_MESH_PROCESSING_INTERNAL_POLYGON_NESTING_BOTTOM_LEFT_FILL_H
