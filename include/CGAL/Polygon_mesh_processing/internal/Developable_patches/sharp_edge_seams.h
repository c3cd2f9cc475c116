// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The sharp edges of a mesh as user seams (named parameter `sharp_edge_angle`): a mechanical part
// is made of its faces, and its sharp edges are where its sheets are cut apart.

#ifndef CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_PATCHES_SHARP_EDGE_SEAMS_H
#define CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_PATCHES_SHARP_EDGE_SEAMS_H

#include <CGAL/Polygon_mesh_processing/internal/Developable_common/named_parameter_tags.h>
#include <CGAL/Polygon_mesh_processing/internal/Developable_patches/patch_input.h>

#include <CGAL/Polygon_mesh_processing/detect_features.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/Named_function_parameters.h>

#include <boost/property_map/property_map.hpp>

#include <cmath>
#include <map>
#include <string>

namespace CGAL {
namespace Polygon_mesh_processing {
namespace internal {
namespace Developable_patches {

// The named parameter `sharp_edge_angle` in degrees, or 0 if not given. Returns false, with
// `error`, if it is given and not in (0, 180).
template <typename NamedParameters>
bool sharp_edge_angle(const NamedParameters& np, double& angle, std::string& error)
{
  namespace np_tags = Developable_common::internal_np;
  angle = parameters::choose_parameter(parameters::get_parameter(np, np_tags::sharp_edge_angle), 0.);
  if(parameters::is_default_parameter<NamedParameters, np_tags::sharp_edge_angle_t>::value)
    return true;
  if(angle > 0 && angle < 180)
    return true;
  error = "named parameter sharp_edge_angle must be in (0, 180) degrees, got " + std::to_string(angle);
  return false;
}

// Makes the edges whose faces' normals differ by more than `angle` degrees (CGAL's
// detect_sharp_edges()) user seams of `input`, whose wedges then follow them. Nothing if `angle`
// is 0.
template <typename TriangleMesh, typename VertexPointMap, typename GeomTraits>
void add_sharp_edge_seams(const TriangleMesh& tmesh, const VertexPointMap& vpm, const GeomTraits& gt, double angle,
                          const Developable_common::Mesh_descriptors<TriangleMesh>& descriptors, Patch_input& input)
{
  if(!(angle > 0))
    return;
  typedef typename boost::graph_traits<TriangleMesh>::edge_descriptor edge_descriptor;
  std::map<edge_descriptor, bool> sharp;
  for(const edge_descriptor& e : descriptors.edges)
    sharp[e] = false;
  boost::associative_property_map<std::map<edge_descriptor, bool> > sharp_map(sharp);
  detect_sharp_edges(tmesh, angle, sharp_map, parameters::vertex_point_map(vpm).geom_traits(gt));
  for(std::size_t e = 0; e < descriptors.edges.size(); ++e)
    if(sharp[descriptors.edges[e]])
      input.edge_is_user_seam[e] = 1;
  make_wedges(input);
}

} // namespace Developable_patches
} // namespace internal
} // namespace Polygon_mesh_processing
} // namespace CGAL

#endif // CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_PATCHES_SHARP_EDGE_SEAMS_H
