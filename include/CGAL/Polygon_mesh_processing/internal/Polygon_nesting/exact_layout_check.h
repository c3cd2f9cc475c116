// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// An exact check of a nested layout, independent of the nesting's code: the placed polygons'
// double coordinates are taken as they are (each double is a rational) into an exact kernel
// (Epeck), and
// - inside: every vertex lies in its container [0, W] x [0, H] (a box is convex, so the polygon
//   does);
// - overlap: CGAL's Boolean set operations (do_intersect of the polygons with holes, which
//   compares interiors: touching is not overlapping);
// - spacing: with a spacing s > 0, the exact squared distance between any two edges of two
//   polygons on the same container must be at least s^2 (and the two must not overlap: one inside
//   the other has distant edges).
// Pairs whose boxes, grown by s, are apart are skipped: they can neither overlap nor be too close.
// The tests and the benchmark verify every layout with it.

#ifndef CGAL_POLYGON_MESH_PROCESSING_INTERNAL_POLYGON_NESTING_EXACT_LAYOUT_CHECK_H
#define CGAL_POLYGON_MESH_PROCESSING_INTERNAL_POLYGON_NESTING_EXACT_LAYOUT_CHECK_H

#include <CGAL/Polygon_mesh_processing/internal/Polygon_nesting/nesting_piece.h>

#include <CGAL/Boolean_set_operations_2.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Polygon_2.h>
#include <CGAL/Polygon_with_holes_2.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

namespace CGAL {
namespace Polygon_mesh_processing {
namespace internal {
namespace Polygon_nesting {

struct Exact_layout_check
{
  std::size_t outside = 0;     // polygons not inside their container
  std::size_t overlapping = 0; // pairs whose interiors meet
  std::size_t too_close = 0;   // pairs that do not overlap but are closer than the spacing
  bool valid() const { return outside == 0 && overlapping == 0 && too_close == 0; }
};

namespace exact_check_detail {

typedef CGAL::Exact_predicates_exact_constructions_kernel EK;

struct Exact_piece
{
  CGAL::Polygon_with_holes_2<EK> region;
  std::vector<EK::Segment_2> edges;
  double min_x = 0, min_y = 0, max_x = 0, max_y = 0;
};

inline Exact_piece exact_piece(const std::vector<Polyline_2d>& rings)
{
  Exact_piece piece;
  std::vector<CGAL::Polygon_2<EK> > boundaries;
  piece.min_x = piece.min_y = std::numeric_limits<double>::infinity();
  piece.max_x = piece.max_y = -piece.min_x;
  for(std::size_t r = 0; r < rings.size(); ++r)
  {
    CGAL::Polygon_2<EK> boundary;
    for(const Point_2d& p : rings[r])
    {
      boundary.push_back(EK::Point_2(p[0], p[1]));
      piece.min_x = (std::min)(piece.min_x, p[0]);
      piece.max_x = (std::max)(piece.max_x, p[0]);
      piece.min_y = (std::min)(piece.min_y, p[1]);
      piece.max_y = (std::max)(piece.max_y, p[1]);
    }
    if((r == 0) != (boundary.orientation() == CGAL::COUNTERCLOCKWISE))
      boundary.reverse_orientation();
    for(auto e = boundary.edges_begin(); e != boundary.edges_end(); ++e)
      piece.edges.push_back(*e);
    boundaries.push_back(boundary);
  }
  piece.region = CGAL::Polygon_with_holes_2<EK>(boundaries.front(), boundaries.begin() + 1, boundaries.end());
  return piece;
}

// `margin` is the spacing grown by far more than the rounding of these sums: a pair is skipped only
// when it is surely farther apart than the spacing.
inline bool boxes_apart(const Exact_piece& a, const Exact_piece& b, double margin)
{
  return a.max_x + margin < b.min_x || b.max_x + margin < a.min_x || a.max_y + margin < b.min_y ||
         b.max_y + margin < a.min_y;
}

inline bool edges_closer_than(const Exact_piece& a, const Exact_piece& b, const EK::FT& squared_spacing,
                              double margin)
{
  for(const EK::Segment_2& e : a.edges)
  {
    const CGAL::Bbox_2 box_e = e.bbox();
    for(const EK::Segment_2& f : b.edges)
    {
      const CGAL::Bbox_2 box_f = f.bbox();
      if(box_e.xmax() + margin < box_f.xmin() || box_f.xmax() + margin < box_e.xmin() ||
         box_e.ymax() + margin < box_f.ymin() || box_f.ymax() + margin < box_e.ymin())
        continue;
      if(CGAL::squared_distance(e, f) < squared_spacing)
        return true;
    }
  }
  return false;
}

} // namespace exact_check_detail

// `placed[i]`: the rings of polygon i as placed (outer boundary first), on container `sheet[i]`,
// which is [0, width] x [0, height].
inline Exact_layout_check check_layout_exactly(const std::vector<std::vector<Polyline_2d> >& placed,
                                               const std::vector<std::size_t>& sheet, double width, double height,
                                               double spacing)
{
  namespace d = exact_check_detail;
  Exact_layout_check check;
  std::vector<d::Exact_piece> pieces;
  for(const std::vector<Polyline_2d>& rings : placed)
    pieces.push_back(d::exact_piece(rings));
  for(std::size_t i = 0; i < pieces.size(); ++i)
  {
    const d::Exact_piece& a = pieces[i];
    if(!(a.min_x >= 0 && a.min_y >= 0 && a.max_x <= width && a.max_y <= height))
      ++check.outside;
  }
  const d::EK::FT squared_spacing = d::EK::FT(spacing) * d::EK::FT(spacing);
  double largest = 1;
  for(const d::Exact_piece& a : pieces)
    largest = (std::max)({ largest, std::abs(a.min_x), std::abs(a.max_x), std::abs(a.min_y), std::abs(a.max_y) });
  const double margin = spacing * (1 + 1e-9) + 1e-9 * largest;
  for(std::size_t i = 0; i < pieces.size(); ++i)
    for(std::size_t j = i + 1; j < pieces.size(); ++j)
    {
      if(sheet[i] != sheet[j] || d::boxes_apart(pieces[i], pieces[j], margin))
        continue;
      if(CGAL::do_intersect(pieces[i].region, pieces[j].region))
        ++check.overlapping;
      else if(spacing > 0 && d::edges_closer_than(pieces[i], pieces[j], squared_spacing, margin))
        ++check.too_close;
    }
  return check;
}

} // namespace Polygon_nesting
} // namespace internal
} // namespace Polygon_mesh_processing
} // namespace CGAL

#endif // CGAL_POLYGON_MESH_PROCESSING_INTERNAL_POLYGON_NESTING_EXACT_LAYOUT_CHECK_H
