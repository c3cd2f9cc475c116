// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Public API: segment_developable_patches(), the cut of a mesh into patches that can each be made
// from a flat sheet within a strain bound.

#ifndef CGAL_POLYGON_MESH_PROCESSING_SEGMENT_DEVELOPABLE_PATCHES_H
#define CGAL_POLYGON_MESH_PROCESSING_SEGMENT_DEVELOPABLE_PATCHES_H

#include <CGAL/Polygon_mesh_processing/Developable_approximation_named_parameters.h>
#include <CGAL/Polygon_mesh_processing/Developable_patches_result.h>
#include <CGAL/Polygon_mesh_processing/internal/Developable_patches/fold_lines.h>
#include <CGAL/Polygon_mesh_processing/internal/Developable_patches/patch_input.h>
#include <CGAL/Polygon_mesh_processing/internal/Developable_patches/patch_reports.h>
#include <CGAL/Polygon_mesh_processing/internal/Developable_patches/sharp_edge_seams.h>
#ifdef CGAL_DEVELOPABLE_APPROXIMATION_USE_LIBRARY
#include <CGAL/Polygon_mesh_processing/internal/Developable_patches/compiled_steps.h>
#else
#include <CGAL/Polygon_mesh_processing/internal/Developable_patches/patch_steps.h>
#endif

#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/Named_function_parameters.h>
#include <CGAL/property_map.h>

#include <boost/property_map/property_map.hpp>

#include <vector>

namespace CGAL {
namespace Polygon_mesh_processing {

/*!
 * \ingroup PkgDevelopableApproximationRefPieces
 *
 * \brief cuts `tmesh` into patches that can each be made from a flat sheet: every patch is a
 * topological disk that unfolds without flipped triangles or self-overlap and with an edge-length
 * strain of at most \f$ \varepsilon \f$ (named parameter `maximum_edge_strain`).
 *
 * Meant for the output of `developable_approximation()`, whose Gauss curvature is concentrated on
 * a few creases: the seams follow them and the patches are few. It works on any triangle mesh,
 * with more patches where more curvature is spread over the surface.
 *
 * A patch grows from a seed face, the flattest faces first, as long as it stays a disk and the
 * angle defects of its inner vertices stay within a budget of the strain bound; a vertex whose own
 * defect exceeds the budget stays on a seam. The patch is then laid flat as
 * `unfold_developable_patches()` does, and grown again smaller if the flat piece breaks the bound;
 * last, each patch of fewer than 10 faces joins a neighbour where the union is still such a piece
 * (\ref DevApproxPiecesHow). The guarantee therefore comes from the layout that is measured:
 * every patch of the result holds it (`Developable_patch_report::within_strain_bound`), except a
 * face of zero area, which is a patch of its own and is reported as not within the bound. Seams
 * never cross a border of the mesh; user seams (`edge_is_constrained_map`), and on request the
 * sharp edges (`sharp_edge_angle`), are always cut. The result is deterministic; the unfolding of
 * the same patches by `unfold_developable_patches()` gives the layouts measured here.
 *
 * \tparam TriangleMesh a model of `FaceListGraph`, `EdgeListGraph` and `HalfedgeListGraph`
 * \tparam FacePatchMap a model of `WritablePropertyMap` with
 *         `boost::graph_traits<TriangleMesh>::%face_descriptor` as key type and an integer type
 *         (such as `std::size_t`) as value type
 * \tparam EdgeIsSeamMap a model of `WritablePropertyMap` with
 *         `boost::graph_traits<TriangleMesh>::%edge_descriptor` as key type and `bool` as value type
 * \tparam NamedParameters a sequence of \ref bgl_namedparameters "Named Parameters"
 *
 * \param tmesh a triangle mesh; it is not modified
 * \param face_patch_map receives the patch id of every face, from `0` to the number of patches minus one
 * \param edge_is_seam_map receives for every edge whether it is a seam: its two faces are in
 *        different patches, or it is a user seam (which may lie inside a patch, as the seam that opens
 *        a cylinder); border edges are not seams
 * \param np an optional sequence of \ref bgl_namedparameters "Named Parameters" among the ones
 *        listed below
 *
 * \cgalNamedParamsBegin
 *   \cgalParamNBegin{maximum_edge_strain}
 *     \cgalParamDescription{the bound \f$ \varepsilon \f$ on the strain \f$ |\ell_{2D}/\ell_{3D} - 1| \f$
 *       of every edge of every flat piece; at the default, a 100 mm edge is cut between 99.5 and
 *       100.5 mm long (\ref DevApproxPiecesGuarantee)}
 *     \cgalParamType{`double`, in (0, 1)}
 *     \cgalParamDefault{`0.005`}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{edge_is_constrained_map}
 *     \cgalParamDescription{edges that must be seams (a sharp edge of the part, a hidden side);
 *       they are never inside a patch}
 *     \cgalParamType{a class model of `ReadablePropertyMap` with
 *       `boost::graph_traits<TriangleMesh>::%edge_descriptor` as key type and `bool` as value type}
 *     \cgalParamDefault{no user seam}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{sharp_edge_angle}
 *     \cgalParamDescription{makes user seams of the edges whose two faces' normals differ by more
 *       than this angle, in degrees (\cgal's `detect_sharp_edges()`): a part is then cut along its
 *       sharp edges, into its faces or fewer}
 *     \cgalParamType{`double`, in (0, 180)}
 *     \cgalParamDefault{no sharp edge is a seam}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{allow_folds}
 *     \cgalParamDescription{whether a piece may hold folds; if `false`, every edge whose faces'
 *       normals differ by more than `fold_angle` is cut, as a sharp edge is}
 *     \cgalParamType{`bool`}
 *     \cgalParamDefault{`true`}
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
 * allowed) with at least one face and finite coordinates; `maximum_edge_strain` is in (0, 1) and
 * `face_index_map`, if given, numbers the faces from 0. All are checked before anything is
 * computed: a call that breaks one is refused with a status and a message, and writes nothing.
 *
 * \returns the number of patches, the seam length, the strains and one report per patch; a status
 * other than `SUCCESS` if the input is refused (no face, a face that is not a triangle, an invalid
 * halfedge structure, a non-finite coordinate, a strain bound out of range, a face index map that
 * is not a numbering of the faces), in which case the output maps are not written.
 *
 * \cgalExample{Developable_approximation/developable_pieces_example.cpp}
 *
 * \sa `unfold_developable_patches()`
 */
template <typename TriangleMesh, typename FacePatchMap, typename EdgeIsSeamMap,
          typename NamedParameters = parameters::Default_named_parameters>
Developable_patches_result segment_developable_patches(const TriangleMesh& tmesh, FacePatchMap face_patch_map,
                                                       EdgeIsSeamMap edge_is_seam_map,
                                                       const NamedParameters& np = parameters::default_values())
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  typedef boost::graph_traits<TriangleMesh> Graph_traits;
  typedef typename GetGeomTraits<TriangleMesh, NamedParameters>::type Geom_traits;
  typedef typename CGAL::internal_np::Lookup_named_param_def<
    CGAL::internal_np::edge_is_constrained_t, NamedParameters,
    Static_boolean_property_map<typename Graph_traits::edge_descriptor, false> >::type User_seam_map;
  namespace np_tags = internal::Developable_common::internal_np;
  namespace impl = internal::Developable_patches;

  const Geom_traits gt = choose_parameter<Geom_traits>(get_parameter(np, CGAL::internal_np::geom_traits));
  const auto vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point),
                                    get_const_property_map(CGAL::vertex_point, tmesh));
  const User_seam_map user_seams = choose_parameter<User_seam_map>(get_parameter(np, CGAL::internal_np::edge_is_constrained));
  const double maximum_edge_strain = choose_parameter(get_parameter(np, np_tags::maximum_edge_strain), 0.005);

  Developable_patches_result result;
  std::vector<typename Graph_traits::face_descriptor> faces_in_order;
  if(!impl::check_patch_input(tmesh, vpm, gt, maximum_edge_strain, np, faces_in_order, result))
    return result;

  impl::Patch_input input;
  internal::Developable_common::Mesh_descriptors<TriangleMesh> descriptors;
  double sharp_angle = 0;
  std::string error;
  impl::Fold_settings folds;
  if(!impl::sharp_edge_angle(np, sharp_angle, error) || !impl::fold_settings(np, folds, error))
  {
    internal::Developable_common::refuse(result, Developable_patches_status::INVALID_PARAMETER, error);
    return result;
  }
  result.fold_angle = folds.angle;
  folds.allowed = choose_parameter(get_parameter(np, np_tags::allow_folds), true);
  impl::make_patch_input(tmesh, vpm, gt, faces_in_order, user_seams, input, descriptors);
  impl::add_sharp_edge_seams(tmesh, vpm, gt, impl::crease_seam_angle(sharp_angle, folds), descriptors, input);

  std::vector<impl::Patch_layout> layouts;
  std::vector<impl::Index> patch_of;
  impl::segment_patches(input, maximum_edge_strain, layouts, patch_of);
  impl::summarize(input, layouts, patch_of, result);
  const std::vector<double> fold_angles = impl::fold_angles(input, patch_of, folds.angle);
  impl::summarize_folds(input, patch_of, fold_angles, result);
  impl::write_fold_angles(np, descriptors, fold_angles);

  impl::write_patches_and_seams(input, descriptors, patch_of, face_patch_map, edge_is_seam_map);
  return result;
}

} // namespace Polygon_mesh_processing
} // namespace CGAL

#endif // CGAL_POLYGON_MESH_PROCESSING_SEGMENT_DEVELOPABLE_PATCHES_H
