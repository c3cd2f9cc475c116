// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Lays one patch flat and measures what a maker needs to know: its topology (a disk?), the strain
// of its edges, flipped triangles, and whether its outline is a simple polygon.
//
// Two layouts, the first that holds the strain bound wins:
// - the isometric layout unfolds the triangles one by one across the edges of a breadth-first
//   tree, each with its exact 3D shape. It is exact (strain at rounding level) on a patch whose
//   inner vertices have no angle defect, as a developable surface has, and costs one pass;
// - its as-rigid-as-possible refinement (rigid_layout_refinement.h), which spreads the misfit of
//   the angle defects left inside a patch over all its edges instead of leaving it on the edges
//   that close the tree, at the cost of a sparse solve per iteration.

#ifndef CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_PATCHES_PATCH_LAYOUT_H
#define CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_PATCHES_PATCH_LAYOUT_H

#include <CGAL/Polygon_mesh_processing/internal/Developable_patches/patch_input.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_2_algorithms.h>
#include <CGAL/Polygon_mesh_processing/internal/Developable_patches/rigid_layout_refinement.h>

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
namespace Developable_patches {

enum class Layout_method
{
  NONE,
  ISOMETRIC,
  ARAP
};

struct Patch_measures
{
  std::size_t number_of_faces = 0;
  double area = 0;          // in 3D
  double unfolded_area = 0; // in the plane
  double max_edge_strain = 0;
  double rms_edge_strain = 0;
  std::size_t number_of_flipped_faces = 0;
  bool is_disk = false;
  bool outline_is_simple = false;
  double outline_length = 0; // in 3D
  std::size_t number_of_edges = 0; // of the flat piece: a seam inside the patch counts twice
  Layout_method method = Layout_method::NONE;

  bool makeable(double maximum_edge_strain) const
  {
    return is_disk && outline_is_simple && number_of_flipped_faces == 0 && max_edge_strain <= maximum_edge_strain;
  }
};

// A patch's local numbering: its vertices (wedges: a vertex on a seam inside the patch is there
// once per side), and per face the local indices of its corners.
struct Patch_layout
{
  std::vector<Index> faces;    // global face indices, the first is the root of the layout
  std::vector<Index> vertices; // wedge of each local vertex, in order of first appearance
  std::vector<std::array<Index, 3> > corners;
  std::vector<Eigen::Vector2d> uv; // per local vertex
  Patch_measures measures;
};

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
    layout.faces = patch_faces;
    order_from_middle(layout.faces);
    number_locally(layout);
    // (global face, local index), sorted: the patch's faces, looked up by binary search.
    std::vector<std::pair<Index, Index> > local_faces(layout.faces.size());
    for(std::size_t i = 0; i < layout.faces.size(); ++i)
      local_faces[i] = { layout.faces[i], Index(i) };
    std::sort(local_faces.begin(), local_faces.end());
    auto local_of = [&](Index f) {
      const auto it = std::lower_bound(local_faces.begin(), local_faces.end(), std::make_pair(f, Index(0)));
      return it != local_faces.end() && it->first == f ? it->second : no_index;
    };
    // The local index of the face across side k of face f, or no_index if that side is cut (a
    // border, a seam) or leads out of the patch.
    auto across_in_patch = [&](Index f, int k) { return m_input.side_is_cut(f, k) ? no_index : local_of(m_input.across[f][k]); };

    std::vector<Index> outline; // local vertices, in order
    measure_topology(layout, across_in_patch, outline);
    // Not a disk (a user's patch): no layout can be exact; the isometric one is reported.
    lay_out_isometrically(layout, across_in_patch);
    measure_layout(layout, outline);
    if(!layout.measures.is_disk || layout.measures.makeable(m_maximum_edge_strain) ||
       !has_inner_vertex(layout, outline))
      return;

    Patch_layout arap = layout;
    if(refine_as_rigidly_as_possible(arap, outline))
    {
      measure_layout(arap, outline);
      const bool arap_makeable = arap.measures.makeable(m_maximum_edge_strain);
      if(arap_makeable || (!layout.measures.makeable(m_maximum_edge_strain) &&
                           arap.measures.max_edge_strain < layout.measures.max_edge_strain))
        layout = std::move(arap);
    }
  }

private:
  // Sorted, then the face nearest the middle of the patch first: the breadth-first layout starts
  // there, so that its paths (and their rounding) stay short.
  void order_from_middle(std::vector<Index>& faces) const
  {
    std::sort(faces.begin(), faces.end());
    Eigen::Vector3d middle = Eigen::Vector3d::Zero();
    for(Index f : faces)
      middle += m_input.centroid(f);
    middle /= double(faces.size());
    std::size_t root = 0;
    double nearest = std::numeric_limits<double>::infinity();
    for(std::size_t i = 0; i < faces.size(); ++i)
    {
      const double d = (m_input.centroid(faces[i]) - middle).squaredNorm();
      if(d < nearest)
      {
        nearest = d;
        root = i;
      }
    }
    std::rotate(faces.begin(), faces.begin() + std::ptrdiff_t(root), faces.begin() + std::ptrdiff_t(root) + 1);
  }

  // Local vertices in order of first appearance in the faces (not by wedge number), so that the
  // numbering, and the layout, depend only on the patch: the wedges of a disk are the same whether
  // the other patches' seams are known (unfolding) or not (segmentation).
  void number_locally(Patch_layout& layout) const
  {
    std::vector<std::pair<Index, Index> > first_seen; // (wedge, first corner position)
    for(std::size_t i = 0; i < layout.faces.size(); ++i)
      for(int k = 0; k < 3; ++k)
        first_seen.emplace_back(m_input.corner_wedge[layout.faces[i]][k], Index(3 * i + k));
    std::sort(first_seen.begin(), first_seen.end());
    first_seen.erase(std::unique(first_seen.begin(), first_seen.end(),
                                 [](const std::pair<Index, Index>& a, const std::pair<Index, Index>& b) { return a.first == b.first; }),
                     first_seen.end());
    std::vector<std::pair<Index, Index> > by_position(first_seen.size());
    for(std::size_t j = 0; j < first_seen.size(); ++j)
      by_position[j] = { first_seen[j].second, first_seen[j].first };
    std::sort(by_position.begin(), by_position.end());
    layout.vertices.resize(by_position.size());
    std::vector<std::pair<Index, Index> > local_of_wedge(by_position.size());
    for(std::size_t j = 0; j < by_position.size(); ++j)
    {
      layout.vertices[j] = by_position[j].second;
      local_of_wedge[j] = { by_position[j].second, Index(j) };
    }
    std::sort(local_of_wedge.begin(), local_of_wedge.end());
    layout.corners.resize(layout.faces.size());
    for(std::size_t i = 0; i < layout.faces.size(); ++i)
      for(int k = 0; k < 3; ++k)
      {
        const Index w = m_input.corner_wedge[layout.faces[i]][k];
        layout.corners[i][k] = std::lower_bound(local_of_wedge.begin(), local_of_wedge.end(),
                                                std::make_pair(w, Index(0)))->second;
      }
  }

  // A disk: connected through its inner edges, V - E + F = 1, and one border loop that passes
  // each of its vertices once.
  template <typename AcrossInPatch>
  void measure_topology(Patch_layout& layout, const AcrossInPatch& across_in_patch, std::vector<Index>& outline) const
  {
    Patch_measures& m = layout.measures;
    m.number_of_faces = layout.faces.size();
    const std::size_t nv = layout.vertices.size();
    std::vector<Index> next_on_border(nv, no_index);
    bool border_vertex_twice = false;
    std::size_t border_edges = 0, inner_sides = 0;
    for(std::size_t i = 0; i < layout.faces.size(); ++i)
    {
      const Index f = layout.faces[i];
      m.area += m_input.area(f);
      for(int k = 0; k < 3; ++k)
      {
        if(across_in_patch(f, k) != no_index)
        {
          ++inner_sides;
          continue;
        }
        ++border_edges;
        m.outline_length += m_input.edge_length[m_input.edge_of[f][k]];
        const Index from = layout.corners[i][k];
        if(next_on_border[from] != no_index)
          border_vertex_twice = true;
        next_on_border[from] = layout.corners[i][(k + 1) % 3];
      }
    }
    const std::size_t ne = border_edges + inner_sides / 2;
    const bool euler_disk = nv + layout.faces.size() == ne + 1;

    outline.clear();
    if(border_edges > 0 && !border_vertex_twice)
    {
      Index start = no_index;
      for(Index v = 0; v < nv && start == no_index; ++v)
        if(next_on_border[v] != no_index)
          start = v;
      Index v = start;
      do
      {
        outline.push_back(v);
        v = next_on_border[v];
      } while(v != no_index && v != start && outline.size() <= border_edges);
      if(v != start)
        outline.clear();
    }
    const bool one_loop = !outline.empty() && outline.size() == border_edges;
    m.number_of_edges = ne;
    m.is_disk = euler_disk && one_loop && connected(layout, across_in_patch);
  }

  template <typename AcrossInPatch>
  bool connected(const Patch_layout& layout, const AcrossInPatch& across_in_patch) const
  {
    std::vector<Index> reached{ 0 }; // local indices
    std::vector<char> seen(layout.faces.size(), 0);
    seen[0] = 1;
    for(std::size_t i = 0; i < reached.size(); ++i)
      for(int k = 0; k < 3; ++k)
      {
        const Index j = across_in_patch(layout.faces[reached[i]], k);
        if(j != no_index && !seen[j])
        {
          seen[j] = 1;
          reached.push_back(j);
        }
      }
    return reached.size() == layout.faces.size();
  }

  bool has_inner_vertex(const Patch_layout& layout, const std::vector<Index>& outline) const
  {
    return layout.vertices.size() > outline.size();
  }

  // Breadth-first from the first face; each new triangle keeps its 3D shape, hinged on the edge
  // it shares with the triangle it is reached from.
  template <typename AcrossInPatch>
  void lay_out_isometrically(Patch_layout& layout, const AcrossInPatch& across_in_patch) const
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
          const Index j = across_in_patch(fi, k);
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

  bool refine_as_rigidly_as_possible(Patch_layout& layout, const std::vector<Index>& outline) const
  {
    std::vector<Eigen::Vector3d> points(layout.vertices.size());
    for(std::size_t v = 0; v < points.size(); ++v)
      points[v] = m_input.points[m_input.wedge_vertex[layout.vertices[v]]];
    Patch_layout trial = layout;
    auto good_enough = [&](const std::vector<Eigen::Vector2d>& uv) {
      trial.uv = uv;
      measure_layout(trial, outline);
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

  void measure_layout(Patch_layout& layout, const std::vector<Index>& outline) const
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
      if(!(twice_area > 0) && m_input.area(layout.faces[i]) > 0)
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
    m.outline_is_simple = outline_is_simple(layout, outline);
  }

  // CGAL's test with exact predicates, on the border loop traced by measure_topology().
  static bool outline_is_simple(const Patch_layout& layout, const std::vector<Index>& outline)
  {
    typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
    if(outline.size() < 3)
      return false;
    std::vector<Kernel::Point_2> polygon;
    polygon.reserve(outline.size());
    for(Index v : outline)
      polygon.emplace_back(layout.uv[v].x(), layout.uv[v].y());
    return CGAL::is_simple_2(polygon.begin(), polygon.end(), Kernel());
  }

  const Patch_input& m_input;
  double m_maximum_edge_strain;
};

} // namespace Developable_patches
} // namespace internal
} // namespace Polygon_mesh_processing
} // namespace CGAL

#endif // CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_PATCHES_PATCH_LAYOUT_H
