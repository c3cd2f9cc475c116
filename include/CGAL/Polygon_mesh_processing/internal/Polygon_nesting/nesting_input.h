// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The input of nest_polygons() read and checked: CGAL polygons (with or without holes) to the
// nesting's rings of doubles, the allowed rotations, and the checks behind each refusal of
// Polygon_nesting_status. A polygon without holes is checked with CGAL::is_simple_2 (exact
// predicates); one with holes with CGAL's own validation of the Boolean set operations
// (is_valid_polygon_with_holes, on exact coordinates), which also checks that the holes lie inside
// the outer boundary and do not meet each other.

#ifndef CGAL_POLYGON_MESH_PROCESSING_INTERNAL_POLYGON_NESTING_NESTING_INPUT_H
#define CGAL_POLYGON_MESH_PROCESSING_INTERNAL_POLYGON_NESTING_NESTING_INPUT_H

#include <CGAL/Polygon_mesh_processing/internal/Polygon_nesting/nesting_piece.h>

#include <CGAL/Boolean_set_operations_2/Gps_polygon_validation.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Gps_segment_traits_2.h>
#include <CGAL/Polygon_2.h>
#include <CGAL/Polygon_2_algorithms.h>
#include <CGAL/Polygon_with_holes_2.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Polygon_mesh_processing {
namespace internal {
namespace Polygon_nesting {

template <typename K, typename C>
Polyline_2d ring_of(const CGAL::Polygon_2<K, C>& polygon)
{
  Polyline_2d ring;
  for(auto v = polygon.vertices_begin(); v != polygon.vertices_end(); ++v)
    ring.push_back({ { CGAL::to_double(v->x()), CGAL::to_double(v->y()) } });
  return ring;
}

template <typename K, typename C>
std::vector<Polyline_2d> rings_of(const CGAL::Polygon_2<K, C>& polygon)
{
  return { ring_of(polygon) };
}

template <typename K, typename C>
std::vector<Polyline_2d> rings_of(const CGAL::Polygon_with_holes_2<K, C>& polygon)
{
  std::vector<Polyline_2d> rings = { ring_of(polygon.outer_boundary()) };
  for(auto h = polygon.holes_begin(); h != polygon.holes_end(); ++h)
    rings.push_back(ring_of(*h));
  return rings;
}

inline bool finite_rings(const std::vector<Polyline_2d>& rings)
{
  for(const Polyline_2d& ring : rings)
    for(const Point_2d& p : ring)
      if(!std::isfinite(p[0]) || !std::isfinite(p[1]))
        return false;
  return true;
}

// Rings of finite coordinates: a simple outer boundary, and holes strictly inside it that do not
// meet each other.
inline bool valid_rings(const std::vector<Polyline_2d>& rings)
{
  for(const Polyline_2d& ring : rings)
    if(ring.size() < 3)
      return false;
  if(rings.size() == 1)
  {
    typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
    std::vector<K::Point_2> points;
    for(const Point_2d& p : rings.front())
      points.emplace_back(p[0], p[1]);
    return CGAL::is_simple_2(points.begin(), points.end(), K());
  }
  typedef CGAL::Exact_predicates_exact_constructions_kernel EK;
  typedef CGAL::Gps_segment_traits_2<EK> Traits;
  std::vector<CGAL::Polygon_2<EK> > boundaries;
  for(std::size_t r = 0; r < rings.size(); ++r)
  {
    CGAL::Polygon_2<EK> boundary;
    for(const Point_2d& p : rings[r])
      boundary.push_back(EK::Point_2(p[0], p[1]));
    if(!boundary.is_simple())
      return false;
    // The validation wants the outer boundary counterclockwise and the holes clockwise.
    if((r == 0) != (boundary.orientation() == CGAL::COUNTERCLOCKWISE))
      boundary.reverse_orientation();
    boundaries.push_back(boundary);
  }
  const CGAL::Polygon_with_holes_2<EK> polygon(boundaries.front(), boundaries.begin() + 1, boundaries.end());
  return CGAL::is_valid_polygon_with_holes(polygon, Traits());
}

// The rotations in degrees, without repeats (equal modulo 360), in the caller's order; or `free`
// evenly spaced ones from 0 when the list is empty.
inline std::vector<Rotation> rotations_of(const std::vector<double>& degrees, std::size_t free)
{
  std::vector<Rotation> rotations;
  std::vector<double> seen;
  if(degrees.empty())
    for(std::size_t k = 0; k < free; ++k)
      rotations.push_back(make_rotation(360.0 * double(k) / double(free)));
  for(double d : degrees)
  {
    const double turned = d - 360 * std::floor(d / 360);
    if(std::find(seen.begin(), seen.end(), turned) != seen.end())
      continue;
    seen.push_back(turned);
    rotations.push_back(make_rotation(d));
  }
  return rotations;
}

} // namespace Polygon_nesting
} // namespace internal
} // namespace Polygon_mesh_processing
} // namespace CGAL

#endif // CGAL_POLYGON_MESH_PROCESSING_INTERNAL_POLYGON_NESTING_NESTING_INPUT_H
