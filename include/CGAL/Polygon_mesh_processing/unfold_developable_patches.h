// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Public API: unfold_developable_patches(), every patch of a mesh laid flat at true scale, with
// its strain, flips and outline measured.

#ifndef CGAL_POLYGON_MESH_PROCESSING_UNFOLD_DEVELOPABLE_PATCHES_H
#define CGAL_POLYGON_MESH_PROCESSING_UNFOLD_DEVELOPABLE_PATCHES_H

#include <CGAL/Polygon_mesh_processing/Developable_approximation_named_parameters.h>
#include <CGAL/Polygon_mesh_processing/Developable_patches_result.h>
#include <CGAL/Polygon_mesh_processing/internal/Developable_common/outcome.h>
#include <CGAL/Polygon_mesh_processing/internal/Developable_patches/fold_lines.h>
#include <CGAL/Polygon_mesh_processing/internal/Developable_common/patch_ids.h>
#include <CGAL/Polygon_mesh_processing/internal/Developable_patches/patch_input.h>
#include <CGAL/Polygon_mesh_processing/internal/Developable_patches/patch_reports.h>
#ifdef CGAL_DEVELOPABLE_APPROXIMATION_USE_LIBRARY
#include <CGAL/Polygon_mesh_processing/internal/Developable_patches/compiled_steps.h>
#else
#include <CGAL/Polygon_mesh_processing/internal/Developable_patches/patch_steps.h>
#endif

#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/Named_function_parameters.h>
#include <CGAL/property_map.h>

#include <boost/property_map/property_map.hpp>

#include <string>
#include <vector>

namespace CGAL {
namespace Polygon_mesh_processing {

/*!
 * \ingroup PkgDevelopableApproximationRefPieces
 *
 * \brief lays every patch of `tmesh` flat, in the units of the mesh (true scale), and measures
 * each flat piece: its strain, flipped triangles, and whether its outline is a simple polygon.
 *
 * The patches are the sets of faces with the same id in `face_patch_map`, typically filled by
 * `segment_developable_patches()`. A vertex on a seam has one flat position per patch: the layout
 * is written per corner, to the halfedges of each face (corner = target of the halfedge).
 *
 * Each patch is first unfolded triangle by triangle across the edges of a breadth-first tree,
 * each triangle with its exact 3D shape. That layout is exact (strains at rounding level) on a
 * patch without angle defect inside, such as a cylinder or a cone opened by a seam. If it breaks
 * the strain bound and the patch has inner vertices, it is refined as rigidly as possible (the
 * local-global ARAP of Liu et al. 2008, with cotangent weights clamped to [0.01, 100], up to 100
 * iterations), which spreads the misfit of the curvature left inside over all edges; the layout
 * that holds the bound (or, if neither does, the one with the smaller strain) is kept
 * (\ref DevApproxPiecesHow). A patch that is not a disk is laid out and reported as such
 * (`Developable_patch_report::is_disk`).
 *
 * \tparam TriangleMesh a model of `FaceListGraph`, `EdgeListGraph` and `HalfedgeListGraph`
 * \tparam FacePatchMap a model of `ReadablePropertyMap` with
 *         `boost::graph_traits<TriangleMesh>::%face_descriptor` as key type and an integer type as
 *         value type
 * \tparam HalfedgeUVMap a model of `WritablePropertyMap` with
 *         `boost::graph_traits<TriangleMesh>::%halfedge_descriptor` as key type and the `Point_2` of
 *         the geometric traits as value type
 * \tparam NamedParameters a sequence of \ref bgl_namedparameters "Named Parameters"
 *
 * \param tmesh a triangle mesh; it is not modified
 * \param face_patch_map the patch id of every face, from `0` to `num_faces(tmesh) - 1`
 * \param halfedge_uv_map receives, for every halfedge `h` of a face, the flat position of
 *        `target(h, tmesh)` in the piece of `face(h, tmesh)`
 * \param np an optional sequence of \ref bgl_namedparameters "Named Parameters" among the ones
 *        listed below
 *
 * \cgalNamedParamsBegin
 *   \cgalParamNBegin{maximum_edge_strain}
 *     \cgalParamDescription{the strain bound the pieces are measured against (see
 *       `segment_developable_patches()`)}
 *     \cgalParamType{`double`, in (0, 1)}
 *     \cgalParamDefault{`0.005`}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{edge_is_constrained_map}
 *     \cgalParamDescription{the seams: edges cut open inside a patch (the `edge_is_seam_map` filled
 *       by `segment_developable_patches()`); edges between two patches are cut in any case}
 *     \cgalParamType{a class model of `ReadablePropertyMap` with
 *       `boost::graph_traits<TriangleMesh>::%edge_descriptor` as key type and `bool` as value type}
 *     \cgalParamDefault{no seam inside patches}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{fold_angle}
 *     \cgalParamDescription{an edge inside a piece whose two faces' normals differ by more than this
 *       angle, in degrees, is a fold: reported (`Developable_patches_result::number_of_fold_edges`)
 *       and written to `edge_fold_angle_map`}
 *     \cgalParamType{`double`, in (0, 180)}
 *     \cgalParamDefault{`30`}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{edge_fold_angle_map}
 *     \cgalParamDescription{receives for every edge its fold angle in degrees: the angle between
 *       its faces' normals, positive for a mountain fold (convex seen from the side the normals
 *       point to), negative for a valley fold, and `0` for an edge that is not a fold}
 *     \cgalParamType{a class model of `WritablePropertyMap` with
 *       `boost::graph_traits<TriangleMesh>::%edge_descriptor` as key type and `double` as value type}
 *     \cgalParamDefault{the fold angles are not written}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{vertex_point_map}
 *     \cgalParamDescription{a property map associating points to the vertices of `tmesh`}
 *     \cgalParamType{a class model of `ReadablePropertyMap` with
 *       `boost::graph_traits<TriangleMesh>::%vertex_descriptor` as key type and `%Point_3` as value type}
 *     \cgalParamDefault{`boost::get(CGAL::vertex_point, tmesh)`}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{geom_traits}
 *     \cgalParamDescription{an instance of a geometric traits class; its `FT` must convert to
 *       `double` with `CGAL::to_double()`}
 *     \cgalParamType{a class model of `Kernel`}
 *     \cgalParamDefault{a \cgal Kernel deduced from the point type, using `CGAL::Kernel_traits`}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{face_index_map}
 *     \cgalParamDescription{a property map associating to each face of `tmesh` a unique index
 *       between `0` and `num_faces(tmesh) - 1`, the order in which the faces are taken (where
 *       faces tie, the one of smaller index comes first); a map that is not such a numbering is
 *       refused with `INVALID_PARAMETER`}
 *     \cgalParamType{a class model of `ReadablePropertyMap` with
 *       `boost::graph_traits<TriangleMesh>::%face_descriptor` as key type and an integer type as value type}
 *     \cgalParamDefault{the order of `faces(tmesh)`}
 *   \cgalParamNEnd
 * \cgalNamedParamsEnd
 *
 * \pre `tmesh` is a valid triangle mesh (`CGAL::is_valid_polygon_mesh()`, isolated vertices
 * allowed) with at least one face and finite coordinates; every patch id of `face_patch_map` is in
 * [0, `num_faces(tmesh)`), `maximum_edge_strain` is in (0, 1) and `face_index_map`, if given,
 * numbers the faces from 0. All are checked before anything is computed: a call that breaks one is
 * refused with a status and a message, and writes nothing.
 *
 * \returns one report per patch id (a patch id with no face gets an empty report), the seam length
 * and the strains; a status other than `SUCCESS` if the input is refused (as by
 * `segment_developable_patches()`, or a patch id out of range), in which case `halfedge_uv_map` is
 * not written.
 *
 * \cgalExample{Developable_approximation/developable_pieces_example.cpp}
 *
 * \sa `segment_developable_patches()`
 */
template <typename TriangleMesh, typename FacePatchMap, typename HalfedgeUVMap,
          typename NamedParameters = parameters::Default_named_parameters>
Developable_patches_result unfold_developable_patches(const TriangleMesh& tmesh, const FacePatchMap& face_patch_map,
                                                      HalfedgeUVMap halfedge_uv_map,
                                                      const NamedParameters& np = parameters::default_values())
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  typedef boost::graph_traits<TriangleMesh> Graph_traits;
  typedef typename GetGeomTraits<TriangleMesh, NamedParameters>::type Geom_traits;
  typedef typename Geom_traits::Point_2 Point_2;
  typedef typename CGAL::internal_np::Lookup_named_param_def<
    CGAL::internal_np::edge_is_constrained_t, NamedParameters,
    Static_boolean_property_map<typename Graph_traits::edge_descriptor, false> >::type Seam_map;
  namespace np_tags = internal::Developable_common::internal_np;
  namespace impl = internal::Developable_patches;

  const Geom_traits gt = choose_parameter<Geom_traits>(get_parameter(np, CGAL::internal_np::geom_traits));
  const auto vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point),
                                    get_const_property_map(CGAL::vertex_point, tmesh));
  const double maximum_edge_strain = choose_parameter(get_parameter(np, np_tags::maximum_edge_strain), 0.005);
  const Seam_map seams = choose_parameter<Seam_map>(get_parameter(np, CGAL::internal_np::edge_is_constrained));

  Developable_patches_result result;
  std::vector<typename Graph_traits::face_descriptor> faces_in_order;
  if(!impl::check_patch_input(tmesh, vpm, gt, maximum_edge_strain, np, faces_in_order, result))
    return result;

  impl::Fold_settings folds;
  std::string error;
  if(!impl::fold_settings(np, folds, error))
  {
    internal::Developable_common::refuse(result, Developable_patches_status::INVALID_PARAMETER, error);
    return result;
  }
  result.fold_angle = folds.angle;
  impl::Patch_input input;
  internal::Developable_common::Mesh_descriptors<TriangleMesh> descriptors;
  impl::make_patch_input(tmesh, vpm, gt, faces_in_order, seams, input, descriptors);
  internal::Developable_common::Patches_of_faces patches;
  if(!internal::Developable_common::read_patch_ids(descriptors.faces, face_patch_map, patches, error))
  {
    internal::Developable_common::refuse(result, Developable_patches_status::INVALID_PARAMETER, error);
    return result;
  }

  std::vector<impl::Patch_layout> layouts;
  impl::lay_out_patches(input, maximum_edge_strain, patches.faces, layouts);
  impl::summarize(input, layouts, patches.patch_of, result);
  const std::vector<double> fold_angles = impl::fold_angles(input, patches.patch_of, folds.angle);
  impl::summarize_folds(input, patches.patch_of, fold_angles, result);
  impl::write_fold_angles(np, descriptors, fold_angles);
  impl::write_layouts<HalfedgeUVMap, Point_2>(layouts, descriptors.corner_halfedges, halfedge_uv_map);
  return result;
}

} // namespace Polygon_mesh_processing
} // namespace CGAL

#endif // CGAL_POLYGON_MESH_PROCESSING_UNFOLD_DEVELOPABLE_PATCHES_H
