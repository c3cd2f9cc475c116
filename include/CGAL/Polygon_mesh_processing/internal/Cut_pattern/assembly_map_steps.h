// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The steps of write_assembly_map() that do not depend on the user's types (the compiled library
// holds them; a header-only translation unit has them inline): from the indexed mesh, its patch
// ids and its seams to the file. Per view: the faces projected on the page, the z-buffer that
// says what is seen (Developable_common/view_raster.h), the seen faces in an exact drawing order
// (Developable_common/depth_order.h), lit and coloured per piece (assembly_map_colours.h), the piece
// numbers (assembly_order.h, as the cut pattern numbers them) placed (assembly_map_labels.h); then the numbers of the pieces too small for them on
// every view are placed beside the model (assembly_map_leaders.h), and the page is written
// (assembly_map_svg.h).

#ifndef CGAL_POLYGON_MESH_PROCESSING_INTERNAL_CUT_PATTERN_ASSEMBLY_MAP_STEPS_H
#define CGAL_POLYGON_MESH_PROCESSING_INTERNAL_CUT_PATTERN_ASSEMBLY_MAP_STEPS_H

#include <CGAL/Polygon_mesh_processing/Assembly_map_result.h>
#include <CGAL/Polygon_mesh_processing/internal/Cut_pattern/assembly_map_colours.h>
#include <CGAL/Polygon_mesh_processing/internal/Developable_common/depth_order.h>
#include <CGAL/Polygon_mesh_processing/internal/Cut_pattern/assembly_map_input.h>
#include <CGAL/Polygon_mesh_processing/internal/Cut_pattern/assembly_map_labels.h>
#include <CGAL/Polygon_mesh_processing/internal/Cut_pattern/assembly_map_leaders.h>
#include <CGAL/Polygon_mesh_processing/internal/Cut_pattern/assembly_map_svg.h>
#include <CGAL/Polygon_mesh_processing/internal/Cut_pattern/assembly_map_views.h>
#include <CGAL/Polygon_mesh_processing/internal/Cut_pattern/assembly_order.h>
#include <CGAL/Polygon_mesh_processing/internal/Developable_common/view_raster.h>
#include <CGAL/Polygon_mesh_processing/internal/Developable_common/indexed_triangle_mesh.h>
#include <CGAL/Polygon_mesh_processing/internal/Developable_common/outcome.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <CGAL/Polygon_mesh_processing/internal/Developable_common/compiled_linkage_begin.h>

namespace CGAL {
namespace Polygon_mesh_processing {
namespace internal {
namespace Cut_pattern {

using Developable_common::back_to_front;
using Developable_common::Drawn_polygon;
using Developable_common::faces_to_draw;
using Developable_common::Page_triangle;
using Developable_common::rasterize;
using Developable_common::View_raster;

// The flags of the sides of every face that do not depend on the view: a piece border where the
// mesh ends, the patch changes, or a seam runs.
inline std::vector<std::array<unsigned char, 3> > piece_border_flags(const Assembly_map_input& in)
{
  const auto& m = in.mesh;
  std::vector<std::array<unsigned char, 3> > flags(m.faces.size(), { { 0, 0, 0 } });
  for(std::size_t f = 0; f < m.faces.size(); ++f)
    for(int k = 0; k < 3; ++k)
    {
      const Index g = m.across[f][k];
      if(g == no_index || in.patch_of[g] != in.patch_of[f] || in.edge_is_seam[m.edge_of[f][k]])
        flags[f][k] = piece_border_side;
    }
  return flags;
}

// Gives the polygons of `view` their fills, and draws those that overlap no other first, grouped by
// fill (their place in the order does not matter): the writer then makes one path of each group
// (assembly_map_svg.h), which divides the size of the file by about three. Shades are rounded to
// 1/64 so that faces of nearly one normal share a fill.
inline void colour_and_group(const std::vector<Page_triangle>& triangles, const std::vector<Index>& patch_of,
                             Piece_colours& colours, Drawn_view& view)
{
  std::vector<Drawn_polygon> polygons;
  polygons.swap(view.polygons);
  std::vector<std::uint32_t> fills;
  for(const Drawn_polygon& p : polygons)
  {
    const Page_triangle& t = triangles[p.face];
    const double shade = std::round(64 * face_shade((t[1] - t[0]).cross(t[2] - t[0]))) / 64;
    fills.push_back(colours.fill(patch_of[p.face], shade));
  }
  std::vector<std::size_t> order(polygons.size());
  for(std::size_t i = 0; i < order.size(); ++i)
    order[i] = i;
  // Stable: the polygons that overlap others keep their exact order, after the free ones.
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    if(polygons[a].overlaps != polygons[b].overlaps)
      return !polygons[a].overlaps;
    if(polygons[a].overlaps)
      return false;
    return patch_of[polygons[a].face] < patch_of[polygons[b].face] ||
           (patch_of[polygons[a].face] == patch_of[polygons[b].face] && fills[a] < fills[b]);
  });
  for(std::size_t i : order)
  {
    view.patches.push_back(patch_of[polygons[i].face]);
    view.fills.push_back(fills[i]);
    view.polygons.push_back(std::move(polygons[i]));
  }
}

// Writes the map of `in` to `filename`; returns false with `result` set if the file cannot be written.
CGAL_DEVELOPABLE_APPROXIMATION_COMPILED_STEP
bool make_and_write_assembly_map(const Assembly_map_input& in, const std::string& filename,
                                 Assembly_map_result& result)
{
  const auto& m = in.mesh;
  const std::size_t nf = m.faces.size();
  std::vector<char> used(m.points.size(), 0), has_faces(in.number_of_patches, 0);
  for(std::size_t f = 0; f < nf; ++f)
  {
    has_faces[in.patch_of[f]] = 1;
    for(Index v : m.faces[f])
      used[v] = 1;
  }
  result.number_of_pieces = 0;
  for(char h : has_faces)
    result.number_of_pieces += std::size_t(h);
  result.piece_numbers = assembly_numbers(in.mesh, in.patch_of, in.number_of_patches);

  const Page_layout page = lay_out_page(m.points, used, standard_views());
  const std::vector<std::array<unsigned char, 3> > borders = piece_border_flags(in);
  Piece_colours colours;
  std::vector<char> seen_anywhere(in.number_of_patches, 0), labelled(in.number_of_patches, 0);
  std::vector<Drawn_view> views;
  std::vector<View_raster> rasters;
  std::vector<Piece_visibility> visibility;
  for(const View_frame& frame : page.frames)
  {
    std::vector<Page_triangle> triangles(nf);
    std::vector<double> facing(nf); // the depth component of the normal: < 0 faces the viewer
    for(std::size_t f = 0; f < nf; ++f)
    {
      for(int k = 0; k < 3; ++k)
        triangles[f][std::size_t(k)] = frame.to_page(m.points[m.faces[f][std::size_t(k)]]);
      facing[f] = (triangles[f][1] - triangles[f][0]).cross(triangles[f][2] - triangles[f][0])[2];
    }
    View_raster raster = rasterize(triangles, frame);
    const std::vector<char> draw = faces_to_draw(triangles, raster);

    // The outline: sides between a face seen from the front and one seen from behind (the
    // silhouette of a closed surface), or along the mesh's border.
    std::vector<std::array<unsigned char, 3> > flags = borders;
    std::vector<Index> drawn;
    for(std::size_t f = 0; f < nf; ++f)
    {
      if(!draw[f])
        continue;
      drawn.push_back(Index(f));
      for(int k = 0; k < 3; ++k)
      {
        const Index g = m.across[f][std::size_t(k)];
        if(g == no_index || (facing[f] < 0) != (facing[g] < 0))
          flags[f][std::size_t(k)] |= outline_side;
      }
    }
    Drawn_view view;
    view.frame = frame;
    std::vector<char> split;
    view.polygons = back_to_front(triangles, drawn, flags, split);
    colour_and_group(triangles, in.patch_of, colours, view);
    Piece_visibility seen;
    view.labels = place_labels(raster, in.patch_of, result.piece_numbers, frame.left, frame.top,
                               frame.left + frame.width, frame.top + frame.height, seen);

    Assembly_map_view_report report;
    report.name = frame.view.name;
    for(std::size_t p = 0; p < in.number_of_patches; ++p)
      if(seen.samples[p] > 0)
      {
        ++report.number_of_visible_pieces;
        seen_anywhere[p] = 1;
      }
    for(const Map_label& label : view.labels)
      labelled[label.patch] = 1;
    report.number_of_drawn_polygons = view.polygons.size();
    for(char s : split)
      report.number_of_split_faces += std::size_t(s);
    result.views.push_back(report);
    views.push_back(std::move(view));
    raster.depth.clear(); // only the raster's geometry and `seen` are needed from now on
    raster.face.clear();
    rasters.push_back(std::move(raster));
    visibility.push_back(std::move(seen));
  }

  // The pieces seen but not numbered: beside the model, on the view that shows most of them (or
  // the next one, if there is no room there).
  for(std::size_t p = 0; p < in.number_of_patches; ++p)
  {
    if(labelled[p] || !seen_anywhere[p])
      continue;
    std::vector<std::size_t> by_size;
    for(std::size_t k = 0; k < views.size(); ++k)
      if(visibility[k].largest[p] > 0)
        by_size.push_back(k);
    std::sort(by_size.begin(), by_size.end(),
              [&](std::size_t a, std::size_t b) { return visibility[a].largest[p] > visibility[b].largest[p]; });
    for(std::size_t k : by_size)
    {
      const View_frame& f = views[k].frame;
      if(place_leader_label(rasters[k], visibility[k], p, result.piece_numbers[p], f.left, f.top, f.left + f.width,
                            f.top + f.height, views[k].labels))
      {
        labelled[p] = 1;
        break;
      }
    }
  }
  for(std::size_t k = 0; k < views.size(); ++k)
    result.views[k].number_of_labels = views[k].labels.size();

  for(std::size_t p = 0; p < in.number_of_patches; ++p)
  {
    if(!has_faces[p])
      continue;
    if(labelled[p])
      ++result.number_of_labelled_pieces;
    else if(seen_anywhere[p])
      result.visible_pieces_without_label.push_back(p);
    else
      result.hidden_pieces.push_back(p);
  }
  result.page_width = page.width;
  result.page_height = page.height;
  std::string error;
  if(!write_assembly_map_svg(page, views, result.number_of_pieces, filename, error))
    return Developable_common::refuse(result, Assembly_map_status::WRITE_FAILED, error);
  return true;
}

} // namespace Cut_pattern
} // namespace internal
} // namespace Polygon_mesh_processing
} // namespace CGAL

#include <CGAL/Polygon_mesh_processing/internal/Developable_common/compiled_linkage_end.h>

#endif // CGAL_POLYGON_MESH_PROCESSING_INTERNAL_CUT_PATTERN_ASSEMBLY_MAP_STEPS_H
