// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Lays one patch flat and measures it (patch_layout.h).
//
// Two layouts, the first that holds the strain bound wins:
// - the isometric layout unfolds the triangles one by one across the edges of a breadth-first
//   tree, each with its exact 3D shape. It is exact (strain at rounding level) on a patch whose
//   inner vertices have no angle defect, as a developable surface has, and costs one pass;
// - its as-rigid-as-possible refinement (rigid_layout_refinement.h), which spreads the misfit of
//   the angle defects left inside a patch over all its edges instead of leaving it on the edges
//   that close the tree, at the cost of a sparse solve per iteration.

#ifndef CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_PATCHES_PATCH_LAYOUT_BUILDER_H
#define CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_PATCHES_PATCH_LAYOUT_BUILDER_H

#include <CGAL/Polygon_mesh_processing/internal/Developable_common/flat_polygon.h>
#include <CGAL/Polygon_mesh_processing/internal/Developable_patches/patch_input.h>
#include <CGAL/Polygon_mesh_processing/internal/Developable_patches/patch_layout.h>
#include <CGAL/Polygon_mesh_processing/internal/Developable_patches/patch_outline.h>
#include <CGAL/Polygon_mesh_processing/internal/Developable_patches/rigid_layout_refinement.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Polygon_mesh_processing {
namespace internal {
namespace Developable_patches {

class Patch_layout_builder
{
public:
  Patch_layout_builder(const Patch_input& input, double maximum_edge_strain)
    : m_input(input), m_maximum_edge_strain(maximum_edge_strain)
  {}

  // Lays out the faces `patch_faces` and measures the result. The layout depends on the set of
  // faces only (not on their order), so that segmentation and unfolding find the same one.
  void lay_out(const std::vector<Index>& patch_faces, Patch_layout& layout) const
  {
    layout = Patch_layout();
    number_locally(m_input, patch_faces, layout);
    trace_outline(m_input, layout, layout.outline);
    Patch_measures& m = layout.measures;
    m.number_of_faces = layout.faces.size();
    m.area = layout.outline.area;
    m.outline_length = layout.outline.length;
    m.number_of_edges = layout.outline.number_of_edges;
    m.is_disk = layout.outline.is_disk;
    // Not a disk (a user's patch): no layout can be exact; the isometric one is reported.
    lay_out_isometrically(layout);
    measure_layout(layout);
    if(!layout.measures.is_disk || layout.measures.makeable(m_maximum_edge_strain) || !has_inner_vertex(layout))
      return;

    Patch_layout arap = layout;
    if(refine_as_rigidly_as_possible(arap))
    {
      measure_layout(arap);
      const bool arap_makeable = arap.measures.makeable(m_maximum_edge_strain);
      if(arap_makeable || (!layout.measures.makeable(m_maximum_edge_strain) &&
                           arap.measures.max_edge_strain < layout.measures.max_edge_strain))
        layout = std::move(arap);
    }
  }

private:
  static bool has_inner_vertex(const Patch_layout& layout)
  {
    return layout.vertices.size() > layout.outline.sides.size();
  }

  // Breadth-first from the first face; each new triangle keeps its 3D shape, hinged on the edge
  // it shares with the triangle it is reached from.
  void lay_out_isometrically(Patch_layout& layout) const
  {
    const std::size_t nf = layout.faces.size();

    layout.uv.assign(layout.vertices.size(), Eigen::Vector2d::Zero());
    std::vector<char> placed(layout.vertices.size(), 0), reached(nf, 0);
    std::vector<Index> queue;
    queue.reserve(nf);
    for(std::size_t root = 0; root < nf; ++root) // one tree per component (a user's patch may have several)
    {
      if(reached[root])
        continue;
      const auto& t = layout.corners[root];
      const Index f = layout.faces[root];
      if(!placed[t[0]] && !placed[t[1]])
      {
        const double l01 = (m_input.points[m_input.faces[f][1]] - m_input.points[m_input.faces[f][0]]).norm();
        layout.uv[t[0]] = Eigen::Vector2d::Zero();
        layout.uv[t[1]] = Eigen::Vector2d(l01, 0);
        placed[t[0]] = placed[t[1]] = 1;
      }
      for(int k = 0; k < 3; ++k)
        place_third_vertex(layout, Index(root), k, placed);
      reached[root] = 1;
      queue.assign(1, Index(root));
      for(std::size_t q = 0; q < queue.size(); ++q)
      {
        const Index i = queue[q];
        const Index fi = layout.faces[i];
        for(int k = 0; k < 3; ++k)
        {
          const Index j = layout.across_in_patch(m_input, fi, k);
          if(j == no_index || reached[j])
            continue;
          reached[j] = 1;
          for(int s = 0; s < 3; ++s)
            place_third_vertex(layout, j, s, placed);
          queue.push_back(j);
        }
      }
    }
  }

  // If corners k and k+1 of local face i are placed and corner k+2 is not, places it.
  void place_third_vertex(Patch_layout& layout, Index i, int k, std::vector<char>& placed) const
  {
    const auto& t = layout.corners[i];
    const Index a = t[k], b = t[(k + 1) % 3], c = t[(k + 2) % 3];
    if(!placed[a] || !placed[b] || placed[c])
      return;
    const auto& g = m_input.faces[layout.faces[i]];
    const Eigen::Vector3d A = m_input.points[g[k]], B = m_input.points[g[(k + 1) % 3]], C = m_input.points[g[(k + 2) % 3]];
    const Eigen::Vector3d ab = B - A, ac = C - A;
    const double l = ab.norm();
    Eigen::Vector2d e = layout.uv[b] - layout.uv[a];
    const double el = e.norm();
    if(l > 0 && el > 0)
    {
      e /= el;
      const double along = ab.dot(ac) / l, across = ab.cross(ac).norm() / l;
      layout.uv[c] = layout.uv[a] + along * e + across * Eigen::Vector2d(-e.y(), e.x());
    }
    else
      layout.uv[c] = layout.uv[a] + Eigen::Vector2d(ac.norm(), 0); // degenerate edge: keep the length to a
    placed[c] = 1;
  }

  bool refine_as_rigidly_as_possible(Patch_layout& layout) const
  {
    std::vector<Eigen::Vector3d> points(layout.vertices.size());
    for(std::size_t v = 0; v < points.size(); ++v)
      points[v] = m_input.points[m_input.wedge_vertex[layout.vertices[v]]];
    Patch_layout trial = layout;
    auto good_enough = [&](const std::vector<Eigen::Vector2d>& uv) {
      trial.uv = uv;
      measure_layout(trial);
      return trial.measures.makeable(m_maximum_edge_strain);
    };
    if(!refine_rigidly(points, layout.corners, layout.uv, 100, good_enough))
      return false;
    layout.measures.method = Layout_method::ARAP;
    return true;
  }

  static double twice_signed_area(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c)
  {
    const Eigen::Vector2d u = b - a, w = c - a;
    return u.x() * w.y() - u.y() * w.x();
  }

  void measure_layout(Patch_layout& layout) const
  {
    Patch_measures& m = layout.measures;
    if(m.method == Layout_method::NONE)
      m.method = Layout_method::ISOMETRIC;
    m.unfolded_area = 0;
    m.number_of_flipped_faces = 0;
    // Keyed by the pair of local vertices: a seam inside the patch is two edges of the piece.
    std::vector<std::pair<std::pair<Index, Index>, double> > edge_strains;
    for(std::size_t i = 0; i < layout.faces.size(); ++i)
    {
      const auto& t = layout.corners[i];
      const double twice_area = twice_signed_area(layout.uv[t[0]], layout.uv[t[1]], layout.uv[t[2]]);
      m.unfolded_area += 0.5 * twice_area;
      if(is_flipped(layout.uv[t[0]], layout.uv[t[1]], layout.uv[t[2]], layout.faces[i]))
        ++m.number_of_flipped_faces;
      for(int k = 0; k < 3; ++k)
      {
        const double length_3d = m_input.edge_length[m_input.edge_of[layout.faces[i]][k]];
        if(!(length_3d > 0))
          continue;
        const Index a = t[k], b = t[(k + 1) % 3];
        const double length_2d = (layout.uv[b] - layout.uv[a]).norm();
        edge_strains.emplace_back(std::make_pair((std::min)(a, b), (std::max)(a, b)), std::abs(length_2d / length_3d - 1));
      }
    }
    // An inner edge is seen from its two faces with the same two points: count it once.
    std::sort(edge_strains.begin(), edge_strains.end());
    double sum_of_squares = 0, worst = 0;
    std::size_t count = 0;
    for(std::size_t i = 0; i < edge_strains.size(); ++i)
    {
      if(i > 0 && edge_strains[i].first == edge_strains[i - 1].first)
      {
        worst = (std::max)(worst, edge_strains[i].second);
        continue;
      }
      worst = (std::max)(worst, edge_strains[i].second);
      sum_of_squares += edge_strains[i].second * edge_strains[i].second;
      ++count;
    }
    m.max_edge_strain = std::isfinite(worst) ? worst : std::numeric_limits<double>::infinity();
    m.rms_edge_strain = count > 0 ? std::sqrt(sum_of_squares / double(count)) : 0.;
    m.outline_is_simple = outline_is_simple(layout);
  }

  // Whether a flat triangle is not counterclockwise while its 3D face is a true triangle, both by
  // exact predicates: a floating-point area says "counterclockwise" for a sliver whose flat
  // corners are collinear or turned, and a face of collinear 3D corners has no orientation to keep.
  bool is_flipped(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c, Index face) const
  {
    typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
    if(CGAL::orientation(K::Point_2(a.x(), a.y()), K::Point_2(b.x(), b.y()), K::Point_2(c.x(), c.y())) == CGAL::LEFT_TURN)
      return false;
    const auto& f = m_input.faces[face];
    const auto corner = [&](int k) {
      const Eigen::Vector3d& p = m_input.points[f[k]];
      return K::Point_3(p.x(), p.y(), p.z());
    };
    return !CGAL::collinear(corner(0), corner(1), corner(2));
  }

  // On the border loop traced by trace_outline().
  static bool outline_is_simple(const Patch_layout& layout)
  {
    Developable_common::Polyline_2d polygon;
    polygon.reserve(layout.outline.sides.size());
    for(std::size_t i = 0; i < layout.outline.sides.size(); ++i)
    {
      const Eigen::Vector2d& q = layout.uv[layout.outline.vertex(layout, i)];
      polygon.push_back({ { q.x(), q.y() } });
    }
    return Developable_common::is_simple_polygon(polygon);
  }

  const Patch_input& m_input;
  double m_maximum_edge_strain;
};

} // namespace Developable_patches
} // namespace internal
} // namespace Polygon_mesh_processing
} // namespace CGAL

#endif // CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_PATCHES_PATCH_LAYOUT_BUILDER_H
