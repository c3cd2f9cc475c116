// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Where the sheet is cut around a piece: its outline, or the outline grown by a seam allowance
// (sewing, gluing over), or the outline with glue tabs on its seams (papercraft).
//
// - The allowance is the exterior offset of the outline by CGAL's straight skeleton
//   (create_exterior_skeleton_and_offset_polygons_with_holes_2): a true uniform offset, with mitred
//   corners that stay within the allowance's distance along the skeleton, unlike a naive
//   per-vertex push that folds over at concave corners. The outline then becomes the seam line.
// - A tab follows its run of the outline at a constant width with 45-degree ends; the run is its
//   fold line. Each seam gets one tab, on one of its two pieces: the tab is kept only where the
//   cut line stays a simple polygon (at full width, then at half width), else it is tried on the
//   other piece. So a tab never cuts into its own piece.

#ifndef CGAL_POLYGON_MESH_PROCESSING_INTERNAL_CUT_PATTERN_CUT_LINES_H
#define CGAL_POLYGON_MESH_PROCESSING_INTERNAL_CUT_PATTERN_CUT_LINES_H

#include <CGAL/Polygon_mesh_processing/internal/Cut_pattern/cut_pattern_data.h>
#include <CGAL/Polygon_mesh_processing/internal/Cut_pattern/flat_pieces.h>
#include <CGAL/Polygon_mesh_processing/internal/Cut_pattern/piece_marks.h>

#include <CGAL/create_offset_polygons_from_polygon_with_holes_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_2.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Polygon_mesh_processing {
namespace internal {
namespace Cut_pattern {

// The outline grown by `allowance` > 0; empty if the straight skeleton gives no polygon.
inline Polyline_2d offset_outline(const Polyline_2d& outline, double allowance)
{
  typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
  CGAL::Polygon_2<K> polygon;
  for(const Point_2d& p : outline)
    polygon.push_back(K::Point_2(p[0], p[1]));
  const auto offsets = CGAL::create_exterior_skeleton_and_offset_polygons_with_holes_2(allowance, polygon);
  Polyline_2d grown;
  double largest = 0;
  for(const auto& offset : offsets)
  {
    const double area = std::abs(CGAL::to_double(offset->outer_boundary().area()));
    if(area <= largest)
      continue;
    largest = area;
    grown.clear();
    for(const auto& p : offset->outer_boundary().container())
      grown.push_back({ CGAL::to_double(p.x()), CGAL::to_double(p.y()) });
  }
  if(signed_area(grown) < 0)
    std::reverse(grown.begin(), grown.end());
  return grown;
}

// The points that replace the inner vertices of `run` in the cut line when it carries a tab of
// `width`: each point of the run pushed outward by min(width, distance to the nearer end), with
// points added where the full width starts and ends.
inline Polyline_2d tab_points(const Polyline_2d& outline, const Seam_run& run, double width)
{
  const std::size_t n = outline.size();
  std::vector<double> arc(run.count + 1, 0.);
  for(std::size_t j = 0; j < run.count; ++j)
    arc[j + 1] = arc[j] + distance(outline[(run.first + j) % n], outline[(run.first + j + 1) % n]);
  const double length = arc.back();
  std::vector<double> samples(arc.begin() + 1, arc.end() - 1);
  const double ramp = (std::min)(width, length / 2);
  samples.push_back(ramp);
  samples.push_back(length - ramp);
  std::sort(samples.begin(), samples.end());
  samples.erase(std::unique(samples.begin(), samples.end()), samples.end());
  Polyline_2d points;
  for(double s : samples)
  {
    if(!(s > 0 && s < length))
      continue;
    Point_2d point, direction;
    point_along(outline, run, s, point, direction);
    const double d = (std::min)({ width, s, length - s });
    points.push_back({ point[0] + d * direction[1], point[1] - d * direction[0] }); // right of a counterclockwise outline
  }
  return points;
}

// The cut line of an outline with tabs on the runs flagged in `tabbed` (of the given widths).
inline Polyline_2d cut_line_with_tabs(const Polyline_2d& outline, const std::vector<Seam_run>& runs,
                                      const std::vector<double>& tab_width)
{
  const std::size_t n = outline.size();
  // Per outline vertex: the run that starts there with a tab, if any.
  std::vector<std::size_t> tab_run_at(n, runs.size());
  for(std::size_t r = 0; r < runs.size(); ++r)
    if(tab_width[r] > 0)
      tab_run_at[runs[r].first % n] = r;
  Polyline_2d cut;
  std::vector<char> skip(n, 0);
  for(std::size_t r = 0; r < runs.size(); ++r)
    if(tab_width[r] > 0)
      for(std::size_t j = 1; j < runs[r].count; ++j)
        skip[(runs[r].first + j) % n] = 1; // inner vertices of a tabbed run: replaced by the tab
  for(std::size_t i = 0; i < n; ++i)
  {
    if(!skip[i])
      cut.push_back(outline[i]);
    if(tab_run_at[i] < runs.size())
    {
      if(skip[i])
        cut.push_back(outline[i]); // a tabbed run that starts where another tabbed run ends
      const Polyline_2d tab = tab_points(outline, runs[tab_run_at[i]], tab_width[tab_run_at[i]]);
      cut.insert(cut.end(), tab.begin(), tab.end());
    }
  }
  return cut;
}

// The polyline of a run (its vertices in order), the fold line of its tab.
inline Polyline_2d run_polyline(const Polyline_2d& outline, const Seam_run& run)
{
  Polyline_2d line;
  for(std::size_t j = 0; j <= run.count; ++j)
    line.push_back(outline[(run.first + j) % outline.size()]);
  return line;
}

} // namespace Cut_pattern
} // namespace internal
} // namespace Polygon_mesh_processing
} // namespace CGAL

#endif // CGAL_POLYGON_MESH_PROCESSING_INTERNAL_CUT_PATTERN_CUT_LINES_H
