// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// What an orthographic view of a mesh sees: a z-buffer of face ids over the view's drawing area,
// at a fine sampling (0.2 mm on the page by default). For the package's pictures (the assembly
// map, the picture of a result) it decides:
// - which faces are drawn: a face no sample sees is left out of the drawing. That is approximate
//   only below the sampling (a sliver of a face narrower than 0.2 mm may be lost, where what lies
//   behind then shows), and it keeps hidden faces out of the file; so that small faces are not
//   lost, a face that holds no sample is kept when nothing lies in front of its centroid or of a
//   corner. The order in which the kept faces are drawn is exact (depth_order.h),
//   so that keeping a hidden face too many costs file size, never correctness;
// - for the assembly map, where each piece is seen, for its number (Cut_pattern/assembly_map_labels.h).
//
// All faces are rasterised, front- and back-facing alike: an open surface shows its back.

#ifndef CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_COMMON_VIEW_RASTER_H
#define CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_COMMON_VIEW_RASTER_H

#include <CGAL/Polygon_mesh_processing/internal/Developable_common/orthographic_view.h>
#include <CGAL/Polygon_mesh_processing/internal/Developable_common/indexed_triangle_mesh.h>

#include <Eigen/Core>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

namespace CGAL {
namespace Polygon_mesh_processing {
namespace internal {
namespace Developable_common {

// A face in page coordinates (u, v, w) of one view.
typedef std::array<Eigen::Vector3d, 3> Page_triangle;

// Twice the signed area of the image of `t` on the page.
inline double page_det(const Page_triangle& t)
{
  return (t[1][0] - t[0][0]) * (t[2][1] - t[0][1]) - (t[2][0] - t[0][0]) * (t[1][1] - t[0][1]);
}

struct View_raster
{
  double left = 0, top = 0; // the page position of the corner of pixel (0, 0)
  double pixel = 0.2;       // mm
  int width = 0, height = 0;
  std::vector<Index> face;   // per pixel (row-major), the face seen there, or no_index
  std::vector<double> depth; // per pixel, its depth w
  std::vector<char> covers;  // per face: its image holds the centre of a pixel (seen or hidden)

  std::size_t at(int x, int y) const { return std::size_t(y) * std::size_t(width) + std::size_t(x); }
  // The pixel whose square holds the page point (u, v), clamped to the raster (in double first,
  // so that no far or non-finite coordinate overflows an int).
  static int clamped(double x, int last) { return x >= 0 ? (x < last ? int(x) : last) : 0; }
  int column(double u) const { return clamped(std::floor((u - left) / pixel), width - 1); }
  int row(double v) const { return clamped(std::floor((v - top) / pixel), height - 1); }
  double u_of(int x) const { return left + (x + 0.5) * pixel; }
  double v_of(int y) const { return top + (y + 0.5) * pixel; }
};

// The depth of the plane of `t` above the page point (u, v) (barycentric interpolation); false
// if `t` is edge-on (no area on the page).
inline bool depth_on_plane(const Page_triangle& t, double u, double v, double& w)
{
  const double det = page_det(t);
  if(!(std::abs(det) > 0))
    return false;
  const double b1 = ((u - t[0][0]) * (t[2][1] - t[0][1]) - (t[2][0] - t[0][0]) * (v - t[0][1])) / det;
  const double b2 = ((t[1][0] - t[0][0]) * (v - t[0][1]) - (u - t[0][0]) * (t[1][1] - t[0][1])) / det;
  w = t[0][2] + b1 * (t[1][2] - t[0][2]) + b2 * (t[2][2] - t[0][2]);
  return std::isfinite(w);
}

// The z-buffer of the faces of `triangles` over `frame`'s drawing area (and a pixel around it).
inline View_raster rasterize(const std::vector<Page_triangle>& triangles, const View_frame& frame, double pixel = 0.2)
{
  View_raster r;
  r.pixel = pixel;
  r.left = frame.left - pixel;
  r.top = frame.top - pixel;
  r.width = int(std::ceil(frame.width / pixel)) + 2;
  r.height = int(std::ceil(frame.height / pixel)) + 2;
  r.face.assign(std::size_t(r.width) * std::size_t(r.height), no_index);
  r.depth.assign(r.face.size(), std::numeric_limits<double>::infinity());
  r.covers.assign(triangles.size(), 0);
  for(std::size_t f = 0; f < triangles.size(); ++f)
  {
    const Page_triangle& t = triangles[f];
    const double det = page_det(t);
    if(!(std::abs(det) > 0) || !std::isfinite(det) || !t[0].allFinite() || !t[1].allFinite() || !t[2].allFinite())
      continue; // edge-on: seen as a line at most, which its neighbours cover
    const double u0 = (std::min)({ t[0][0], t[1][0], t[2][0] }), u1 = (std::max)({ t[0][0], t[1][0], t[2][0] });
    const double v0 = (std::min)({ t[0][1], t[1][1], t[2][1] }), v1 = (std::max)({ t[0][1], t[1][1], t[2][1] });
    // The pixels whose centres may lie in the triangle (none if it is off the raster).
    const double fx0 = std::ceil((u0 - r.left) / pixel - 0.5), fx1 = std::floor((u1 - r.left) / pixel - 0.5);
    const double fy0 = std::ceil((v0 - r.top) / pixel - 0.5), fy1 = std::floor((v1 - r.top) / pixel - 0.5);
    if(fx1 < 0 || fy1 < 0 || fx0 > r.width - 1 || fy0 > r.height - 1)
      continue;
    const int x0 = View_raster::clamped(fx0, r.width - 1), x1 = View_raster::clamped(fx1, r.width - 1);
    const int y0 = View_raster::clamped(fy0, r.height - 1), y1 = View_raster::clamped(fy1, r.height - 1);
    for(int y = y0; y <= y1; ++y)
      for(int x = x0; x <= x1; ++x)
      {
        const double u = r.u_of(x), v = r.v_of(y);
        // Barycentric coordinates; the sign of det makes them positive inside either winding.
        const double b1 = ((u - t[0][0]) * (t[2][1] - t[0][1]) - (t[2][0] - t[0][0]) * (v - t[0][1])) / det;
        const double b2 = ((t[1][0] - t[0][0]) * (v - t[0][1]) - (u - t[0][0]) * (t[1][1] - t[0][1])) / det;
        if(b1 < 0 || b2 < 0 || b1 + b2 > 1)
          continue;
        const double w = t[0][2] + b1 * (t[1][2] - t[0][2]) + b2 * (t[2][2] - t[0][2]);
        const std::size_t i = r.at(x, y);
        r.covers[f] = 1;
        if(w < r.depth[i])
        {
          r.depth[i] = w;
          r.face[i] = Index(f);
        }
      }
  }
  return r;
}

// The faces to draw (see above): seen by a sample or, for a face too small to hold the centre of
// a sample, with nothing in front of its centroid or of a corner; never a face edge-on.
// `tolerance` (mm of depth) absorbs the difference between the depth of a neighbour at a
// pixel's centre and the face's own depth at the point tested.
inline std::vector<char> faces_to_draw(const std::vector<Page_triangle>& triangles, const View_raster& r)
{
  std::vector<char> draw(triangles.size(), 0);
  for(Index f : r.face)
    if(f != no_index)
      draw[f] = 1;
  const double tolerance = 2 * r.pixel;
  for(std::size_t f = 0; f < triangles.size(); ++f)
  {
    const Page_triangle& t = triangles[f];
    // Edge-on (no area on the page, to rounding): its sides are drawn with its neighbours.
    const double longest = (std::max)({ (t[1] - t[0]).squaredNorm(), (t[2] - t[1]).squaredNorm(), (t[0] - t[2]).squaredNorm() });
    if(!(std::abs(page_det(t)) > 1e-10 * longest))
    {
      draw[f] = 0;
      continue;
    }
    if(draw[f] || r.covers[f])
      continue; // the samples decide
    const Eigen::Vector3d centroid = (t[0] + t[1] + t[2]) / 3.;
    for(const Eigen::Vector3d& p : { centroid, t[0], t[1], t[2] })
    {
      const std::size_t i = r.at(r.column(p[0]), r.row(p[1]));
      if(p[2] <= r.depth[i] + tolerance)
        draw[f] = 1;
    }
  }
  return draw;
}

} // namespace Developable_common
} // namespace internal
} // namespace Polygon_mesh_processing
} // namespace CGAL

#endif // CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_COMMON_VIEW_RASTER_H
