// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// What write_developability_picture() hands to its steps, free of the user's types: the two
// meshes, indexed, with the angle defect of each interior vertex, and the pieces of the result if
// the user gave them; and how a user's mesh becomes one.

#ifndef CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABILITY_MEASURES_PICTURE_INPUT_H
#define CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABILITY_MEASURES_PICTURE_INPUT_H

#include <CGAL/Polygon_mesh_processing/internal/Developable_common/angle_defect.h>
#include <CGAL/Polygon_mesh_processing/internal/Developable_common/indexed_triangle_mesh.h>

#include <boost/graph/graph_traits.hpp>

#include <cstddef>
#include <vector>

namespace CGAL {
namespace Polygon_mesh_processing {
namespace internal {
namespace Developability_measures {

struct Picture_mesh
{
  Developable_common::Indexed_triangle_mesh mesh;
  std::vector<double> angle_defect; // per vertex: its angle defect, radians
  std::vector<char> interior;       // per vertex: whether it is interior (has an angle defect)
};

struct Picture_input
{
  Picture_mesh input, result;
  double angle_defect_threshold = 1e-3; // radians: at most this is developable
  bool has_pieces = false;
  std::vector<Developable_common::Index> patch_of; // per face of the result, in [0, number of faces)
  std::vector<char> edge_is_seam;                  // per edge of the result: a seam inside a patch
  std::vector<double> edge_fold_angle;             // per edge of the result, degrees: > 0 mountain, < 0 valley; empty: none
  std::size_t number_of_patches = 0;               // the largest patch id + 1
};

// Indexes `tmesh` and measures the angle defects of its interior vertices.
template <typename TriangleMesh, typename VertexPointMap, typename GeomTraits>
void make_picture_mesh(const TriangleMesh& tmesh, const VertexPointMap& vpm, const GeomTraits& gt, Picture_mesh& out,
                       Developable_common::Mesh_descriptors<TriangleMesh>& descriptors)
{
  std::vector<typename boost::graph_traits<TriangleMesh>::face_descriptor> faces_in_order;
  for(auto f : faces(tmesh))
    faces_in_order.push_back(f);
  Developable_common::index_triangle_mesh(tmesh, vpm, gt, faces_in_order, out.mesh, descriptors);
  out.angle_defect.assign(out.mesh.points.size(), 0.);
  out.interior.assign(out.mesh.points.size(), 0);
  Developable_common::for_each_interior_angle_defect(tmesh, vpm, gt, [&](const auto&, std::size_t i, double defect) {
    out.angle_defect[i] = defect;
    out.interior[i] = 1;
  });
}

} // namespace Developability_measures
} // namespace internal
} // namespace Polygon_mesh_processing
} // namespace CGAL

#endif // CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABILITY_MEASURES_PICTURE_INPUT_H
