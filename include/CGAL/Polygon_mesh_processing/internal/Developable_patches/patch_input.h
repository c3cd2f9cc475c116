// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// What segmentation and unfolding work on: the flat copy of the mesh (Indexed_triangle_mesh) with
// the user's seams, the edge lengths, the angle defect of each vertex that can lie inside a patch,
// and the wedges of faces around a vertex between seams. Built once, so that the growth and the
// layouts neither call property maps nor allocate per face.

#ifndef CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_PATCHES_PATCH_INPUT_H
#define CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_PATCHES_PATCH_INPUT_H

#include <CGAL/Polygon_mesh_processing/internal/Developable_common/angle_defect.h>
#include <CGAL/Polygon_mesh_processing/internal/Developable_common/indexed_triangle_mesh.h>

#include <boost/pending/disjoint_sets.hpp>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>
#include <cmath>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Polygon_mesh_processing {
namespace internal {
namespace Developable_patches {

using Developable_common::Index;
using Developable_common::no_index;

// The mesh's points, faces, faces across and edges (Indexed_triangle_mesh: side k of face f runs
// from corner k to corner k+1), and what the patches need besides.
struct Patch_input : Developable_common::Indexed_triangle_mesh
{
  std::vector<char> edge_is_user_seam;
  std::vector<double> edge_length;
  // Per vertex: the number of incident faces, and whether it may become an interior vertex of a
  // patch (it has a single closed umbrella); the angle defect 2 pi - angle sum of those.
  std::vector<Index> incident_faces;
  std::vector<char> can_be_interior;
  std::vector<double> angle_defect;
  // Wedges: the fans of faces around a vertex between seams (or borders). A patch holds a vertex
  // once per wedge, so that a seam inside a patch (a cylinder opened along a line) cuts it open.
  // corner_wedge[f][k] is the wedge of corner k of face f.
  std::vector<std::array<Index, 3> > corner_wedge;
  std::vector<Index> wedge_vertex;
  std::vector<Index> wedge_faces;
  std::vector<char> wedge_is_closed; // a whole umbrella without seam: can become an inner vertex

  bool side_is_cut(Index f, int k) const { return across[f][k] == no_index || edge_is_user_seam[edge_of[f][k]]; }
  std::size_t number_of_wedges() const { return wedge_vertex.size(); }

  Eigen::Vector3d centroid(Index f) const
  {
    return (points[faces[f][0]] + points[faces[f][1]] + points[faces[f][2]]) / 3.;
  }
  double area(Index f) const
  {
    return 0.5 * (points[faces[f][1]] - points[faces[f][0]]).cross(points[faces[f][2]] - points[faces[f][0]]).norm();
  }
};

inline void make_wedges(Patch_input& input);

// Fills `input` from a valid triangle mesh, with its faces in the order of `faces_in_order`
// (Developable_common::faces_in_index_order()); `descriptors` gives the user's elements back.
template <typename TriangleMesh, typename VertexPointMap, typename GeomTraits, typename EdgeIsUserSeamMap>
void make_patch_input(const TriangleMesh& tmesh, const VertexPointMap& vpm, const GeomTraits& gt,
                      const std::vector<typename boost::graph_traits<TriangleMesh>::face_descriptor>& faces_in_order,
                      const EdgeIsUserSeamMap& user_seams, Patch_input& input,
                      Developable_common::Mesh_descriptors<TriangleMesh>& descriptors)
{
  input = Patch_input();
  Developable_common::index_triangle_mesh(tmesh, vpm, gt, faces_in_order, input, descriptors);
  for(const auto& e : descriptors.edges)
    input.edge_is_user_seam.push_back(get(user_seams, e) ? 1 : 0);
  // Every edge the patches read is the side of a face.
  input.edge_length.assign(input.number_of_edges, 0.);
  for(std::size_t f = 0; f < input.faces.size(); ++f)
    for(int k = 0; k < 3; ++k)
      input.edge_length[input.edge_of[f][k]] = (input.points[input.faces[f][(k + 1) % 3]] - input.points[input.faces[f][k]]).norm();

  const std::size_t nv = input.points.size();
  input.incident_faces.assign(nv, 0);
  input.can_be_interior.assign(nv, 0);
  input.angle_defect.assign(nv, 0.);
  Developable_common::for_each_interior_angle_defect(tmesh, vpm, gt, [&](const auto&, std::size_t i, double defect) {
    input.can_be_interior[i] = 1;
    input.angle_defect[i] = defect;
  });
  for(const auto& t : input.faces)
    for(Index v : t)
      ++input.incident_faces[v];
  make_wedges(input);
}

// Joins the corners at the same vertex across the sides that are not cut.
inline void make_wedges(Patch_input& input)
{
  const std::size_t nf = input.faces.size();
  boost::disjoint_sets_with_storage<> corners(3 * nf);
  std::vector<char> corner_at_cut(3 * nf, 0);
  for(Index f = 0; f < nf; ++f)
    for(int k = 0; k < 3; ++k)
    {
      // Side k joins corners k and k+1 of f to the corners at the same vertices of the face across.
      if(input.side_is_cut(f, k))
      {
        corner_at_cut[3 * f + k] = corner_at_cut[3 * f + (k + 1) % 3] = 1;
        continue;
      }
      const Index g = input.across[f][k];
      for(int end = 0; end < 2; ++end)
      {
        const Index v = input.faces[f][(k + end) % 3];
        for(int j = 0; j < 3; ++j)
          if(input.faces[g][j] == v)
            corners.union_set(3 * f + (k + end) % 3, 3 * g + j);
      }
    }
  // Wedges are numbered in the order of their first corner, whichever corner the union-find
  // keeps as the representative of a set.
  std::vector<Index> wedge_of_root(3 * nf, no_index);
  input.corner_wedge.assign(nf, { no_index, no_index, no_index });
  input.wedge_vertex.clear();
  input.wedge_faces.clear();
  input.wedge_is_closed.clear();
  for(Index f = 0; f < nf; ++f)
    for(int k = 0; k < 3; ++k)
    {
      const std::size_t root = corners.find_set(3 * f + k);
      if(wedge_of_root[root] == no_index)
      {
        wedge_of_root[root] = Index(input.wedge_vertex.size());
        input.wedge_vertex.push_back(input.faces[f][k]);
        input.wedge_faces.push_back(0);
        input.wedge_is_closed.push_back(input.can_be_interior[input.faces[f][k]]);
      }
      const Index w = wedge_of_root[root];
      input.corner_wedge[f][k] = w;
      ++input.wedge_faces[w];
      if(corner_at_cut[3 * f + k])
        input.wedge_is_closed[w] = 0;
    }
  for(std::size_t w = 0; w < input.wedge_vertex.size(); ++w)
    if(input.wedge_faces[w] != input.incident_faces[input.wedge_vertex[w]])
      input.wedge_is_closed[w] = 0;
}

} // namespace Developable_patches
} // namespace internal
} // namespace Polygon_mesh_processing
} // namespace CGAL

#endif // CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_PATCHES_PATCH_INPUT_H
