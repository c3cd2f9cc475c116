// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Polygons in the plane as the pieces and the cut patterns hold them (points in double
// precision), with the two questions both ask of them: the signed area, and whether the polygon
// is simple, decided by CGAL's is_simple_2() with exact predicates.

#ifndef CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_COMMON_FLAT_POLYGON_H
#define CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_COMMON_FLAT_POLYGON_H

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_2_algorithms.h>

#include <array>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Polygon_mesh_processing {
namespace internal {
namespace Developable_common {

typedef std::array<double, 2> Point_2d;
// A closed polygon lists each vertex once (the last joins the first); an open polyline lists its
// ends.
typedef std::vector<Point_2d> Polyline_2d;

// Positive for a counterclockwise polygon.
inline double signed_area(const Polyline_2d& polygon)
{
  double twice = 0;
  for(std::size_t i = 0, n = polygon.size(); i < n; ++i)
  {
    const Point_2d& a = polygon[i];
    const Point_2d& b = polygon[(i + 1) % n];
    twice += a[0] * b[1] - a[1] * b[0];
  }
  return twice / 2;
}

// Whether the closed polygon has at least three vertices and no two of its edges meet except
// consecutive ones at their common vertex (CGAL::is_simple_2()).
inline bool is_simple_polygon(const Polyline_2d& polygon)
{
  typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
  if(polygon.size() < 3)
    return false;
  std::vector<K::Point_2> points;
  points.reserve(polygon.size());
  for(const Point_2d& p : polygon)
    points.emplace_back(p[0], p[1]);
  return CGAL::is_simple_2(points.begin(), points.end(), K());
}

} // namespace Developable_common
} // namespace internal
} // namespace Polygon_mesh_processing
} // namespace CGAL

#endif // CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_COMMON_FLAT_POLYGON_H
