// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The flat copy of a triangle mesh that the package's loops work on, made once through BGL:
// points in double precision, faces as vertex-index triples, the face across each side and the
// edge of each side; and the user's descriptors, to give results back. The approximation, the
// pieces and the cut patterns start from it, so that the loops neither call property maps nor
// walk halfedges.

#ifndef CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_COMMON_INDEXED_TRIANGLE_MESH_H
#define CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_COMMON_INDEXED_TRIANGLE_MESH_H

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/properties.h>
#include <CGAL/Named_function_parameters.h>
#include <CGAL/number_utils.h>

#include <Eigen/Core>

#include <array>
#include <cstddef>
#include <cstdint>
#include <iterator>
#include <string>
#include <type_traits>
#include <vector>

namespace CGAL {
namespace Polygon_mesh_processing {
namespace internal {
namespace Developable_common {

typedef std::uint32_t Index;
constexpr Index no_index = Index(-1);

// Corner k of face f is the target of the user's halfedge `corner_halfedges[f][k]`; side k runs
// from corner k to corner k + 1 (mod 3), along the halfedge after it. Faces are counterclockwise
// seen from the front, as the halfedges go.
struct Indexed_triangle_mesh
{
  std::vector<Eigen::Vector3d> points;       // in the order of vertices(tmesh)
  std::vector<std::array<Index, 3> > faces;  // in the order the caller gives (faces_in_index_order())
  std::vector<std::array<Index, 3> > across; // the face across side k, or no_index on a border
  std::vector<std::array<Index, 3> > edge_of; // the edge of side k, in the order of edges(tmesh)
  std::size_t number_of_edges = 0;

  std::size_t number_of_faces() const { return faces.size(); }
};

// The user's descriptors of the elements of an Indexed_triangle_mesh, by index.
template <typename TriangleMesh>
struct Mesh_descriptors
{
  typedef boost::graph_traits<TriangleMesh> Graph_traits;
  std::vector<typename Graph_traits::vertex_descriptor> vertices;
  std::vector<typename Graph_traits::face_descriptor> faces;
  std::vector<std::array<typename Graph_traits::halfedge_descriptor, 3> > corner_halfedges;
  std::vector<typename Graph_traits::edge_descriptor> edges;
};

// The faces in the order of the user's face index map (named parameter `face_index_map`), or
// else in the order of faces(tmesh). Returns false, with `error`, if the map given is not a
// numbering of the faces from 0 to num_faces - 1 (CGAL's convention), so that no index it gives
// can reach outside the package's arrays.
template <typename TriangleMesh, typename NamedParameters>
bool faces_in_index_order(const TriangleMesh& tmesh, const NamedParameters& np,
                          std::vector<typename boost::graph_traits<TriangleMesh>::face_descriptor>& faces_in_order,
                          std::string& error)
{
  typedef typename boost::graph_traits<TriangleMesh>::face_descriptor face_descriptor;
  typedef typename CGAL::internal_np::Lookup_named_param_def<CGAL::internal_np::face_index_t, NamedParameters,
                                                            CGAL::internal_np::Param_not_found>::type Given;
  faces_in_order.clear();
  if constexpr(std::is_same<Given, CGAL::internal_np::Param_not_found>::value)
  {
    for(face_descriptor f : faces(tmesh))
      faces_in_order.push_back(f);
    return true;
  }
  else
  {
    const Given face_index = parameters::get_parameter(np, CGAL::internal_np::face_index);
    // Counted, not num_faces(tmesh): a Surface_mesh counts its removed faces there too.
    const std::size_t nf = std::size_t(std::distance(faces(tmesh).begin(), faces(tmesh).end()));
    faces_in_order.assign(nf, face_descriptor());
    std::vector<char> seen(nf, 0);
    for(face_descriptor f : faces(tmesh))
    {
      const long long i = static_cast<long long>(get(face_index, f));
      if(i < 0 || std::size_t(i) >= nf || seen[std::size_t(i)])
      {
        error = "named parameter face_index_map does not number the faces from 0 to the number of faces - 1 "
                "(a face has index " + std::to_string(i) + ")";
        return false;
      }
      seen[std::size_t(i)] = 1;
      faces_in_order[std::size_t(i)] = f;
    }
    return true;
  }
}

// Fills `mesh` and `descriptors` from `tmesh`, with the faces in the order of `faces_in_order`
// (every face once). Preconditions: a valid triangle mesh (see mesh_checks.h).
template <typename TriangleMesh, typename VertexPointMap, typename GeomTraits>
void index_triangle_mesh(const TriangleMesh& tmesh, const VertexPointMap& vpm, const GeomTraits& gt,
                         const std::vector<typename boost::graph_traits<TriangleMesh>::face_descriptor>& faces_in_order,
                         Indexed_triangle_mesh& mesh, Mesh_descriptors<TriangleMesh>& descriptors)
{
  typedef boost::graph_traits<TriangleMesh> Graph_traits;
  typedef typename Graph_traits::halfedge_descriptor halfedge_descriptor;

  // Dynamic maps: they work whatever indices the mesh keeps (a Surface_mesh with removed elements
  // not yet collected has gaps in its own).
  auto vertex_index = get(CGAL::dynamic_vertex_property_t<Index>(), tmesh);
  auto edge_index = get(CGAL::dynamic_edge_property_t<Index>(), tmesh);
  auto face_index = get(CGAL::dynamic_face_property_t<Index>(), tmesh);
  const auto x = gt.compute_x_3_object();
  const auto y = gt.compute_y_3_object();
  const auto z = gt.compute_z_3_object();

  mesh = Indexed_triangle_mesh();
  descriptors = Mesh_descriptors<TriangleMesh>();
  mesh.points.reserve(num_vertices(tmesh));
  for(typename Graph_traits::vertex_descriptor v : vertices(tmesh))
  {
    put(vertex_index, v, Index(mesh.points.size()));
    descriptors.vertices.push_back(v);
    const auto p = get(vpm, v);
    mesh.points.emplace_back(CGAL::to_double(x(p)), CGAL::to_double(y(p)), CGAL::to_double(z(p)));
  }
  for(typename Graph_traits::edge_descriptor e : edges(tmesh))
  {
    put(edge_index, e, Index(descriptors.edges.size()));
    descriptors.edges.push_back(e);
  }
  mesh.number_of_edges = descriptors.edges.size();

  descriptors.faces = faces_in_order;
  const std::size_t nf = faces_in_order.size();
  for(std::size_t f = 0; f < nf; ++f)
    put(face_index, faces_in_order[f], Index(f));
  mesh.faces.resize(nf);
  mesh.across.resize(nf);
  mesh.edge_of.resize(nf);
  descriptors.corner_halfedges.resize(nf);
  for(std::size_t f = 0; f < nf; ++f)
  {
    halfedge_descriptor h = prev(halfedge(faces_in_order[f], tmesh), tmesh);
    for(int k = 0; k < 3; ++k, h = next(h, tmesh))
    {
      descriptors.corner_halfedges[f][k] = h;
      mesh.faces[f][k] = get(vertex_index, target(h, tmesh));
      const halfedge_descriptor side = next(h, tmesh);
      mesh.edge_of[f][k] = get(edge_index, edge(side, tmesh));
      const halfedge_descriptor other = opposite(side, tmesh);
      mesh.across[f][k] = is_border(other, tmesh) ? no_index : get(face_index, face(other, tmesh));
    }
  }
}

} // namespace Developable_common
} // namespace internal
} // namespace Polygon_mesh_processing
} // namespace CGAL

#endif // CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_COMMON_INDEXED_TRIANGLE_MESH_H
