// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Public API: merge_developable_patches(), few large pieces from a segmentation: its patches made
// developable inside and merged while their union stays developable and flattens within the strain
// bound.

#ifndef CGAL_POLYGON_MESH_PROCESSING_MERGE_DEVELOPABLE_PATCHES_H
#define CGAL_POLYGON_MESH_PROCESSING_MERGE_DEVELOPABLE_PATCHES_H

#include <CGAL/Polygon_mesh_processing/Developable_approximation_named_parameters.h>
#include <CGAL/Polygon_mesh_processing/Developable_patches_result.h>
#include <CGAL/Polygon_mesh_processing/internal/Developable_patches/fold_lines.h>
#include <CGAL/Polygon_mesh_processing/internal/Developable_patches/merging_settings.h>
#include <CGAL/Polygon_mesh_processing/internal/Developable_patches/patch_reports.h>
#include <CGAL/Polygon_mesh_processing/internal/Developable_patches/refinement_input.h>
#ifdef CGAL_DEVELOPABLE_APPROXIMATION_USE_LIBRARY
#include <CGAL/Polygon_mesh_processing/internal/Developable_patches/compiled_steps.h>
#else
#include <CGAL/Polygon_mesh_processing/internal/Developable_patches/patch_steps.h>
#endif

#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/Named_function_parameters.h>

#include <boost/property_map/property_map.hpp>

#include <cmath>
#include <string>
#include <vector>

namespace CGAL {
namespace Polygon_mesh_processing {

/*!
 * \ingroup PkgDevelopableApproximationRefPieces
 *
 * \brief turns the patches of `face_patch_map` into fewer, larger ones: moves the vertices of
 * `tmesh` so that every patch is developable inside (as `refine_developable_patches()` does), then
 * merges neighbouring patches while their union, refined again, still has every inner vertex within
 * the angle-defect bound \f$ \kappa \f$, every vertex within the distance bound \f$ d \f$ of its
 * reference, and lays flat within the strain bound \f$ \varepsilon \f$, its neighbours too.
 *
 * This is the order of Zhao et al. (2022): a segmentation first (typically
 * `segment_developable_patches()` after `developable_approximation()`), then the geometry made
 * developable piece by piece, which lets a seam go wherever its curvature can be moved to other
 * seams. The pairs of neighbours are taken the longest shared border first, in passes, until no
 * pair merges; a merge moves the vertices of the union near the seam that disappears, and is kept
 * only if every piece it changes is laid flat, as `unfold_developable_patches()` does, within
 * \f$ \varepsilon \f$ without flip or overlap: the strain guarantee of the segmentation holds for
 * every patch of the result. Two patches whose union would be a ring are glued along their longest
 * shared run only, and a piece goes round a cone (a vertex whose angle defect is at least
 * `fold_angle`, such as a cube's corner) with a slit that the cone opens in the flat; such seams
 * inside a piece are written to `edge_is_seam_map`, and `unfold_developable_patches()` opens them.
 * A patch that the first refinement would take out of the strain bound keeps its vertices. Last,
 * the seams are straightened wherever the patches next to them stay within the bounds. The result
 * is deterministic. See \ref DevApproxPiecesMerging.
 *
 * \warning The merging costs several times the approximation that precedes it (2 to 31 times on
 * the meshes of \ref DevApproxPerformanceOther), and it moves the vertices of `tmesh` (within
 * `maximum_deviation` of their reference): keep a copy of the mesh if the unmerged result is needed.
 *
 * \tparam TriangleMesh a model of `FaceListGraph`, `EdgeListGraph` and `HalfedgeListGraph`
 * \tparam FacePatchMap a model of `ReadWritePropertyMap` with
 *         `boost::graph_traits<TriangleMesh>::%face_descriptor` as key type and an integer type as
 *         value type
 * \tparam EdgeIsSeamMap a model of `WritablePropertyMap` with
 *         `boost::graph_traits<TriangleMesh>::%edge_descriptor` as key type and `bool` as value type
 * \tparam NamedParameters a sequence of \ref bgl_namedparameters "Named Parameters"
 *
 * \param tmesh a triangle mesh; only its vertex positions change
 * \param face_patch_map the patch id of every face, in [0, number of faces); receives the new ids,
 *        from `0` to the number of patches minus one (in the order of the faces)
 * \param edge_is_seam_map receives for every edge whether it is a seam, as
 *        `segment_developable_patches()` writes it
 * \param np an optional sequence of \ref bgl_namedparameters "Named Parameters" among the ones
 *        listed below
 *
 * \cgalNamedParamsBegin
 *   \cgalParamNBegin{maximum_edge_strain}
 *     \cgalParamDescription{the bound \f$ \varepsilon \f$ on the strain of every edge of every flat
 *       piece, as for `segment_developable_patches()`}
 *     \cgalParamType{`double`, in (0, 1)}
 *     \cgalParamDefault{`0.005`}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{maximum_angle_defect}
 *     \cgalParamDescription{the bound \f$ \kappa \f$ on the |angle defect| of the inner vertices
 *       of a merged patch, in radians, as for `refine_developable_patches()`}
 *     \cgalParamType{`double`, \f$ > 0 \f$}
 *     \cgalParamDefault{`5e-4`}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{maximum_deviation}
 *     \cgalParamDescription{the bound \f$ d \f$ on the distance of every vertex from its reference
 *       position, in the mesh's units, as for `refine_developable_patches()`: the larger, the fewer
 *       pieces}
 *     \cgalParamType{`double`, \f$ > 0 \f$}
 *     \cgalParamDefault{1 % of the diagonal of the bounding box of the reference positions}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{reference_point_map}
 *     \cgalParamDescription{the positions the deviation is measured from, typically the points of
 *       the mesh before `developable_approximation()`}
 *     \cgalParamType{a class model of `ReadablePropertyMap` with
 *       `boost::graph_traits<TriangleMesh>::%vertex_descriptor` as key type and `%Point_3` as value type}
 *     \cgalParamDefault{the positions of the vertices at the call}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{number_of_iterations}
 *     \cgalParamDescription{the largest number of Gauss-Newton steps of each refinement}
 *     \cgalParamType{`unsigned int`, \f$ \ge 0 \f$}
 *     \cgalParamDefault{`50`}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{vertex_is_constrained_map}
 *     \cgalParamDescription{vertices that must not move}
 *     \cgalParamType{a class model of `ReadablePropertyMap` with
 *       `boost::graph_traits<TriangleMesh>::%vertex_descriptor` as key type and `bool` as value type}
 *     \cgalParamDefault{no constrained vertex}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{edge_is_constrained_map}
 *     \cgalParamDescription{user seams: always seams of the result (a patch may hold one inside, as
 *       the seam that opens a cylinder)}
 *     \cgalParamType{a class model of `ReadablePropertyMap` with
 *       `boost::graph_traits<TriangleMesh>::%edge_descriptor` as key type and `bool` as value type}
 *     \cgalParamDefault{no user seam}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{sharp_edge_angle}
 *     \cgalParamDescription{with `allow_folds(false)`: makes user seams of the edges whose two
 *       faces' normals differ by more than this angle, in degrees. Where folds are allowed, the
 *       sharp edges that are seams of `face_patch_map` (as `segment_developable_patches()` makes
 *       them with this parameter) stay seams unless a merge glues their two patches, which it does
 *       only if the union is developable: then the sharp edge is a fold}
 *     \cgalParamType{`double`, in (0, 180)}
 *     \cgalParamDefault{no sharp edge is a seam}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{allow_folds}
 *     \cgalParamDescription{whether a piece may hold folds; if `false`, every edge whose faces'
 *       normals differ by more than `fold_angle` is a user seam}
 *     \cgalParamType{`bool`}
 *     \cgalParamDefault{`true`}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{fold_angle}
 *     \cgalParamDescription{an edge inside a piece whose two faces' normals differ by more than this
 *       angle, in degrees, is a fold: reported (`Developable_patches_result::number_of_fold_edges`)
 *       and written to `edge_fold_angle_map`; a vertex whose angle defect is at least this angle
 *       is a cone that a piece may go round with a slit}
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
 *   \cgalParamNBegin{target_number_of_patches}
 *     \cgalParamDescription{the merging stops once there are this many patches or fewer. Without
 *       `maximum_deviation`, the deviation bound starts at its default and doubles, up to 16 times
 *       it, until the target is reached (each try is a merging of its own); with it, the result
 *       has more patches than the target if the bounds allow no more merges}
 *     \cgalParamType{`unsigned int`, \f$ \ge 1 \f$}
 *     \cgalParamDefault{merge while the bounds allow}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{vertex_point_map}
 *     \cgalParamDescription{a property map associating points to the vertices of `tmesh`}
 *     \cgalParamType{a class model of `ReadWritePropertyMap` with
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
 *       between `0` and `num_faces(tmesh) - 1`; a map that is not such a numbering is refused with
 *       `INVALID_PARAMETER`}
 *     \cgalParamType{a class model of `ReadablePropertyMap` with
 *       `boost::graph_traits<TriangleMesh>::%face_descriptor` as key type and an integer type as value type}
 *     \cgalParamDefault{the order of `faces(tmesh)`}
 *   \cgalParamNEnd
 * \cgalNamedParamsEnd
 *
 * \pre `tmesh` is a valid triangle mesh (`CGAL::is_valid_polygon_mesh()`, isolated vertices
 * allowed) with at least one face and finite coordinates; every patch id is in [0,
 * `num_faces(tmesh)`), every named parameter is in its range and `face_index_map`, if given,
 * numbers the faces from 0. All are checked before anything is computed: a call that breaks one is
 * refused with a status and a message, and writes nothing.
 *
 * \returns the numbers of patches before and after, the reports of the patches of the result and
 * their inner defects and deviation; a status other than `SUCCESS` if the input is refused (as by
 * `refine_developable_patches()`, or a strain bound out of range), in which case neither `tmesh`
 * nor the maps are modified.
 *
 * \cgalExample{Developable_approximation/developable_pieces_example.cpp}
 *
 * \sa `segment_developable_patches()`, `refine_developable_patches()`, `unfold_developable_patches()`
 */
template <typename TriangleMesh, typename FacePatchMap, typename EdgeIsSeamMap,
          typename NamedParameters = parameters::Default_named_parameters>
Developable_merging_result merge_developable_patches(TriangleMesh& tmesh, FacePatchMap face_patch_map,
                                                     EdgeIsSeamMap edge_is_seam_map,
                                                     const NamedParameters& np = parameters::default_values())
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  namespace np_tags = internal::Developable_common::internal_np;
  namespace impl = internal::Developable_patches;

  Developable_merging_result result;
  impl::Merging_settings settings;
  settings.maximum_edge_strain = choose_parameter(get_parameter(np, np_tags::maximum_edge_strain), 0.005);
  result.patches.maximum_edge_strain = settings.maximum_edge_strain;
  if(!(settings.maximum_edge_strain > 0 && settings.maximum_edge_strain < 1))
  {
    internal::Developable_common::refuse(result, Developable_patches_status::INVALID_PARAMETER,
                                         "named parameter maximum_edge_strain must be in (0, 1), got " +
                                           std::to_string(settings.maximum_edge_strain));
    return result;
  }
  impl::Fold_settings folds;
  std::string error;
  if(!impl::fold_settings(np, folds, error))
  {
    internal::Developable_common::refuse(result, Developable_patches_status::INVALID_PARAMETER, error);
    return result;
  }
  result.patches.fold_angle = folds.angle;
  folds.allowed = choose_parameter(get_parameter(np, np_tags::allow_folds), true);
  const double target = double(choose_parameter(get_parameter(np, np_tags::target_number_of_patches), 0));
  const bool has_target = !parameters::is_default_parameter<NamedParameters, np_tags::target_number_of_patches_t>::value;
  if(has_target && !(target >= 1 && target == std::floor(target)))
  {
    internal::Developable_common::refuse(result, Developable_patches_status::INVALID_PARAMETER,
                                         "named parameter target_number_of_patches must be an integer >= 1, got " +
                                           std::to_string(target));
    return result;
  }
  settings.target_number_of_patches = has_target ? std::size_t(target) : 0;
  impl::Refinement_input<TriangleMesh> in;
  if(!impl::read_refinement_input(tmesh, face_patch_map, np, in, result.refinement, &folds))
  {
    result.status = result.refinement.status;
    result.message = result.refinement.message;
    return result;
  }
  settings.refinement = in.settings;
  settings.crease_angle_limit = folds.allowed ? 0. : folds.angle;
  settings.minimum_cone_defect = folds.angle * CGAL_PI / 180;

  // With a target and no deviation bound, the bound doubles until the target is reached: few
  // pieces bought with distance, at most 16 times the default.
  const bool may_widen = has_target && parameters::is_default_parameter<NamedParameters, np_tags::maximum_deviation_t>::value;
  impl::Merging_outcome outcome;
  for(int run = 0;; ++run)
  {
    impl::merge_patches(in.input, in.patches.patch_of, in.patches.faces.size(), in.reference, in.is_fixed, settings,
                        outcome);
    result.number_of_runs = std::size_t(run) + 1;
    if(!may_widen || outcome.layouts.size() <= settings.target_number_of_patches || run == 4)
      break;
    settings.refinement.maximum_deviation *= 2;
  }
  result.refinement.maximum_deviation = settings.refinement.maximum_deviation;
  result.initial_number_of_patches = outcome.initial_number_of_patches;
  result.number_of_merges = outcome.merges;
  impl::report_refinement(outcome.refinement, result.refinement);
  result.refinement.number_of_iterations = outcome.first_refinement_steps;
  result.refinement.initial_max_inner_angle_defect = outcome.initial_max_inner_defect;

  impl::write_moved_points(tmesh, np, in, outcome.points);
  // The seams (with the slits round cones) and lengths of the result, on its geometry.
  in.input.points = outcome.points;
  in.input.edge_is_user_seam = outcome.edge_is_cut;
  impl::make_wedges(in.input);
  for(std::size_t f = 0; f < in.input.number_of_faces(); ++f)
    for(int k = 0; k < 3; ++k)
      in.input.edge_length[in.input.edge_of[f][k]] =
        (outcome.points[in.input.faces[f][(k + 1) % 3]] - outcome.points[in.input.faces[f][k]]).norm();
  impl::summarize(in.input, outcome.layouts, outcome.patch_of, result.patches);
  const std::vector<double> fold_angles = impl::fold_angles(in.input, outcome.patch_of, folds.angle);
  impl::summarize_folds(in.input, outcome.patch_of, fold_angles, result.patches);
  impl::write_patches_and_seams(in.input, in.descriptors, outcome.patch_of, face_patch_map, edge_is_seam_map);
  impl::write_fold_angles(np, in.descriptors, fold_angles);
  return result;
}

} // namespace Polygon_mesh_processing
} // namespace CGAL

#endif // CGAL_POLYGON_MESH_PROCESSING_MERGE_DEVELOPABLE_PATCHES_H
