// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Public API: refine_developable_patches(), the vertex positions that make every patch of a
// segmentation developable inside (no angle defect at its inner vertices), close to a reference.

#ifndef CGAL_POLYGON_MESH_PROCESSING_REFINE_DEVELOPABLE_PATCHES_H
#define CGAL_POLYGON_MESH_PROCESSING_REFINE_DEVELOPABLE_PATCHES_H

#include <CGAL/Polygon_mesh_processing/Developable_approximation_named_parameters.h>
#include <CGAL/Polygon_mesh_processing/Developable_patches_result.h>
#include <CGAL/Polygon_mesh_processing/internal/Developable_patches/refinement_input.h>
#include <CGAL/Polygon_mesh_processing/internal/Developable_patches/refinement_settings.h>
#ifdef CGAL_DEVELOPABLE_APPROXIMATION_USE_LIBRARY
#include <CGAL/Polygon_mesh_processing/internal/Developable_patches/compiled_steps.h>
#else
#include <CGAL/Polygon_mesh_processing/internal/Developable_patches/patch_steps.h>
#endif

namespace CGAL {
namespace Polygon_mesh_processing {

/*!
 * \ingroup PkgDevelopableApproximationRefPieces
 *
 * \brief moves the vertices of `tmesh` so that every patch of `face_patch_map` becomes
 * developable inside: each <em>inner vertex</em> (an interior vertex all of whose faces are in one
 * patch, with no user seam at it) gets an angle defect of at most \f$ \kappa \f$ (named parameter
 * `maximum_angle_defect`), and no vertex moves farther than \f$ d \f$ (named parameter
 * `maximum_deviation`) from its reference position.
 *
 * This is the refinement step of Zhao et al.'s piecewise developable approximation: once a
 * segmentation is chosen (by `segment_developable_patches()`, or by the user), the curvature that
 * is left inside the patches is moved onto their seams, where the pieces are cut apart anyway. A
 * patch whose inner vertices are flat unfolds without strain. Vertices on seams and borders keep
 * whatever curvature they need.
 *
 * The vertices move along their normals, by damped Gauss-Newton steps (Levenberg-Marquardt) on the
 * inner angle defects, each step a sparse system factored once through
 * `CGAL::Eigen_solver_traits` (Eigen's `SimplicialLDLT`). A step is kept only if it lowers the sum
 * of the squared defects, turns no face over and, after each vertex is brought back within its
 * distance bound, still lowers it. It stops when every inner defect is below \f$ \kappa / 2 \f$,
 * when no step lowers the defects any more (the bounds then hold the surface: the result says how
 * many inner vertices remain above \f$ \kappa \f$), or after `number_of_iterations` steps.
 *
 * The result is deterministic and does not depend on the number of threads. See
 * \ref DevApproxPiecesRefinement.
 *
 * \tparam TriangleMesh a model of `FaceListGraph`, `EdgeListGraph` and `HalfedgeListGraph`
 * \tparam FacePatchMap a model of `ReadablePropertyMap` with
 *         `boost::graph_traits<TriangleMesh>::%face_descriptor` as key type and an integer type as
 *         value type
 * \tparam NamedParameters a sequence of \ref bgl_namedparameters "Named Parameters"
 *
 * \param tmesh a triangle mesh; only its vertex positions change
 * \param face_patch_map the patch id of every face, in [0, number of faces)
 * \param np an optional sequence of \ref bgl_namedparameters "Named Parameters" among the ones
 *        listed below
 *
 * \cgalNamedParamsBegin
 *   \cgalParamNBegin{maximum_angle_defect}
 *     \cgalParamDescription{the bound \f$ \kappa \f$ on the |angle defect| of every inner vertex, in
 *       radians. The default is the acceptance of Zhao et al. (2022): a patch of 100 inner vertices
 *       at the bound holds a total curvature of 0.05, which flattens with an edge strain of about
 *       0.05 / 6\f$\pi\f$ = 0.27 %, within the default strain bound of the pieces.}
 *     \cgalParamType{`double`, \f$ > 0 \f$}
 *     \cgalParamDefault{`5e-4`}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{maximum_deviation}
 *     \cgalParamDescription{the bound \f$ d \f$ on the distance of every vertex from its reference
 *       position, in the mesh's units. A vertex that is already farther at the call (as after
 *       `developable_approximation()` with a larger bound) may stay where it is but not go farther.}
 *     \cgalParamType{`double`, \f$ > 0 \f$}
 *     \cgalParamDefault{1 % of the diagonal of the bounding box of the reference positions}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{reference_point_map}
 *     \cgalParamDescription{the positions the deviation is measured from, typically the points of
 *       the mesh before `developable_approximation()`, so that the bound holds against the user's
 *       input rather than against the approximation}
 *     \cgalParamType{a class model of `ReadablePropertyMap` with
 *       `boost::graph_traits<TriangleMesh>::%vertex_descriptor` as key type and `%Point_3` as value type}
 *     \cgalParamDefault{the positions of the vertices at the call}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{number_of_iterations}
 *     \cgalParamDescription{the largest number of Gauss-Newton steps}
 *     \cgalParamType{`unsigned int`, \f$ \ge 0 \f$}
 *     \cgalParamDefault{`50`}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{vertex_is_constrained_map}
 *     \cgalParamDescription{vertices that must not move; they keep their exact point}
 *     \cgalParamType{a class model of `ReadablePropertyMap` with
 *       `boost::graph_traits<TriangleMesh>::%vertex_descriptor` as key type and `bool` as value type}
 *     \cgalParamDefault{no constrained vertex}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{edge_is_constrained_map}
 *     \cgalParamDescription{user seams, as for `segment_developable_patches()`: a vertex on one is not
 *       an inner vertex}
 *     \cgalParamType{a class model of `ReadablePropertyMap` with
 *       `boost::graph_traits<TriangleMesh>::%edge_descriptor` as key type and `bool` as value type}
 *     \cgalParamDefault{no user seam}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{sharp_edge_angle}
 *     \cgalParamDescription{makes user seams of the edges whose two faces' normals differ by more
 *       than this angle, in degrees, as for `segment_developable_patches()`}
 *     \cgalParamType{`double`, in (0, 180)}
 *     \cgalParamDefault{no sharp edge is a seam}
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
 * \returns the number of steps, the largest inner defect before and after (for the whole mesh and
 * per patch), the number of inner vertices left above the bound and the largest deviation; a
 * status other than `SUCCESS` if the input is refused (no face, a face that is not a triangle, an
 * invalid halfedge structure, a non-finite coordinate or reference point, a parameter out of range,
 * a patch id out of range, a face index map that is not a numbering of the faces), in which case
 * `tmesh` is not modified.
 *
 * \cgalExample{Developable_approximation/developable_pieces_example.cpp}
 *
 * \sa `segment_developable_patches()`, `unfold_developable_patches()`
 */
template <typename TriangleMesh, typename FacePatchMap, typename NamedParameters = parameters::Default_named_parameters>
Developable_refinement_result refine_developable_patches(TriangleMesh& tmesh, const FacePatchMap& face_patch_map,
                                                         const NamedParameters& np = parameters::default_values())
{
  namespace impl = internal::Developable_patches;
  Developable_refinement_result result;
  impl::Refinement_input<TriangleMesh> in;
  if(!impl::read_refinement_input(tmesh, face_patch_map, np, in, result))
    return result;
  impl::Refinement_outcome outcome;
  impl::refine_patches(in.input, in.patches.patch_of, in.patches.faces.size(), in.reference, in.is_fixed, in.settings,
                       outcome);
  impl::report_refinement(outcome, result);
  impl::write_moved_points(tmesh, np, in, outcome.points);
  return result;
}

} // namespace Polygon_mesh_processing
} // namespace CGAL

#endif // CGAL_POLYGON_MESH_PROCESSING_REFINE_DEVELOPABLE_PATCHES_H
