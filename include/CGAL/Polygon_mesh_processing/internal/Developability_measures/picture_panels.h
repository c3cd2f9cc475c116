// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The panels of a picture of a result: the view they share and one mesh drawn in a panel.
//
// The view: +y up, as in the meshes of graphics (OFF, OBJ, PLY; CGAL's data, the Stanford
// models), the model seen from +z, or from +x if it is deeper (along z) than wide (along x), so
// that a long model shows its side; turned 30 degrees about y and seen from 20 degrees above, so
// that its shape reads. A principal-axis frame was tried: it lays tall models on their side (the
// elephant is taller than long). The panels share the view and the scale, so that the input and
// the result compare point for point.
//
// A panel is drawn as the assembly map's views are: the faces a z-buffer sees
// (Developable_common/view_raster.h) in an exact order, farthest first
// (Developable_common/depth_order.h), lit (Developable_common/face_shading.h), with the model's
// outline and, in the pieces panel, the borders between pieces.

#ifndef CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABILITY_MEASURES_PICTURE_PANELS_H
#define CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABILITY_MEASURES_PICTURE_PANELS_H

#include <CGAL/Polygon_mesh_processing/internal/Developability_measures/picture_drawing.h>
#include <CGAL/Polygon_mesh_processing/internal/Developable_common/depth_order.h>
#include <CGAL/Polygon_mesh_processing/internal/Developable_common/face_shading.h>
#include <CGAL/Polygon_mesh_processing/internal/Developable_common/indexed_triangle_mesh.h>
#include <CGAL/Polygon_mesh_processing/internal/Developable_common/orthographic_view.h>
#include <CGAL/Polygon_mesh_processing/internal/Developable_common/view_raster.h>

#include <CGAL/number_type_config.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Polygon_mesh_processing {
namespace internal {
namespace Developability_measures {

namespace common = Developable_common;

// The flags of a side of a drawn face (carried through the depth order's splits).
constexpr unsigned char piece_border_flag = 1, outline_flag = 2, mountain_flag = 4, valley_flag = 8;

// The vertices that faces use.
inline std::vector<char> used_vertices(const common::Indexed_triangle_mesh& m)
{
  std::vector<char> used(m.points.size(), 0);
  for(const auto& f : m.faces)
    for(common::Index v : f)
      used[v] = 1;
  return used;
}

// The view of the picture, from the used vertices of `mesh` (see above).
inline common::Orthographic_view picture_view(const common::Indexed_triangle_mesh& mesh)
{
  const std::vector<char> used = used_vertices(mesh);
  Eigen::Vector3d low = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity()), high = -low;
  for(std::size_t i = 0; i < mesh.points.size(); ++i)
    if(used[i])
    {
      low = low.cwiseMin(mesh.points[i]);
      high = high.cwiseMax(mesh.points[i]);
    }
  const Eigen::Vector3d up(0, 1, 0);
  // From +z (x to the right), or from +x (-z to the right) if the model is deeper than wide.
  const bool from_side = high[2] - low[2] > high[0] - low[0];
  const Eigen::Vector3d straight = from_side ? Eigen::Vector3d(-1, 0, 0) : Eigen::Vector3d(0, 0, -1);
  const Eigen::Vector3d across = straight.cross(up);
  const double azimuth = 30 * CGAL_PI / 180, elevation = 20 * CGAL_PI / 180;
  const Eigen::Vector3d level = std::cos(azimuth) * straight + std::sin(azimuth) * across;
  const Eigen::Vector3d direction = std::cos(elevation) * level - std::sin(elevation) * up;
  return common::make_view("picture", direction, up, true);
}

// The per-side flags of the faces that do not depend on the view: a piece border where the patch
// changes or a seam runs (empty `patch_of`: none), else a fold where `edge_fold_angle` has one.
inline std::vector<std::array<unsigned char, 3> > piece_borders(const common::Indexed_triangle_mesh& m,
                                                                const std::vector<common::Index>& patch_of,
                                                                const std::vector<char>& edge_is_seam,
                                                                const std::vector<double>& edge_fold_angle)
{
  std::vector<std::array<unsigned char, 3> > flags(m.faces.size(), { { 0, 0, 0 } });
  if(patch_of.empty())
    return flags;
  for(std::size_t f = 0; f < m.faces.size(); ++f)
    for(std::size_t k = 0; k < 3; ++k)
    {
      const common::Index g = m.across[f][k];
      if(g == common::no_index)
        continue;
      const common::Index e = m.edge_of[f][k];
      if(patch_of[g] != patch_of[f] || edge_is_seam[e])
        flags[f][k] = piece_border_flag;
      else if(!edge_fold_angle.empty() && edge_fold_angle[e] != 0)
        flags[f][k] = edge_fold_angle[e] > 0 ? mountain_flag : valley_flag;
    }
  return flags;
}

// Draws `m` in `frame` into `drawing`, the fill of a face given by `fill(face, shade)` (shade in
// [0.375, 1], rounded to 1/64 so that faces of nearly one normal share a fill); returns the
// number of polygons drawn.
template <typename Fill>
std::size_t draw_panel(const common::Indexed_triangle_mesh& m, const common::View_frame& frame,
                       const std::vector<std::array<unsigned char, 3> >& borders, const Fill& fill,
                       Picture_drawing& drawing)
{
  const std::size_t nf = m.faces.size();
  std::vector<common::Page_triangle> triangles(nf);
  std::vector<double> facing(nf); // the depth component of the normal: < 0 faces the viewer
  for(std::size_t f = 0; f < nf; ++f)
  {
    for(std::size_t k = 0; k < 3; ++k)
      triangles[f][k] = frame.to_page(m.points[m.faces[f][k]]);
    facing[f] = (triangles[f][1] - triangles[f][0]).cross(triangles[f][2] - triangles[f][0])[2];
  }
  const common::View_raster raster = common::rasterize(triangles, frame);
  const std::vector<char> draw = common::faces_to_draw(triangles, raster);
  // The outline: sides between a face seen from the front and one seen from behind (the
  // silhouette of a closed surface), or along the mesh's border.
  std::vector<std::array<unsigned char, 3> > flags = borders;
  std::vector<common::Index> drawn;
  for(std::size_t f = 0; f < nf; ++f)
  {
    if(!draw[f])
      continue;
    drawn.push_back(common::Index(f));
    for(std::size_t k = 0; k < 3; ++k)
    {
      const common::Index g = m.across[f][k];
      if(g == common::no_index || (facing[f] < 0) != (facing[g] < 0))
        flags[f][k] |= outline_flag;
    }
  }
  std::vector<char> split;
  std::vector<common::Drawn_polygon> polygons = common::back_to_front(triangles, drawn, flags, split);

  std::vector<Picture_polygon> out;
  out.reserve(polygons.size());
  std::vector<char> overlaps;
  for(const common::Drawn_polygon& p : polygons)
  {
    const common::Page_triangle& t = triangles[p.face];
    Picture_polygon q;
    q.fill = fill(p.face, std::round(64 * common::face_shade((t[1] - t[0]).cross(t[2] - t[0]))) / 64);
    const std::size_t n = p.corners.size();
    double twice_area = 0;
    for(std::size_t i = 0; i < n; ++i)
      twice_area += p.corners[i][0] * p.corners[(i + 1) % n][1] - p.corners[(i + 1) % n][0] * p.corners[i][1];
    const bool reverse = twice_area < 0;
    for(std::size_t j = 0; j < n; ++j)
    {
      const std::size_t i = reverse ? n - 1 - j : j;
      q.corners.push_back({ { p.corners[i][0], p.corners[i][1] } });
    }
    const std::pair<unsigned char, Line_kind> kinds[4] = { { outline_flag, Line_kind::OUTLINE },
                                                           { piece_border_flag, Line_kind::PIECE_BORDER },
                                                           { mountain_flag, Line_kind::MOUNTAIN_FOLD },
                                                           { valley_flag, Line_kind::VALLEY_FOLD } };
    for(std::size_t i = 0; i < n; ++i)
      for(const auto& kind : kinds)
        if(p.side[i] & kind.first)
        {
          const Eigen::Vector3d& a = p.corners[i];
          const Eigen::Vector3d& b = p.corners[(i + 1) % n];
          q.lines.push_back({ { { a[0], a[1] } }, { { b[0], b[1] } }, kind.second });
        }
    out.push_back(std::move(q));
    overlaps.push_back(p.overlaps ? 1 : 0);
  }
  // The polygons that overlap no other may be drawn at any place in the order: first, grouped by
  // fill, so that the writers merge them into few paths; the others keep their exact order.
  std::vector<std::size_t> order(out.size());
  for(std::size_t i = 0; i < order.size(); ++i)
    order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    if(overlaps[a] != overlaps[b])
      return overlaps[a] == 0;
    return overlaps[a] == 0 && out[a].fill < out[b].fill;
  });
  for(std::size_t i : order)
    drawing.polygons.push_back(std::move(out[i]));
  return out.size();
}

} // namespace Developability_measures
} // namespace internal
} // namespace Polygon_mesh_processing
} // namespace CGAL

#endif // CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABILITY_MEASURES_PICTURE_PANELS_H
