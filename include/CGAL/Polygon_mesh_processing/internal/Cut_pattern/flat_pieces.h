// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Reads the flat pieces back from the mesh: per patch, its outline as one closed polygon of the
// per-corner flat positions (the halfedge map filled by unfold_developable_patches()), and for each
// side of the outline the edge of the mesh it comes from and the patch on the other side. That
// edge is what pairs the two sides of a seam, so that both get the same mark.
//
// The outline is walked on the mesh, not rebuilt from the flat triangles: a halfedge is on the
// outline of its face's patch where the other side is the mesh border, another patch, or a seam
// cut inside the patch; the next one turns around the target vertex through the patch's own faces.
// For a disk this gives its one border loop, counterclockwise like the faces.

#ifndef CGAL_POLYGON_MESH_PROCESSING_INTERNAL_CUT_PATTERN_FLAT_PIECES_H
#define CGAL_POLYGON_MESH_PROCESSING_INTERNAL_CUT_PATTERN_FLAT_PIECES_H

#include <CGAL/Polygon_mesh_processing/internal/Cut_pattern/cut_pattern_data.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_2_algorithms.h>

#include <boost/graph/graph_traits.hpp>

#include <cmath>
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

namespace CGAL {
namespace Polygon_mesh_processing {
namespace internal {
namespace Cut_pattern {

constexpr std::size_t no_patch = (std::numeric_limits<std::size_t>::max)();

struct Flat_piece
{
  std::size_t patch = 0;
  Polyline_2d outline;                    // closed, counterclockwise
  std::vector<std::size_t> side_edge;     // per outline side i (from vertex i to i+1): the mesh edge
  std::vector<std::size_t> side_neighbor; // per side: the patch across it, or no_patch on the mesh border
  double area_3d = 0;
};

inline bool is_simple_polygon(const Polyline_2d& polygon)
{
  typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
  std::vector<K::Point_2> points;
  points.reserve(polygon.size());
  for(const Point_2d& p : polygon)
    points.emplace_back(p[0], p[1]);
  return points.size() >= 3 && CGAL::is_simple_2(points.begin(), points.end(), K());
}

// Fills one Flat_piece per patch id in [0, number_of_patches) that has faces, in patch order.
// `scale` converts mesh units to pattern units. Returns false with `error` naming the patch when a
// patch's outline is not one closed loop, or a flat position is not finite.
template <typename TriangleMesh, typename FacePatch, typename HalfedgeUVMap, typename SeamMap,
          typename VertexPointMap, typename EdgeIndex>
bool extract_flat_pieces(const TriangleMesh& tmesh, const FacePatch& patch_of_face,
                         const HalfedgeUVMap& uv, const SeamMap& seams, const VertexPointMap& vpm,
                         const EdgeIndex& edge_index, std::size_t number_of_patches, double scale,
                         std::vector<Flat_piece>& pieces, std::string& error)
{
  typedef boost::graph_traits<TriangleMesh> GT;
  typedef typename GT::halfedge_descriptor halfedge_descriptor;

  auto patch_across = [&](halfedge_descriptor h) -> std::size_t {
    const halfedge_descriptor o = opposite(h, tmesh);
    return is_border(o, tmesh) ? no_patch : patch_of_face(face(o, tmesh));
  };
  auto on_outline = [&](halfedge_descriptor h) {
    const std::size_t p = patch_of_face(face(h, tmesh));
    return patch_across(h) != p || get(seams, edge(h, tmesh));
  };
  auto flat = [&](halfedge_descriptor h) -> Point_2d {
    const auto q = get(uv, h);
    return { scale * CGAL::to_double(q.x()), scale * CGAL::to_double(q.y()) };
  };

  std::vector<std::vector<halfedge_descriptor> > outline_halfedges(number_of_patches);
  std::vector<double> area_3d(number_of_patches, 0.);
  std::vector<char> has_faces(number_of_patches, 0);
  for(auto f : faces(tmesh))
  {
    const std::size_t p = patch_of_face(f);
    has_faces[p] = 1;
    const halfedge_descriptor h = halfedge(f, tmesh);
    const auto a = get(vpm, source(h, tmesh)), b = get(vpm, target(h, tmesh)),
               c = get(vpm, target(next(h, tmesh), tmesh));
    const double ux = CGAL::to_double(b.x()) - CGAL::to_double(a.x()), uy = CGAL::to_double(b.y()) - CGAL::to_double(a.y()),
                 uz = CGAL::to_double(b.z()) - CGAL::to_double(a.z()), vx = CGAL::to_double(c.x()) - CGAL::to_double(a.x()),
                 vy = CGAL::to_double(c.y()) - CGAL::to_double(a.y()), vz = CGAL::to_double(c.z()) - CGAL::to_double(a.z());
    const double cx = uy * vz - uz * vy, cy = uz * vx - ux * vz, cz = ux * vy - uy * vx;
    area_3d[p] += scale * scale * 0.5 * std::sqrt(cx * cx + cy * cy + cz * cz);
    for(halfedge_descriptor g : CGAL::halfedges_around_face(h, tmesh))
      if(on_outline(g))
        outline_halfedges[p].push_back(g);
  }

  pieces.clear();
  for(std::size_t p = 0; p < number_of_patches; ++p)
  {
    if(!has_faces[p])
      continue;
    const std::vector<halfedge_descriptor>& border = outline_halfedges[p];
    if(border.empty())
    {
      error = "patch " + std::to_string(p) + " has no outline (a closed surface must be cut by seams)";
      return false;
    }
    Flat_piece piece;
    piece.patch = p;
    piece.area_3d = area_3d[p];
    // Walk the loop from the first outline halfedge; each step turns around the target through
    // the patch's faces until it meets the next outline halfedge.
    const halfedge_descriptor start = border.front();
    halfedge_descriptor h = start;
    do
    {
      const Point_2d q = flat(h);
      if(!std::isfinite(q[0]) || !std::isfinite(q[1]))
      {
        error = "patch " + std::to_string(p) + " has a flat position that is not finite";
        return false;
      }
      piece.outline.push_back(q);
      halfedge_descriptor g = next(h, tmesh);
      std::size_t turns = 0;
      while(!on_outline(g))
      {
        g = next(opposite(g, tmesh), tmesh);
        if(++turns > border.size() + num_halfedges(tmesh))
          break;
      }
      h = g; // side i runs from target(h_i) to target(h_{i+1}): it is h_{i+1}
      piece.side_edge.push_back(get(edge_index, edge(h, tmesh)));
      piece.side_neighbor.push_back(patch_across(h));
    } while(h != start && piece.outline.size() <= border.size());
    if(h != start || piece.outline.size() != border.size())
    {
      error = "the outline of patch " + std::to_string(p) +
              " is not one closed loop (the patch is not a topological disk; "
              "unfold_developable_patches() reports is_disk)";
      return false;
    }
    pieces.push_back(std::move(piece));
  }
  return true;
}

} // namespace Cut_pattern
} // namespace internal
} // namespace Polygon_mesh_processing
} // namespace CGAL

#endif // CGAL_POLYGON_MESH_PROCESSING_INTERNAL_CUT_PATTERN_FLAT_PIECES_H
