// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// What refine_developable_patches() and merge_developable_patches() read from the user: the
// checked mesh as a Patch_input, the patch ids, the reference points, the constrained vertices and
// the bounds; and how they write the moved points back.

#ifndef CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_PATCHES_REFINEMENT_INPUT_H
#define CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_PATCHES_REFINEMENT_INPUT_H

#include <CGAL/Polygon_mesh_processing/Developable_approximation_named_parameters.h>
#include <CGAL/Polygon_mesh_processing/Developable_patches_result.h>
#include <CGAL/Polygon_mesh_processing/internal/Developable_common/mesh_checks.h>
#include <CGAL/Polygon_mesh_processing/internal/Developable_common/outcome.h>
#include <CGAL/Polygon_mesh_processing/internal/Developable_patches/fold_lines.h>
#include <CGAL/Polygon_mesh_processing/internal/Developable_common/patch_ids.h>
#include <CGAL/Polygon_mesh_processing/internal/Developable_patches/patch_input.h>
#include <CGAL/Polygon_mesh_processing/internal/Developable_patches/refinement_settings.h>
#include <CGAL/Polygon_mesh_processing/internal/Developable_patches/sharp_edge_seams.h>

#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/Named_function_parameters.h>
#include <CGAL/property_map.h>

#include <Eigen/Core>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace CGAL {
namespace Polygon_mesh_processing {
namespace internal {
namespace Developable_patches {

template <typename TriangleMesh>
struct Refinement_input
{
  Patch_input input;
  Developable_common::Mesh_descriptors<TriangleMesh> descriptors;
  Developable_common::Patches_of_faces patches;
  std::vector<Eigen::Vector3d> reference; // per vertex
  std::vector<char> is_fixed;             // per vertex
  Refinement_settings settings;
};

// Reads and checks everything; returns false with the status and message of `result` set (its
// bounds too) if the input is refused. With `folds` (the merging), the sharp edges are seams only
// where folds are not allowed, and so are the creases above the fold angle then: where folds are
// allowed, the merging may glue two patches along a sharp edge, which becomes a fold.
template <typename TriangleMesh, typename FacePatchMap, typename NamedParameters>
bool read_refinement_input(const TriangleMesh& tmesh, const FacePatchMap& face_patch_map, const NamedParameters& np,
                           Refinement_input<TriangleMesh>& in, Developable_refinement_result& result,
                           const Fold_settings* folds = nullptr)
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  typedef boost::graph_traits<TriangleMesh> Graph_traits;
  typedef typename GetGeomTraits<TriangleMesh, NamedParameters>::type Geom_traits;
  typedef typename CGAL::internal_np::Lookup_named_param_def<
    CGAL::internal_np::edge_is_constrained_t, NamedParameters,
    Static_boolean_property_map<typename Graph_traits::edge_descriptor, false> >::type User_seam_map;
  typedef typename CGAL::internal_np::Lookup_named_param_def<
    CGAL::internal_np::vertex_is_constrained_t, NamedParameters,
    Static_boolean_property_map<typename Graph_traits::vertex_descriptor, false> >::type Vertex_is_constrained_map;
  namespace np_tags = Developable_common::internal_np;
  namespace common = Developable_common;

  const Geom_traits gt = choose_parameter<Geom_traits>(get_parameter(np, CGAL::internal_np::geom_traits));
  const auto vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point),
                                    get_const_property_map(CGAL::vertex_point, tmesh));
  const auto reference_map = choose_parameter(get_parameter(np, np_tags::reference_point_map), vpm);
  const User_seam_map user_seams = choose_parameter<User_seam_map>(get_parameter(np, CGAL::internal_np::edge_is_constrained));
  const Vertex_is_constrained_map is_constrained =
    choose_parameter<Vertex_is_constrained_map>(get_parameter(np, CGAL::internal_np::vertex_is_constrained));

  Refinement_settings& settings = in.settings;
  settings.maximum_angle_defect = choose_parameter(get_parameter(np, np_tags::maximum_angle_defect), 5e-4);
  const double iterations = double(choose_parameter(get_parameter(np, CGAL::internal_np::number_of_iterations), 50));
  result.maximum_angle_defect = settings.maximum_angle_defect;
  if(!(settings.maximum_angle_defect > 0) || !std::isfinite(settings.maximum_angle_defect))
    return common::refuse(result, Developable_patches_status::INVALID_PARAMETER,
                          "named parameter maximum_angle_defect must be > 0 and finite, got " +
                            std::to_string(settings.maximum_angle_defect));
  if(!(iterations >= 0))
    return common::refuse(result, Developable_patches_status::INVALID_PARAMETER,
                          "named parameter number_of_iterations must be >= 0, got " + std::to_string(iterations));
  settings.maximum_iterations = std::size_t(iterations);
  if(!common::check_mesh<common::Faces_accepted::TRIANGLES>(tmesh, vpm, gt, "mesh", result))
    return false;
  std::vector<typename Graph_traits::face_descriptor> faces_in_order;
  std::string error;
  if(!common::faces_in_index_order(tmesh, np, faces_in_order, error))
    return common::refuse(result, Developable_patches_status::INVALID_PARAMETER, error);

  double sharp_angle = 0;
  if(!sharp_edge_angle(np, sharp_angle, error))
    return common::refuse(result, Developable_patches_status::INVALID_PARAMETER, error);
  if(folds != nullptr)
    sharp_angle = folds->allowed ? 0. : crease_seam_angle(sharp_angle, *folds);
  make_patch_input(tmesh, vpm, gt, faces_in_order, user_seams, in.input, in.descriptors);
  add_sharp_edge_seams(tmesh, vpm, gt, sharp_angle, in.descriptors, in.input);
  if(!Developable_common::read_patch_ids(in.descriptors.faces, face_patch_map, in.patches, error))
    return common::refuse(result, Developable_patches_status::INVALID_PARAMETER, error);

  // The reference positions, and the constrained vertices, in the order of the flat copy.
  const std::size_t nv = in.descriptors.vertices.size();
  in.reference.resize(nv);
  in.is_fixed.assign(nv, 0);
  Eigen::Vector3d low = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity()), high = -low;
  for(std::size_t i = 0; i < nv; ++i)
  {
    const auto p = get(reference_map, in.descriptors.vertices[i]);
    in.reference[i] = Eigen::Vector3d(CGAL::to_double(gt.compute_x_3_object()(p)), CGAL::to_double(gt.compute_y_3_object()(p)),
                                      CGAL::to_double(gt.compute_z_3_object()(p)));
    if(!in.reference[i].allFinite())
      return common::refuse(result, Developable_patches_status::NON_FINITE_COORDINATES,
                            "the reference point of the vertex at index " + std::to_string(i) + " is not finite");
    low = low.cwiseMin(in.reference[i]);
    high = high.cwiseMax(in.reference[i]);
    in.is_fixed[i] = get(is_constrained, in.descriptors.vertices[i]) ? 1 : 0;
  }
  settings.maximum_deviation = choose_parameter(get_parameter(np, np_tags::maximum_deviation), 0.01 * (high - low).norm());
  result.maximum_deviation = settings.maximum_deviation;
  if(!(settings.maximum_deviation > 0) || !std::isfinite(settings.maximum_deviation))
    return common::refuse(result, Developable_patches_status::INVALID_PARAMETER,
                          "named parameter maximum_deviation must be > 0 and finite, got " +
                            std::to_string(settings.maximum_deviation));
  return true;
}

// The figures of `outcome` into `result`.
inline void report_refinement(const Refinement_outcome& outcome, Developable_refinement_result& result)
{
  result.number_of_iterations = outcome.iterations;
  result.number_of_inner_vertices = outcome.inner_vertices;
  result.number_of_inner_vertices_above_bound = outcome.inner_vertices_above_bound;
  result.initial_max_inner_angle_defect = outcome.initial_max_inner_defect;
  result.max_inner_angle_defect = outcome.max_inner_defect;
  result.max_deviation = outcome.max_deviation;
  result.number_of_vertices_at_deviation_bound = outcome.vertices_at_deviation_bound;
  result.max_inner_angle_defect_of_patch = outcome.max_inner_defect_of_patch;
}

// Writes the points that moved (the others keep their exact points).
template <typename TriangleMesh, typename NamedParameters>
void write_moved_points(TriangleMesh& tmesh, const NamedParameters& np, const Refinement_input<TriangleMesh>& in,
                        const std::vector<Eigen::Vector3d>& points)
{
  typedef typename GetVertexPointMap<TriangleMesh, NamedParameters>::type Vertex_point_map;
  typedef typename boost::property_traits<Vertex_point_map>::value_type Point;
  const Vertex_point_map vpm = parameters::choose_parameter(parameters::get_parameter(np, CGAL::internal_np::vertex_point),
                                                            get_property_map(CGAL::vertex_point, tmesh));
  for(std::size_t i = 0; i < points.size(); ++i)
    if(points[i] != in.input.points[i])
      put(vpm, in.descriptors.vertices[i], Point(points[i].x(), points[i].y(), points[i].z()));
}

} // namespace Developable_patches
} // namespace internal
} // namespace Polygon_mesh_processing
} // namespace CGAL

#endif // CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_PATCHES_REFINEMENT_INPUT_H
