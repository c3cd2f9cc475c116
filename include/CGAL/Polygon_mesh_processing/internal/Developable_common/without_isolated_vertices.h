// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// A read-only view of a halfedge graph without its isolated vertices (vertices without incident
// halfedge), so that CGAL::is_valid_polygon_mesh() can check the rest of a mesh that has some.
// CGAL 5.5 counts an isolated vertex as invalid, CGAL 6 does not; the package ignores such vertices
// (they keep their point), so the view gives the same answer with both. Every other function is
// the graph's own: the view changes what vertices() lists and nothing else. A halfedge that still
// points to a hidden vertex is caught by CGAL's count of the halfedges around the listed vertices.

#ifndef CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_COMMON_WITHOUT_ISOLATED_VERTICES_H
#define CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_COMMON_WITHOUT_ISOLATED_VERTICES_H

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/Iterator_range.h>

#include <boost/graph/graph_traits.hpp>
#include <boost/iterator/filter_iterator.hpp>

#include <cstddef>

namespace CGAL {
namespace Polygon_mesh_processing {
namespace internal {
namespace Developable_common {

template <typename Graph>
struct Without_isolated_vertices
{
  explicit Without_isolated_vertices(const Graph& viewed) : graph(viewed) {}
  const Graph& graph;
};

template <typename Graph>
struct Has_incident_halfedge
{
  const Graph* graph = nullptr; // default-constructible, as filter_iterator needs
  bool operator()(typename boost::graph_traits<Graph>::vertex_descriptor v) const
  {
    return halfedge(v, *graph) != boost::graph_traits<Graph>::null_halfedge();
  }
};

} // namespace Developable_common
} // namespace internal
} // namespace Polygon_mesh_processing
} // namespace CGAL

namespace boost {

template <typename Graph>
struct graph_traits<CGAL::Polygon_mesh_processing::internal::Developable_common::
                      Without_isolated_vertices<Graph> >
  : public graph_traits<Graph>
{
  typedef boost::filter_iterator<
    CGAL::Polygon_mesh_processing::internal::Developable_common::Has_incident_halfedge<Graph>,
    typename graph_traits<Graph>::vertex_iterator> vertex_iterator;
};

} // namespace boost

namespace CGAL {
namespace Polygon_mesh_processing {
namespace internal {
namespace Developable_common {

template <typename Graph>
CGAL::Iterator_range<typename boost::graph_traits<Without_isolated_vertices<Graph> >::vertex_iterator>
vertices(const Without_isolated_vertices<Graph>& view)
{
  typedef typename boost::graph_traits<Without_isolated_vertices<Graph> >::vertex_iterator Iterator;
  const Has_incident_halfedge<Graph> keep{ &view.graph };
  const auto all = vertices(view.graph);
  return CGAL::make_range(Iterator(keep, all.begin(), all.end()), Iterator(keep, all.end(), all.end()));
}

template <typename Graph>
auto halfedges(const Without_isolated_vertices<Graph>& view) { return halfedges(view.graph); }
template <typename Graph>
auto edges(const Without_isolated_vertices<Graph>& view) { return edges(view.graph); }
template <typename Graph>
auto faces(const Without_isolated_vertices<Graph>& view) { return faces(view.graph); }

#define CGAL_DEVELOPABLE_COMMON_FORWARD_TO_GRAPH(function, descriptor)                                      \
  template <typename Graph>                                                                        \
  auto function(typename boost::graph_traits<Graph>::descriptor d,                                 \
                const Without_isolated_vertices<Graph>& view)                                      \
  {                                                                                                \
    return function(d, view.graph);                                                                \
  }
CGAL_DEVELOPABLE_COMMON_FORWARD_TO_GRAPH(next, halfedge_descriptor)
CGAL_DEVELOPABLE_COMMON_FORWARD_TO_GRAPH(prev, halfedge_descriptor)
CGAL_DEVELOPABLE_COMMON_FORWARD_TO_GRAPH(opposite, halfedge_descriptor)
CGAL_DEVELOPABLE_COMMON_FORWARD_TO_GRAPH(target, halfedge_descriptor)
CGAL_DEVELOPABLE_COMMON_FORWARD_TO_GRAPH(source, halfedge_descriptor)
CGAL_DEVELOPABLE_COMMON_FORWARD_TO_GRAPH(edge, halfedge_descriptor)
CGAL_DEVELOPABLE_COMMON_FORWARD_TO_GRAPH(face, halfedge_descriptor)
CGAL_DEVELOPABLE_COMMON_FORWARD_TO_GRAPH(halfedge, vertex_descriptor)
CGAL_DEVELOPABLE_COMMON_FORWARD_TO_GRAPH(halfedge, edge_descriptor)
CGAL_DEVELOPABLE_COMMON_FORWARD_TO_GRAPH(halfedge, face_descriptor)
#undef CGAL_DEVELOPABLE_COMMON_FORWARD_TO_GRAPH

// CGAL::is_valid_polygon_mesh() on the mesh without its isolated vertices.
template <typename PolygonMesh>
bool is_valid_polygon_mesh_but_isolated_vertices(const PolygonMesh& pmesh)
{
  return CGAL::is_valid_polygon_mesh(Without_isolated_vertices<PolygonMesh>(pmesh));
}

} // namespace Developable_common
} // namespace internal
} // namespace Polygon_mesh_processing
} // namespace CGAL

#endif // CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_COMMON_WITHOUT_ISOLATED_VERTICES_H
