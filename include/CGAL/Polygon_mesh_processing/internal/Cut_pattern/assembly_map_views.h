// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The views of an assembly map and where they go on its page. Eight orthographic views, so that
// every side of the model is seen: the six of a technical drawing (front, right, top, back, left,
// bottom; z is taken as up, as in CAD) and two oblique views, from the front-right-top and from
// the back-left-bottom corner, in which the shape reads best. The page has them in two rows of
// four. The six axis views share one scale, and so do the two oblique ones, so that sizes compare
// between views.
//
// A view maps a mesh point to page coordinates (Developable_common/orthographic_view.h).

#ifndef CGAL_POLYGON_MESH_PROCESSING_INTERNAL_CUT_PATTERN_ASSEMBLY_MAP_VIEWS_H
#define CGAL_POLYGON_MESH_PROCESSING_INTERNAL_CUT_PATTERN_ASSEMBLY_MAP_VIEWS_H

#include <CGAL/Polygon_mesh_processing/internal/Developable_common/orthographic_view.h>

#include <Eigen/Core>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

namespace CGAL {
namespace Polygon_mesh_processing {
namespace internal {
namespace Cut_pattern {

using Developable_common::make_view;
using Developable_common::Orthographic_view;
using Developable_common::View_frame;

inline std::vector<Orthographic_view> standard_views()
{
  const Eigen::Vector3d x(1, 0, 0), y(0, 1, 0), z(0, 0, 1);
  return { make_view("front (from -y)", y, z, false),   make_view("right (from +x)", -x, z, false),
           make_view("top (from +z)", -z, y, false),    make_view("oblique (from +x -y +z)", -x + y - z, z, true),
           make_view("back (from +y)", -y, z, false),   make_view("left (from -x)", x, z, false),
           make_view("bottom (from -z)", z, -y, false), make_view("oblique (from -x +y -z)", x - y + z, z, true) };
}

struct Page_layout
{
  double width = 0, height = 0; // mm
  double margin = 10, header = 14, title = 7; // mm: around the page, the page's title line, a view's title line
  std::vector<View_frame> frames;
};

// Lays the views out on a page, fitted to the points of `points` flagged in `used` (the vertices
// of faces): drawing areas 95 mm wide, as high as the axis views need (45 to 140 mm).
inline Page_layout lay_out_page(const std::vector<Eigen::Vector3d>& points, const std::vector<char>& used,
                                const std::vector<Orthographic_view>& views)
{
  const std::size_t columns = 4;
  const double area_width = 95, gap = 8;
  Page_layout page;
  struct Extent
  {
    double low[2] = { std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity() };
    double high[2] = { -std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity() };
  };
  std::vector<Extent> extents(views.size());
  double diagonal = 0;
  Eigen::Vector3d low = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity()), high = -low;
  for(std::size_t i = 0; i < points.size(); ++i)
    if(used[i])
    {
      low = low.cwiseMin(points[i]);
      high = high.cwiseMax(points[i]);
      for(std::size_t k = 0; k < views.size(); ++k)
        for(int a = 0; a < 2; ++a)
        {
          const double c = (a == 0 ? views[k].right : views[k].up).dot(points[i]);
          extents[k].low[a] = (std::min)(extents[k].low[a], c);
          extents[k].high[a] = (std::max)(extents[k].high[a], c);
        }
    }
  if(low[0] <= high[0])
    diagonal = (high - low).stableNorm(); // no overflow on huge coordinates
  const Eigen::Vector3d centre = low[0] <= high[0] ? Eigen::Vector3d(0.5 * low + 0.5 * high) : Eigen::Vector3d::Zero();
  // A model flat in a view (or a single point) still gets a finite scale.
  const double floor_extent = diagonal > 0 ? 1e-6 * diagonal : 1.;
  auto extent = [&](std::size_t k, int a) { return (std::max)(extents[k].high[a] - extents[k].low[a], floor_extent); };

  double aspect = 0;
  for(std::size_t k = 0; k < views.size(); ++k)
    if(!views[k].oblique)
      aspect = (std::max)(aspect, extent(k, 1) / extent(k, 0));
  const double area_height = (std::min)(140., (std::max)(45., area_width * aspect));
  // 92 % of the area: a margin for the outline strokes and the labels that overhang a piece.
  double scale[2] = { std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity() };
  for(std::size_t k = 0; k < views.size(); ++k)
  {
    double& s = scale[views[k].oblique ? 1 : 0];
    s = (std::min)(s, 0.92 * (std::min)(area_width / extent(k, 0), area_height / extent(k, 1)));
  }

  const std::size_t rows = (views.size() + columns - 1) / columns;
  page.width = 2 * page.margin + double(columns) * area_width + double(columns - 1) * gap;
  page.height = 2 * page.margin + page.header + double(rows) * (page.title + area_height) + double(rows - 1) * gap;
  for(std::size_t k = 0; k < views.size(); ++k)
  {
    View_frame frame;
    frame.view = views[k];
    frame.left = page.margin + double(k % columns) * (area_width + gap);
    frame.top = page.margin + page.header + page.title + double(k / columns) * (page.title + area_height + gap);
    frame.width = area_width;
    frame.height = area_height;
    frame.scale = scale[views[k].oblique ? 1 : 0];
    if(!std::isfinite(frame.scale))
      frame.scale = 1;
    // Centred on the middle of the view's extent, which is the bounding box's centre in axis views.
    frame.centre = centre;
    const double mid_right = 0.5 * extents[k].low[0] + 0.5 * extents[k].high[0];
    const double mid_up = 0.5 * extents[k].low[1] + 0.5 * extents[k].high[1];
    if(std::isfinite(mid_right) && std::isfinite(mid_up))
      frame.centre += (mid_right - views[k].right.dot(centre)) * views[k].right +
                      (mid_up - views[k].up.dot(centre)) * views[k].up;
    page.frames.push_back(frame);
  }
  return page;
}

} // namespace Cut_pattern
} // namespace internal
} // namespace Polygon_mesh_processing
} // namespace CGAL

#endif // CGAL_POLYGON_MESH_PROCESSING_INTERNAL_CUT_PATTERN_ASSEMBLY_MAP_VIEWS_H
