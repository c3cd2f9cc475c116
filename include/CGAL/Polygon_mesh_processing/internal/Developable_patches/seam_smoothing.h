// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Seams that read as curves. A seam found along mesh edges zigzags at the scale of the triangles,
// and so does the outline of a flat piece cut there. Two moves straighten it, each proposed here
// and kept by the merging (patch_merging.h) only if every piece still holds its bounds:
// - a tooth, a face whose two sides border the same other patch around a vertex that the other
//   patch surrounds otherwise, changes patch if that vertex is flat (the seam then skips it; a
//   seam vertex that holds curvature stays on the seam);
// - each vertex inside a seam (on exactly two seam edges, between two patches, not on a border,
//   a user seam or a constrained vertex) moves in its tangent plane towards the middle of its two
//   seam neighbours: the 1-D Laplacian smoothing of the seam of Zhao et al. 2022, with each move
//   held within the distance bound of its reference and refused where a face would fold over or
//   become a sliver.

#ifndef CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_PATCHES_SEAM_SMOOTHING_H
#define CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_PATCHES_SEAM_SMOOTHING_H

#include <CGAL/Polygon_mesh_processing/internal/Developable_patches/patch_input.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Polygon_mesh_processing {
namespace internal {
namespace Developable_patches {

// The faces at each vertex: faces_at[offset[v] .. offset[v + 1]).
struct Faces_at_vertices
{
  std::vector<Index> offset, faces_at;

  explicit Faces_at_vertices(const Patch_input& input)
  {
    const std::size_t nv = input.points.size();
    offset.assign(nv + 1, 0);
    for(const auto& t : input.faces)
      for(Index v : t)
        ++offset[v + 1];
    for(std::size_t v = 0; v < nv; ++v)
      offset[v + 1] += offset[v];
    faces_at.resize(offset.back());
    std::vector<Index> next(offset.begin(), offset.end() - 1);
    for(Index f = 0; f < input.faces.size(); ++f)
      for(Index v : input.faces[f])
        faces_at[next[v]++] = f;
  }
};

// Side k of face f is a seam: another patch across, no user seam (user seams stay where they are).
inline bool is_movable_seam(const Patch_input& input, const std::vector<Index>& patch_of, Index f, int k)
{
  const Index g = input.across[f][k];
  return g != no_index && patch_of[g] != patch_of[f] && !input.edge_is_user_seam[input.edge_of[f][k]];
}

// 2 pi minus the angles at v of its faces, on the points of `input`.
inline double angle_defect_at(const Patch_input& input, const Faces_at_vertices& adjacency, Index v)
{
  double angles = 0;
  for(Index c = adjacency.offset[v]; c < adjacency.offset[v + 1]; ++c)
  {
    const auto& t = input.faces[adjacency.faces_at[c]];
    const int k = t[0] == v ? 0 : t[1] == v ? 1 : 2;
    const Eigen::Vector3d a = input.points[t[(k + 1) % 3]] - input.points[v];
    const Eigen::Vector3d b = input.points[t[(k + 2) % 3]] - input.points[v];
    angles += std::atan2(a.cross(b).norm(), a.dot(b));
  }
  return 2 * CGAL_PI - angles;
}

// Moves the teeth of the seams to the patch they stick into, where the vertex that becomes inner is
// within `maximum_angle_defect` already, except faces at a held vertex; returns how many moved. A
// pass looks at every face once, in order (deterministic).
inline std::size_t remove_seam_teeth(const Patch_input& input, const Faces_at_vertices& adjacency,
                                     const std::vector<char>& is_held, double maximum_angle_defect,
                                     std::vector<Index>& patch_of)
{
  std::size_t moved = 0;
  for(Index f = 0; f < input.faces.size(); ++f)
    for(int k = 0; k < 3; ++k)
    {
      const auto& t = input.faces[f];
      if(is_held[t[0]] || is_held[t[1]] || is_held[t[2]])
        break;
      // The corner between sides k and k+2 (both at vertex faces[f][k]).
      const int other = (k + 2) % 3;
      if(!is_movable_seam(input, patch_of, f, k) || !is_movable_seam(input, patch_of, f, other))
        continue;
      const Index into = patch_of[input.across[f][k]];
      if(patch_of[input.across[f][other]] != into)
        continue;
      const Index v = input.faces[f][k];
      if(!input.can_be_interior[v] || std::abs(angle_defect_at(input, adjacency, v)) > maximum_angle_defect)
        continue; // v becomes an inner vertex of `into`: only if it is flat already
      bool surrounded = true; // every other face at v is in `into`
      for(Index c = adjacency.offset[v]; c < adjacency.offset[v + 1] && surrounded; ++c)
        surrounded = adjacency.faces_at[c] == f || patch_of[adjacency.faces_at[c]] == into;
      if(!surrounded)
        continue;
      patch_of[f] = into;
      ++moved;
      break;
    }
  return moved;
}

// Whether v is an inner vertex of a patch: an interior vertex all of whose faces are in one patch.
inline bool is_inner(const Patch_input& input, const Faces_at_vertices& adjacency, const std::vector<Index>& patch_of,
                     Index v)
{
  if(!input.can_be_interior[v] || adjacency.offset[v] == adjacency.offset[v + 1])
    return false;
  const Index p = patch_of[adjacency.faces_at[adjacency.offset[v]]];
  for(Index c = adjacency.offset[v]; c < adjacency.offset[v + 1]; ++c)
    if(patch_of[adjacency.faces_at[c]] != p)
      return false;
  return true;
}

// One round of tangential smoothing of the seam vertices, one vertex after the other in order
// (deterministic). A move is kept if no face at the vertex turns by more than 30 degrees or gets
// an angle under 5 degrees, and no inner vertex next to it gets an |angle defect| above both
// 2 kappa and what it had: the refinement that follows can then bring them back within kappa.
// Returns the number of moves kept.
inline std::size_t smooth_seam_vertices(Patch_input& input, const Faces_at_vertices& adjacency,
                                        const std::vector<Index>& patch_of, const std::vector<Eigen::Vector3d>& reference,
                                        const std::vector<char>& is_held, double maximum_deviation,
                                        double maximum_angle_defect)
{
  const std::size_t nv = input.points.size();
  const double min_sine = std::sin(5. * CGAL_PI / 180.);
  std::vector<Eigen::Vector3d>& points = input.points;
  auto face_holds = [&](Index f, const Eigen::Vector3d& before) {
    const auto& t = input.faces[f];
    const Eigen::Vector3d after = (points[t[1]] - points[t[0]]).cross(points[t[2]] - points[t[0]]);
    if(!(after.dot(before) > std::cos(CGAL_PI / 6) * after.norm() * before.norm()))
      return false;
    for(int k = 0; k < 3; ++k)
    {
      const Eigen::Vector3d a = points[t[(k + 1) % 3]] - points[t[k]], b = points[t[(k + 2) % 3]] - points[t[k]];
      if(!(a.cross(b).norm() >= min_sine * a.norm() * b.norm()))
        return false;
    }
    return true;
  };
  std::size_t moved = 0;
  std::vector<Eigen::Vector3d> normals;
  std::vector<Index> around;
  std::vector<double> defects;
  for(Index v = 0; v < nv; ++v)
  {
    if(is_held[v] || !input.can_be_interior[v])
      continue;
    Index neighbours[2] = { no_index, no_index };
    int seam_sides = 0;
    Index patches[2] = { no_index, no_index };
    bool two_patches = true, on_user_seam = false;
    Eigen::Vector3d normal = Eigen::Vector3d::Zero();
    normals.clear();
    around.clear();
    for(Index c = adjacency.offset[v]; c < adjacency.offset[v + 1]; ++c)
    {
      const Index f = adjacency.faces_at[c];
      const auto& t = input.faces[f];
      normals.push_back((points[t[1]] - points[t[0]]).cross(points[t[2]] - points[t[0]]));
      normal += normals.back();
      const Index p = patch_of[f];
      if(patches[0] == no_index || patches[0] == p)
        patches[0] = p;
      else if(patches[1] == no_index || patches[1] == p)
        patches[1] = p;
      else
        two_patches = false;
      for(int k = 0; k < 3; ++k)
      {
        if(t[k] != v)
          around.push_back(t[k]);
        if(t[k] != v && t[(k + 1) % 3] != v)
          continue;
        on_user_seam = on_user_seam || input.edge_is_user_seam[input.edge_of[f][k]];
        // Each seam edge is seen from its two faces: count it from the face with the smaller id.
        if(is_movable_seam(input, patch_of, f, k) && f < input.across[f][k])
        {
          const Index w = t[k] == v ? t[(k + 1) % 3] : t[k];
          if(seam_sides < 2)
            neighbours[seam_sides] = w;
          ++seam_sides;
        }
      }
    }
    if(seam_sides != 2 || !two_patches || on_user_seam || !(normal.norm() > 0))
      continue;
    normal.normalize();
    Eigen::Vector3d step = 0.5 * (0.5 * (points[neighbours[0]] + points[neighbours[1]]) - points[v]);
    step -= step.dot(normal) * normal;
    // A vertex where its seam wants it already keeps its exact point.
    if(!(step.norm() > 1e-6 * (points[neighbours[0]] - points[neighbours[1]]).norm()))
      continue;
    const Eigen::Vector3d old = points[v], target = old + step;
    if((target - reference[v]).norm() > maximum_deviation && (target - reference[v]).norm() > (old - reference[v]).norm())
      continue;
    std::sort(around.begin(), around.end());
    around.erase(std::unique(around.begin(), around.end()), around.end());
    defects.clear();
    for(Index w : around)
      defects.push_back(is_inner(input, adjacency, patch_of, w) ? std::abs(angle_defect_at(input, adjacency, w)) : -1.);
    bool holds = false;
    for(int halving = 0; halving < 4 && !holds; ++halving)
    {
      points[v] = old + std::ldexp(1., -halving) * step;
      holds = true;
      for(Index c = adjacency.offset[v]; c < adjacency.offset[v + 1] && holds; ++c)
        holds = face_holds(adjacency.faces_at[c], normals[c - adjacency.offset[v]]);
      for(std::size_t i = 0; i < around.size() && holds; ++i)
        holds = defects[i] < 0 ||
                std::abs(angle_defect_at(input, adjacency, around[i])) <= (std::max)(2 * maximum_angle_defect, defects[i]);
    }
    if(holds)
      ++moved;
    else
      points[v] = old;
  }
  return moved;
}

// `held`, and the vertices farther than `rings` rings from the seams: only the neighbours of moved
// seam vertices need to move.
inline std::vector<char> vertices_away_from_seams(const Patch_input& input, const std::vector<Index>& patch_of,
                                                  const std::vector<char>& held, int rings)
{
  const std::size_t nv = input.points.size();
  std::vector<int> ring(nv, -1);
  for(Index f = 0; f < patch_of.size(); ++f)
    for(int k = 0; k < 3; ++k)
      if(is_movable_seam(input, patch_of, f, k))
        ring[input.faces[f][k]] = ring[input.faces[f][(k + 1) % 3]] = 0;
  for(int r = 1; r <= rings; ++r)
    for(const auto& t : input.faces)
      if(ring[t[0]] == r - 1 || ring[t[1]] == r - 1 || ring[t[2]] == r - 1)
        for(Index v : t)
          if(ring[v] < 0)
            ring[v] = r;
  std::vector<char> fixed(held);
  for(Index v = 0; v < nv; ++v)
    if(ring[v] < 0)
      fixed[v] = 1;
  return fixed;
}

} // namespace Developable_patches
} // namespace internal
} // namespace Polygon_mesh_processing
} // namespace CGAL

#endif // CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_PATCHES_SEAM_SMOOTHING_H
