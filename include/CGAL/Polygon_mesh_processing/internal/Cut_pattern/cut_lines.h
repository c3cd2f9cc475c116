// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Where the sheet is cut around a piece: its outline, or the outline grown by a seam allowance
// (sewing, gluing over), or the outline with glue tabs on its seams (papercraft).
//
// - The allowance is the Minkowski sum of the outline with a regular polygon circumscribed about
//   the disk of the allowance (CGAL's minkowski_sum_2, exact): a round offset, every point of the
//   cut line at least the allowance and at most allowance / cos(pi / 32) (1.005 times it) from the
//   outline. A mitred offset (the straight skeleton's) reaches arbitrarily far at a sharp corner:
//   on the teeth of a mesh-edge outline it threw 100 mm spikes from a 3 mm allowance. The outline
//   then becomes the seam line.
// - A tab follows its run of the outline at a constant width with 45-degree ends; the run is its
//   fold line. Each seam gets one tab, on one of its two pieces: the tab is kept only where the
//   cut line stays a simple polygon (at full width, then at half width), else it is tried on the
//   other piece. So a tab never cuts into its own piece.

#ifndef CGAL_POLYGON_MESH_PROCESSING_INTERNAL_CUT_PATTERN_CUT_LINES_H
#define CGAL_POLYGON_MESH_PROCESSING_INTERNAL_CUT_PATTERN_CUT_LINES_H

#include <CGAL/Polygon_mesh_processing/internal/Cut_pattern/cut_pattern_data.h>
#include <CGAL/Polygon_mesh_processing/internal/Cut_pattern/flat_pieces.h>
#include <CGAL/Polygon_mesh_processing/internal/Cut_pattern/piece_marks.h>

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/minkowski_sum_2.h>
#include <CGAL/Polygon_2.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Polygon_mesh_processing {
namespace internal {
namespace Cut_pattern {

// The sides of the regular polygon that approximates the disk of a round allowance.
constexpr int allowance_disk_sides = 32;

// How far the cut line may reach from the outline, in allowances (the circumscribed polygon's
// corner radius).
inline double allowance_reach_factor() { return 1 / std::cos(CGAL_PI / allowance_disk_sides); }

// The outline grown by `allowance` > 0 (round, see above); empty if the sum has no boundary.
inline Polyline_2d offset_outline(const Polyline_2d& outline, double allowance)
{
  typedef CGAL::Exact_predicates_exact_constructions_kernel K;
  CGAL::Polygon_2<K> polygon, disk;
  for(const Point_2d& p : outline)
    polygon.push_back(K::Point_2(p[0], p[1]));
  const double corner = allowance * allowance_reach_factor();
  for(int i = 0; i < allowance_disk_sides; ++i)
  {
    const double angle = 2 * CGAL_PI * (i + 0.5) / allowance_disk_sides;
    disk.push_back(K::Point_2(corner * std::cos(angle), corner * std::sin(angle)));
  }
  if(polygon.size() < 3 || !polygon.is_simple())
    return Polyline_2d();
  if(polygon.is_clockwise_oriented())
    polygon.reverse_orientation();
  const CGAL::Polygon_with_holes_2<K> sum = CGAL::minkowski_sum_2(polygon, disk);
  Polyline_2d grown;
  for(const auto& p : sum.outer_boundary().container())
  {
    const Point_2d q = { CGAL::to_double(p.x()), CGAL::to_double(p.y()) };
    if(grown.empty() || q != grown.back())
      grown.push_back(q);
  }
  while(grown.size() > 1 && grown.front() == grown.back())
    grown.pop_back();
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
