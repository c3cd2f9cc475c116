// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// What segment_developable_patches() and unfold_developable_patches() share: the checks of their
// input, the per-patch reports and the totals of the result, and the writing of the layouts into
// the user's per-corner map.

#ifndef CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_PATCHES_PATCH_REPORTS_H
#define CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_PATCHES_PATCH_REPORTS_H

#include <CGAL/Polygon_mesh_processing/Developable_patches_result.h>
#include <CGAL/Polygon_mesh_processing/internal/Developable_common/mesh_checks.h>
#include <CGAL/Polygon_mesh_processing/internal/Developable_common/outcome.h>
#include <CGAL/Polygon_mesh_processing/internal/Developable_patches/patch_input.h>
#include <CGAL/Polygon_mesh_processing/internal/Developable_patches/patch_layout.h>

#include <boost/property_map/property_map.hpp>

#include <cmath>
#include <string>
#include <vector>

namespace CGAL {
namespace Polygon_mesh_processing {
namespace internal {
namespace Developable_patches {

// The strain bound, the mesh (a valid triangle mesh with finite coordinates) and the face index
// map, whose order `faces_in_order` receives.
template <typename TriangleMesh, typename VertexPointMap, typename GeomTraits, typename NamedParameters>
bool check_patch_input(const TriangleMesh& tmesh, const VertexPointMap& vpm, const GeomTraits& gt,
                       double maximum_edge_strain, const NamedParameters& np,
                       std::vector<typename boost::graph_traits<TriangleMesh>::face_descriptor>& faces_in_order,
                       Developable_patches_result& result)
{
  result.maximum_edge_strain = maximum_edge_strain;
  if(!(maximum_edge_strain > 0 && maximum_edge_strain < 1))
    return Developable_common::refuse(result, Developable_patches_status::INVALID_PARAMETER,
                                      "named parameter maximum_edge_strain must be in (0, 1), got " +
                                        std::to_string(maximum_edge_strain));
  if(!Developable_common::check_mesh<Developable_common::Faces_accepted::TRIANGLES>(tmesh, vpm, gt, "mesh", result))
    return false;
  std::string error;
  return Developable_common::faces_in_index_order(tmesh, np, faces_in_order, error) ||
         Developable_common::refuse(result, Developable_patches_status::INVALID_PARAMETER, error);
}

inline Developable_patch_report report_of(const Patch_measures& m, double maximum_edge_strain)
{
  Developable_patch_report r;
  r.number_of_faces = m.number_of_faces;
  r.area = m.area;
  r.unfolded_area = m.unfolded_area;
  r.area_ratio = m.area > 0 ? m.unfolded_area / m.area : 1.;
  r.max_edge_strain = m.max_edge_strain;
  r.rms_edge_strain = m.rms_edge_strain;
  r.number_of_flipped_faces = m.number_of_flipped_faces;
  r.is_disk = m.is_disk;
  r.outline_is_simple = m.outline_is_simple;
  r.outline_length = m.outline_length;
  r.method = m.method == Layout_method::ARAP        ? Patch_unfolding_method::ARAP
             : m.method == Layout_method::ISOMETRIC ? Patch_unfolding_method::ISOMETRIC
                                                    : Patch_unfolding_method::NONE;
  r.within_strain_bound = m.makeable(maximum_edge_strain);
  return r;
}

// The reports in patch order and the totals; `patch_of` gives the patch of every face.
inline void summarize(const Patch_input& input, const std::vector<Patch_layout>& layouts,
                      const std::vector<Index>& patch_of, Developable_patches_result& result)
{
  result.number_of_patches = layouts.size();
  result.patches.clear();
  double area = 0, area_within = 0, squares = 0, edges = 0;
  for(const Patch_layout& layout : layouts)
  {
    result.patches.push_back(report_of(layout.measures, result.maximum_edge_strain));
    const Developable_patch_report& r = result.patches.back();
    area += r.area;
    if(r.within_strain_bound)
      area_within += r.area;
    if(layout.faces.empty())
      continue;
    result.max_edge_strain = (std::max)(result.max_edge_strain, r.max_edge_strain);
    // The rms over all edges from the per-patch rms: weight each by its edge count.
    const double patch_edges = double(layout.measures.number_of_edges);
    squares += r.rms_edge_strain * r.rms_edge_strain * patch_edges;
    edges += patch_edges;
  }
  result.rms_edge_strain = edges > 0 ? std::sqrt(squares / edges) : 0.;
  result.area_share_within_strain_bound = area > 0 ? area_within / area : 1.;
  result.seam_length = 0;
  for(std::size_t f = 0; f < input.number_of_faces(); ++f)
    for(int k = 0; k < 3; ++k)
    {
      const Index g = input.across[f][k];
      if(g != no_index && g > f && (patch_of[g] != patch_of[f] || input.edge_is_user_seam[input.edge_of[f][k]]))
        result.seam_length += input.edge_length[input.edge_of[f][k]];
    }
}

// Writes the patch of every face and whether every edge is a seam (its two faces in different
// patches, or a user seam; not a border).
template <typename Descriptors, typename FacePatchMap, typename EdgeIsSeamMap>
void write_patches_and_seams(const Patch_input& input, const Descriptors& descriptors, const std::vector<Index>& patch_of,
                             FacePatchMap face_patch_map, EdgeIsSeamMap edge_is_seam_map)
{
  typedef typename boost::property_traits<FacePatchMap>::value_type Patch_id;
  for(std::size_t f = 0; f < descriptors.faces.size(); ++f)
    put(face_patch_map, descriptors.faces[f], static_cast<Patch_id>(patch_of[f]));
  std::vector<char> is_seam(descriptors.edges.size(), 0);
  for(std::size_t f = 0; f < input.number_of_faces(); ++f)
    for(int k = 0; k < 3; ++k)
    {
      const Index g = input.across[f][k];
      if(g != no_index && (patch_of[g] != patch_of[f] || input.side_is_cut(Index(f), k)))
        is_seam[input.edge_of[f][k]] = 1;
    }
  for(std::size_t e = 0; e < descriptors.edges.size(); ++e)
    put(edge_is_seam_map, descriptors.edges[e], is_seam[e] != 0);
}

// Corner k of face f is the target of halfedges_of_face[f][k].
template <typename HalfedgeUVMap, typename Point_2, typename Halfedges>
void write_layouts(const std::vector<Patch_layout>& layouts, const Halfedges& halfedges_of_face, HalfedgeUVMap uv_map)
{
  for(const Patch_layout& layout : layouts)
    for(std::size_t i = 0; i < layout.faces.size(); ++i)
      for(int k = 0; k < 3; ++k)
      {
        const Eigen::Vector2d& q = layout.uv[layout.corners[i][k]];
        put(uv_map, halfedges_of_face[layout.faces[i]][k], Point_2(q.x(), q.y()));
      }
}

} // namespace Developable_patches
} // namespace internal
} // namespace Polygon_mesh_processing
} // namespace CGAL

#endif // CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_PATCHES_PATCH_REPORTS_H
