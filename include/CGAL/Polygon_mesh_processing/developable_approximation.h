// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Public API: developable_approximation(), piecewise developable approximation of a triangle mesh
// by Gauss image thinning (Binninger, Verhoeven, Herholz, Sorkine-Hornung, SGP 2021).

#ifndef CGAL_POLYGON_MESH_PROCESSING_DEVELOPABLE_APPROXIMATION_H
#define CGAL_POLYGON_MESH_PROCESSING_DEVELOPABLE_APPROXIMATION_H

#include <CGAL/Polygon_mesh_processing/Developable_approximation_named_parameters.h>
#include <CGAL/Polygon_mesh_processing/Developable_approximation_result.h>
#include <CGAL/Polygon_mesh_processing/internal/Developable_approximation/default_solver.h>
#ifdef CGAL_DEVELOPABLE_APPROXIMATION_USE_LIBRARY
#include <CGAL/Polygon_mesh_processing/internal/Developable_approximation/compiled_steps.h>
#include <CGAL/Polygon_mesh_processing/internal/Developable_approximation/parallel_loop.h>
#else
#include <CGAL/Polygon_mesh_processing/internal/Developable_approximation/flow_runs.h>
#endif
#include <CGAL/Polygon_mesh_processing/internal/Developable_approximation/mesh_indexing.h>
#include <CGAL/Polygon_mesh_processing/internal/Developable_approximation/parameter_checks.h>
#include <CGAL/Polygon_mesh_processing/internal/Developable_approximation/settings.h>
#include <CGAL/Polygon_mesh_processing/internal/Developable_approximation/user_coordinates.h>
#include <CGAL/Polygon_mesh_processing/internal/Developable_common/mesh_checks.h>

#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/boost/graph/properties.h>
#include <CGAL/Eigen_solver_traits.h>
#include <CGAL/Named_function_parameters.h>
#include <CGAL/property_map.h>
#include <CGAL/tags.h>

#include <Eigen/SparseCholesky>

#include <type_traits>
#include <vector>

namespace CGAL {
namespace Polygon_mesh_processing {

/*!
 * \ingroup PkgDevelopableApproximationRefApproximation
 *
 * \brief deforms `tmesh` into a nearby piecewise developable surface by Gauss image thinning.
 *
 * The method of Binninger et al., *Developable Approximation via Gauss Image Thinning* (SGP 2021),
 * alternates a local and a global step. The local step fits, for every face \f$ f \f$, a plane
 * through the origin to the normals of its neighbourhood (the faces within the radius \f$ r \f$ of
 * it on the surface and within the cone angle \f$ \omega \f$ of its normal), by weighted PCA, and
 * projects \f$ n_f \f$ onto it. The global step rotates every triangle onto its new normal and
 * stitches the triangles back together by a Poisson system with a data term \f$ \lambda_{pos} \f$
 * and a fairing term \f$ \lambda_{fair} \f$, whose matrix is that of the input and is factored
 * once. The cone angle of iteration \f$ k \f$ is \f$ \max(\omega_{start} \cdot decay^k,
 * \omega_{min}) \f$. The run stops after `number_of_iterations` iterations, or earlier when, the
 * cone angle having reached \f$ \omega_{min} \f$, the largest vertex displacement of an iteration
 * falls below `convergence_threshold`, or when the visitor asks. Beyond the paper,
 * `input_position_weight` pulls toward the input and `maximum_deviation` bounds how far a vertex
 * may move, by a fixed distance or by `maximum_deviation_ratio` times the distance the paper's flow
 * reaches on the mesh (`developable_approximation_quality_parameters()` combines them). The user manual
 * gives the formulas (\ref DevApproxMethod) and the effect of the parameters (\ref DevApproxAPI).
 *
 * Radii, displacements and thresholds are in the normalised frame of the paper (the mesh centred
 * at the centroid of its vertices and scaled so that its farthest vertex is at distance 0.5); the
 * result is written back in the user's coordinates. Only vertex positions change: connectivity,
 * the order of the elements and every property attached to the mesh are preserved. Borders,
 * several connected components, isolated vertices, degenerate faces and non-manifold vertices are
 * processed (\ref DevApproxResult). On every status but `SUCCESS`, a failure of the solver in the
 * middle of the run and an exception thrown by the visitor or the solver included, the mesh is
 * left exactly as it was; no non-finite coordinate is ever written. A visitor that returns
 * `false` stops the run successfully, with the mesh of that iteration. The result does not depend
 * on the number of threads.
 *
 * \tparam ConcurrencyTag enables sequential versus parallel computation of the local step.
 *         Possible values are `CGAL::Sequential_tag`, `CGAL::Parallel_tag` and
 *         `CGAL::Parallel_if_available_tag` (the default).
 * \tparam TriangleMesh a model of `FaceListGraph` and `MutableFaceGraph`, such as
 *         `CGAL::Surface_mesh` or `CGAL::Polyhedron_3`
 * \tparam NamedParameters a sequence of \ref bgl_namedparameters "Named Parameters"
 *
 * \param tmesh a triangle mesh, deformed in place
 * \param np an optional sequence of \ref bgl_namedparameters "Named Parameters" among the ones
 *        listed below
 *
 * \cgalNamedParamsBegin
 *   \cgalParamNBegin{number_of_iterations}
 *     \cgalParamDescription{the maximum number of local-global iterations}
 *     \cgalParamType{an integer, >= 0}
 *     \cgalParamDefault{`100`}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{minimum_cone_angle}
 *     \cgalParamDescription{\f$ \omega_{min} \f$, the smallest cone angle, in degrees; the main
 *       control of the result: larger values give fewer, larger developable pieces}
 *     \cgalParamType{`double`, in (0, 180], at most `initial_cone_angle`}
 *     \cgalParamDefault{`2.5`}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{initial_cone_angle}
 *     \cgalParamDescription{\f$ \omega_{start} \f$, the cone angle of the first iteration, in
 *       degrees; raise it (e.g. to 45) for noisy input}
 *     \cgalParamType{`double`, in (0, 180]}
 *     \cgalParamDefault{`25`}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{cone_angle_decay}
 *     \cgalParamDescription{the factor by which the cone angle shrinks at each iteration}
 *     \cgalParamType{`double`, in (0, 1]}
 *     \cgalParamDefault{`0.95`}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{neighborhood_radius}
 *     \cgalParamDescription{\f$ r \f$, the largest distance between the barycentres of a face and
 *       of a face of its neighbourhood, in normalised units}
 *     \cgalParamType{`double`, > 0}
 *     \cgalParamDefault{`0.1`}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{neighborhood_radius_in_edge_lengths}
 *     \cgalParamDescription{if given, \f$ r \f$ as a multiple of the mean edge length of the input,
 *       instead of `neighborhood_radius`: the neighbourhoods, and the time per face, then stay the
 *       same on a denser mesh (\ref DevApproxPerformanceRadius)}
 *     \cgalParamType{`double`, > 0}
 *     \cgalParamDefault{not used}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{weight_falloff}
 *     \cgalParamDescription{\f$ \sigma \f$, how slowly the weight of a normal falls off with its
 *       angle to the face normal, relative to the cone angle}
 *     \cgalParamType{`double`, > 0}
 *     \cgalParamDefault{`2`}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{position_weight}
 *     \cgalParamDescription{\f$ \lambda_{pos} \f$, the weight of the data term that keeps the
 *       vertices near their previous positions; `0` requires a constrained vertex in every
 *       connected component}
 *     \cgalParamType{`double`, >= 0}
 *     \cgalParamDefault{`1e-3`}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{fairing_weight}
 *     \cgalParamDescription{\f$ \lambda_{fair} \f$, the weight of the bi-Laplacian fairing term}
 *     \cgalParamType{`double`, >= 0}
 *     \cgalParamDefault{`1e-5`}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{convergence_threshold}
 *     \cgalParamDescription{once the cone angle has reached `minimum_cone_angle`, the run stops
 *       when the largest vertex displacement of an iteration, in normalised units, is below this
 *       value; `0` disables the test}
 *     \cgalParamType{`double`, >= 0}
 *     \cgalParamDefault{`1e-3`}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{input_position_weight}
 *     \cgalParamDescription{the weight of a data term toward the input positions (with the mass
 *       matrix of `position_weight`): the larger, the closer the result stays to the input}
 *     \cgalParamType{`double`, >= 0}
 *     \cgalParamDefault{`0`}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{maximum_deviation}
 *     \cgalParamDescription{the largest distance, in the units of the mesh, that a vertex may move
 *       from its input position (a vertex farther away after a global step is brought back onto
 *       that sphere); it also bounds the symmetric Hausdorff distance between input and result}
 *     \cgalParamType{`double`, > 0}
 *     \cgalParamDefault{no bound}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{maximum_deviation_ratio}
 *     \cgalParamDescription{if given, a bound that follows the mesh: the function first runs the
 *       flow at its defaults (the given `neighborhood_radius`, `weight_falloff` and `fairing_weight`,
 *       the default value of every other parameter), whose largest vertex deviation is \f$ D \f$;
 *       then it runs with the given parameters, starting from that result brought within
 *       \f$ \rho D \f$ of the input, and keeps every vertex within \f$ \rho D \f$ (within
 *       `maximum_deviation` if that is smaller). The visitor sees the iterations of both runs,
 *       numbered on (`Developable_approximation_iteration::in_reference_run` tells the first's),
 *       and a stop in the first run ends the call with that run's mesh; `number_of_iterations`
 *       bounds the second. Used by
 *       `developable_approximation_quality_parameters()`}
 *     \cgalParamType{`double` \f$ \rho \f$, > 0}
 *     \cgalParamDefault{not used: one run}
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
 *   \cgalParamNBegin{vertex_is_constrained_map}
 *     \cgalParamDescription{a property map marking the vertices that must not move; they keep
 *       their exact coordinates and the system is solved for the other vertices only}
 *     \cgalParamType{a class model of `ReadablePropertyMap` with
 *       `boost::graph_traits<TriangleMesh>::%vertex_descriptor` as key type and `bool` as value type}
 *     \cgalParamDefault{no vertex is constrained}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{sparse_linear_solver}
 *     \cgalParamDescription{the solver of the symmetric positive definite Poisson system,
 *       factored once and solved three times per iteration}
 *     \cgalParamType{a class model of `SparseLinearAlgebraWithFactorTraits_d`}
 *     \cgalParamDefault{`CGAL::Eigen_solver_traits<Eigen::SimplicialLDLT<CGAL::Eigen_sparse_matrix<double>::%EigenType> >`,
 *       ordered by METIS's nested dissection where \cgal's METIS support is enabled
 *       (`CGAL::METIS_support`), by Eigen's minimum degree otherwise}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{visitor}
 *     \cgalParamDescription{called after each iteration with a
 *       `Developable_approximation_iteration`; returning `false` stops the run (successfully); a
 *       visitor with state is passed with `std::ref` (\ref DevApproxVisitor)}
 *     \cgalParamType{a callable `bool(const Developable_approximation_iteration&)`}
 *     \cgalParamDefault{no visitor}
 *   \cgalParamNEnd
 * \cgalNamedParamsEnd
 *
 * This package's parameters (`minimum_cone_angle`, ...) start a chain from `CGAL::parameters::`
 * and can be followed by \cgal's, e.g.
 * `CGAL::parameters::minimum_cone_angle(5).number_of_iterations(200).vertex_is_constrained_map(m)`;
 * see `Developable_approximation_named_parameters`.
 *
 * \pre `tmesh` is a valid triangle mesh (`CGAL::is_valid_polygon_mesh()`, isolated vertices
 * allowed) with at least one face and finite coordinates; every named parameter is in its range,
 * `minimum_cone_angle` is at most `initial_cone_angle`, and with `position_weight` 0 every
 * connected component has a constrained vertex. All are checked before anything is computed: a call
 * that breaks one is refused with a status and a message, and writes nothing.
 *
 * \returns a `Developable_approximation_result`, which converts to `true` exactly when the mesh
 *          was deformed
 *
 * \cgalExample{Developable_approximation/developable_approximation_example.cpp}
 */
template <typename ConcurrencyTag = CGAL::Parallel_if_available_tag,
          typename TriangleMesh,
          typename NamedParameters = parameters::Default_named_parameters>
Developable_approximation_result
developable_approximation(TriangleMesh& tmesh,
                          const NamedParameters& np = parameters::default_values())
{
#ifndef CGAL_LINKED_WITH_TBB
  static_assert(!std::is_convertible<ConcurrencyTag, CGAL::Parallel_tag>::value,
                "Parallel_tag is enabled but TBB is unavailable.");
#endif
  using parameters::choose_parameter;
  using parameters::get_parameter;
  namespace impl = internal::Developable_approximation;
  namespace common = internal::Developable_common;

  typedef typename boost::graph_traits<TriangleMesh>::vertex_descriptor vertex_descriptor;
  typedef typename GetGeomTraits<TriangleMesh, NamedParameters>::type Geom_traits;
  typedef typename GetVertexPointMap<TriangleMesh, NamedParameters>::type Vertex_point_map;
  typedef typename CGAL::internal_np::Lookup_named_param_def<
    CGAL::internal_np::vertex_is_constrained_t, NamedParameters,
    Static_boolean_property_map<vertex_descriptor, false> >::type Vertex_is_constrained_map;
  typedef typename GetSolver<NamedParameters, impl::Default_solver>::type Sparse_solver;
  typedef typename CGAL::internal_np::Lookup_named_param_def<
    CGAL::internal_np::visitor_t, NamedParameters, impl::Continue_always>::type Visitor;

  const Geom_traits gt = choose_parameter<Geom_traits>(get_parameter(np, CGAL::internal_np::geom_traits));
  const Vertex_point_map vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point),
                                                get_property_map(CGAL::vertex_point, tmesh));
  const Vertex_is_constrained_map is_constrained =
    choose_parameter<Vertex_is_constrained_map>(get_parameter(np, CGAL::internal_np::vertex_is_constrained));

  Developable_approximation_result result;
  const impl::Settings settings = impl::settings_from_named_parameters(np);
  if(!impl::check_settings(settings, result) ||
     !common::check_mesh<common::Faces_accepted::TRIANGLES>(tmesh, vpm, gt, "mesh", result))
    return result;

  std::vector<vertex_descriptor> vertex_of; // of each internal vertex index
  const impl::Indexed_mesh mesh = impl::make_indexed_mesh(tmesh, vpm, is_constrained, gt, vertex_of);
  impl::report_normalization(mesh.normalization, result);
  impl::Settings resolved;
  if(!impl::resolve_settings(settings, mesh, resolved, result))
    return result;

  Visitor visitor = choose_parameter<Visitor>(get_parameter(np, CGAL::internal_np::visitor));
#ifdef CGAL_DEVELOPABLE_APPROXIMATION_USE_LIBRARY
  // The compiled library runs the flow with the default solver (see the manual's section on it).
  static_assert(std::is_same<Sparse_solver, impl::Default_solver>::value,
                "developable_approximation(): with CGAL::Developable_approximation_library linked "
                "(CGAL_DEVELOPABLE_APPROXIMATION_USE_LIBRARY), the named parameter sparse_linear_solver takes the "
                "default solver only; link CGAL::Developable_approximation alone (header-only) to use another");
  std::vector<Eigen::Vector3d> points;
  impl::run_flow_with_default_solver(
    mesh, resolved, impl::runs_in_parallel<ConcurrencyTag>(),
    [&visitor](const Developable_approximation_iteration& iteration) { return bool(visitor(iteration)); }, result,
    points);
  if(result)
    impl::write_points_back(points, mesh, vertex_of, vpm, result);
#else
  const Sparse_solver solver = choose_parameter<Sparse_solver>(get_parameter(np, CGAL::internal_np::sparse_linear_solver));
  std::vector<Eigen::Vector3d> points;
  impl::run_developability_flow<Sparse_solver, ConcurrencyTag>(mesh, resolved, solver, visitor, result, points);
  if(result)
    impl::write_points_back(points, mesh, vertex_of, vpm, result);
#endif
  return result;
}

} // namespace Polygon_mesh_processing
} // namespace CGAL

#endif // CGAL_POLYGON_MESH_PROCESSING_DEVELOPABLE_APPROXIMATION_H
