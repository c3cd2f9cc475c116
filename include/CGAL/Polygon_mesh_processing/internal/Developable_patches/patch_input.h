// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The flat copy of a triangle mesh that segmentation and unfolding work on: positions, faces as
// vertex-index triples, the face across each side, an edge index per side, the user's seams, the
// angle defect of each vertex that can lie inside a patch. Built once through BGL, so that the
// growth and the layouts neither call property maps nor allocate per face.

#ifndef CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_PATCHES_PATCH_INPUT_H
#define CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_PATCHES_PATCH_INPUT_H

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/properties.h>
#include <CGAL/number_utils.h>

#include <Eigen/Core>

#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

namespace CGAL {
namespace Polygon_mesh_processing {
namespace internal {
namespace Developable_patches {

typedef std::uint32_t Index;
constexpr Index no_index = Index(-1);

struct Patch_input
{
  std::vector<Eigen::Vector3d> points;
  std::vector<std::array<Index, 3> > faces; // counterclockwise seen from the front
  // Side k of face f is the edge (faces[f][k], faces[f][(k+1)%3]).
  std::vector<std::array<Index, 3> > across; // the face across side k, or no_index on a border
  std::vector<std::array<Index, 3> > edge_of; // the edge index of side k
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

  std::size_t number_of_faces() const { return faces.size(); }
  std::size_t number_of_edges() const { return edge_length.size(); }

  Eigen::Vector3d centroid(Index f) const
  {
    return (points[faces[f][0]] + points[faces[f][1]] + points[faces[f][2]]) / 3.;
  }
  double area(Index f) const
  {
    return 0.5 * (points[faces[f][1]] - points[faces[f][0]]).cross(points[faces[f][2]] - points[faces[f][0]]).norm();
  }
};

// The angle at `corner` of the triangle (corner, a, b), in [0, pi], by atan2 (accurate for small
// and for nearly flat angles alike).
inline double corner_angle(const Eigen::Vector3d& corner, const Eigen::Vector3d& a, const Eigen::Vector3d& b)
{
  const Eigen::Vector3d u = a - corner, w = b - corner;
  return std::atan2(u.cross(w).norm(), u.dot(w));
}

// Fills `input` from a valid triangle mesh; `faces_in_order`, `halfedges_of_face` (the halfedge
// whose target is corner k of each face) and `edges_in_order` give the user's descriptors back.
inline void make_wedges(Patch_input& input);

// Faces are numbered by `face_index` (values 0 to num_faces - 1, CGAL's convention).
template <typename TriangleMesh, typename VertexPointMap, typename GeomTraits, typename FaceIndexMap,
          typename EdgeIsUserSeamMap>
void make_patch_input(const TriangleMesh& tmesh, const VertexPointMap& vpm, const GeomTraits& gt,
                      const FaceIndexMap& face_index, const EdgeIsUserSeamMap& user_seams, Patch_input& input,
                      std::vector<typename boost::graph_traits<TriangleMesh>::face_descriptor>& faces_in_order,
                      std::vector<std::array<typename boost::graph_traits<TriangleMesh>::halfedge_descriptor, 3> >& halfedges_of_face,
                      std::vector<typename boost::graph_traits<TriangleMesh>::edge_descriptor>& edges_in_order)
{
  typedef boost::graph_traits<TriangleMesh> Graph_traits;
  typedef typename Graph_traits::vertex_descriptor vertex_descriptor;
  typedef typename Graph_traits::halfedge_descriptor halfedge_descriptor;
  typedef typename Graph_traits::edge_descriptor edge_descriptor;
  typedef typename Graph_traits::face_descriptor face_descriptor;

  auto vertex_index = get(CGAL::dynamic_vertex_property_t<Index>(), tmesh);
  auto edge_index = get(CGAL::dynamic_edge_property_t<Index>(), tmesh);
  const auto x = gt.compute_x_3_object();
  const auto y = gt.compute_y_3_object();
  const auto z = gt.compute_z_3_object();

  input = Patch_input();
  for(vertex_descriptor v : vertices(tmesh))
  {
    put(vertex_index, v, Index(input.points.size()));
    const auto p = get(vpm, v);
    input.points.emplace_back(CGAL::to_double(x(p)), CGAL::to_double(y(p)), CGAL::to_double(z(p)));
  }
  faces_in_order.assign(num_faces(tmesh), face_descriptor());
  for(face_descriptor f : faces(tmesh))
    faces_in_order[std::size_t(get(face_index, f))] = f;
  edges_in_order.clear();
  for(edge_descriptor e : edges(tmesh))
  {
    put(edge_index, e, Index(edges_in_order.size()));
    edges_in_order.push_back(e);
    input.edge_is_user_seam.push_back(get(user_seams, e) ? 1 : 0);
    const halfedge_descriptor h = halfedge(e, tmesh);
    input.edge_length.push_back(
      (input.points[get(vertex_index, target(h, tmesh))] - input.points[get(vertex_index, source(h, tmesh))]).norm());
  }

  const std::size_t nf = faces_in_order.size();
  input.faces.resize(nf);
  input.across.resize(nf);
  input.edge_of.resize(nf);
  halfedges_of_face.resize(nf);
  for(std::size_t f = 0; f < nf; ++f)
  {
    // Corner k is the target of the halfedge before side k; side k runs from corner k to k+1.
    halfedge_descriptor h = prev(halfedge(faces_in_order[f], tmesh), tmesh);
    for(int k = 0; k < 3; ++k, h = next(h, tmesh))
    {
      halfedges_of_face[f][k] = h;
      input.faces[f][k] = get(vertex_index, target(h, tmesh));
      const halfedge_descriptor side = next(h, tmesh);
      input.edge_of[f][k] = get(edge_index, edge(side, tmesh));
      const halfedge_descriptor other = opposite(side, tmesh);
      input.across[f][k] = is_border(other, tmesh) ? no_index : Index(get(face_index, face(other, tmesh)));
    }
  }

  // A vertex can lie inside a patch if its faces form one closed umbrella: no border halfedge
  // around it and every halfedge pointing to it met by the walk around it.
  const std::size_t nv = input.points.size();
  input.incident_faces.assign(nv, 0);
  input.can_be_interior.assign(nv, 0);
  input.angle_defect.assign(nv, 0.);
  std::vector<Index> pointing_to(nv, 0);
  for(halfedge_descriptor h : halfedges(tmesh))
    ++pointing_to[get(vertex_index, target(h, tmesh))];
  for(vertex_descriptor v : vertices(tmesh))
  {
    const Index i = get(vertex_index, v);
    if(halfedge(v, tmesh) == Graph_traits::null_halfedge())
      continue;
    Index around = 0;
    bool closed = true;
    double angle_sum = 0;
    for(halfedge_descriptor h : halfedges_around_target(v, tmesh))
    {
      ++around;
      if(is_border(h, tmesh))
      {
        closed = false;
        continue;
      }
      angle_sum += corner_angle(input.points[i], input.points[get(vertex_index, source(h, tmesh))],
                                input.points[get(vertex_index, target(next(h, tmesh), tmesh))]);
    }
    if(closed && around == pointing_to[i])
    {
      input.can_be_interior[i] = 1;
      input.angle_defect[i] = 2 * CGAL_PI - angle_sum;
    }
  }
  for(const auto& t : input.faces)
    for(Index v : t)
      ++input.incident_faces[v];
  make_wedges(input);
}

// Joins the corners at the same vertex across the sides that are not cut.
inline void make_wedges(Patch_input& input)
{
  const std::size_t nf = input.faces.size();
  std::vector<Index> parent(3 * nf);
  for(std::size_t c = 0; c < parent.size(); ++c)
    parent[c] = Index(c);
  auto find = [&](Index c) {
    while(parent[c] != c)
      c = parent[c] = parent[parent[c]];
    return c;
  };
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
          {
            const Index a = find(Index(3 * f + (k + end) % 3)), b = find(Index(3 * g + j));
            if(a != b)
              parent[(std::max)(a, b)] = (std::min)(a, b);
          }
      }
    }
  std::vector<Index> wedge_of_root(3 * nf, no_index);
  input.corner_wedge.assign(nf, { no_index, no_index, no_index });
  input.wedge_vertex.clear();
  input.wedge_faces.clear();
  input.wedge_is_closed.clear();
  for(Index f = 0; f < nf; ++f)
    for(int k = 0; k < 3; ++k)
    {
      const Index root = find(Index(3 * f + k));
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
