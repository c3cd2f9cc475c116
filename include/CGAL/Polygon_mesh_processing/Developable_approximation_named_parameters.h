// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The named parameters of the package's functions: the pack type that carries them through chains
// mixed with CGAL's own parameters.
//
// CGAL 5.5 and 6.0 have no public hook for a third-party package to add named parameters. This
// header adds them the way CGAL itself builds its list: a class template that derives from
// `CGAL::Named_function_parameters` (so `get_parameter()`, `choose_parameter()` and
// `Lookup_named_param_def` work on it unchanged) and re-declares every CGAL member function so that
// a chain started with one of this package's parameters keeps the derived type, and so keeps this
// package's members, whatever CGAL parameters come next.

#ifndef CGAL_POLYGON_MESH_PROCESSING_DEVELOPABLE_APPROXIMATION_NAMED_PARAMETERS_H
#define CGAL_POLYGON_MESH_PROCESSING_DEVELOPABLE_APPROXIMATION_NAMED_PARAMETERS_H

#include <CGAL/Polygon_mesh_processing/internal/Developable_common/named_parameter_tags.h>

#include <CGAL/Named_function_parameters.h>

#include <functional>

namespace CGAL {
namespace Polygon_mesh_processing {

/*!
 * \ingroup PkgDevelopableApproximationRefApproximation
 * The named-parameter pack returned by this package's parameter functions, such as
 * `CGAL::parameters::minimum_cone_angle()`. It is a `CGAL::Named_function_parameters` and offers
 * every member function of CGAL's packs plus this package's, so that one chain can mix both:
 * \code
 * CGAL::parameters::minimum_cone_angle(5).neighborhood_radius(0.05)
 *                  .number_of_iterations(200).vertex_is_constrained_map(is_fixed)
 * \endcode
 *
 * <b>A chain that starts with a \cgal parameter cannot go on with this package's.</b>
 * `CGAL::parameters::number_of_iterations(50)` is a plain \cgal pack, and \cgal (5.5 and 6.0)
 * gives a package outside \cgal no way to add members to it: such a chain is accepted by
 * `developable_approximation()`, but `.minimum_cone_angle(5)` after it does not compile. Start
 * the chain with `CGAL::parameters::developable_approximation_parameters()` instead, an empty pack
 * of this type:
 * \code
 * CGAL::parameters::developable_approximation_parameters().number_of_iterations(50).minimum_cone_angle(5)
 * \endcode
 */
template <typename T, typename Tag, typename Base = CGAL::internal_np::No_property>
struct Developable_approximation_named_parameters
  : CGAL::Named_function_parameters<T, Tag, Base>
{
  typedef CGAL::Named_function_parameters<T, Tag, Base> CGAL_parameters;
  typedef Developable_approximation_named_parameters<T, Tag, Base> self;

  Developable_approximation_named_parameters() : CGAL_parameters() {}
  Developable_approximation_named_parameters(const T& value) : CGAL_parameters(value) {}
  Developable_approximation_named_parameters(const T& value, const Base& rest) : CGAL_parameters(value, rest) {}

  /// \cond SKIP_IN_MANUAL
  // CGAL's members, re-declared to return this class. CGAL 6 lists its parameters with five
  // macros (by value, by const reference, by reference); CGAL 5.5 uses only the first.
#define CGAL_add_named_parameter(X, Y, Z)                                                 \
  template <typename K>                                                                   \
  Developable_approximation_named_parameters<K, CGAL::internal_np::X, self>               \
  Z(const K& k) const                                                                     \
  {                                                                                       \
    return Developable_approximation_named_parameters<K, CGAL::internal_np::X, self>(k, *this); \
  }
#define CGAL_add_named_parameter_with_compatibility(X, Y, Z) CGAL_add_named_parameter(X, Y, Z)
#define CGAL_add_extra_named_parameter_with_compatibility(X, Y, Z) CGAL_add_named_parameter(X, Y, Z)
#define CGAL_add_named_parameter_with_compatibility_cref_only(X, Y, Z)                    \
  template <typename K>                                                                   \
  Developable_approximation_named_parameters<std::reference_wrapper<const K>,             \
                                             CGAL::internal_np::X, self>                  \
  Z(const K& k) const                                                                     \
  {                                                                                       \
    return Developable_approximation_named_parameters<std::reference_wrapper<const K>,    \
                                                      CGAL::internal_np::X, self>(std::cref(k), *this); \
  }
#define CGAL_add_named_parameter_with_compatibility_ref_only(X, Y, Z)                     \
  template <typename K>                                                                   \
  Developable_approximation_named_parameters<std::reference_wrapper<K>,                   \
                                             CGAL::internal_np::X, self>                  \
  Z(K& k) const                                                                           \
  {                                                                                       \
    return Developable_approximation_named_parameters<std::reference_wrapper<K>,          \
                                                      CGAL::internal_np::X, self>(std::ref(k), *this); \
  }
#include <CGAL/STL_Extension/internal/parameters_interface.h>
#undef CGAL_add_named_parameter
#undef CGAL_add_named_parameter_with_compatibility
#undef CGAL_add_extra_named_parameter_with_compatibility
#undef CGAL_add_named_parameter_with_compatibility_cref_only
#undef CGAL_add_named_parameter_with_compatibility_ref_only

  // This package's members. The values are stored as given; they are validated by the functions
  // that read them, which refuse out-of-range values with a status.
#define CGAL_DEVELOPABLE_APPROXIMATION_DECLARE_MEMBER(X, Y, Z)                             \
  Developable_approximation_named_parameters<double, internal::Developable_common::internal_np::X, self>                 \
  Z(double value) const                                                                    \
  {                                                                                        \
    return Developable_approximation_named_parameters<double, internal::Developable_common::internal_np::X, self>(value, *this); \
  }
  CGAL_DEVELOPABLE_PARAMETERS(CGAL_DEVELOPABLE_APPROXIMATION_DECLARE_MEMBER)
#undef CGAL_DEVELOPABLE_APPROXIMATION_DECLARE_MEMBER
#define CGAL_DEVELOPABLE_APPROXIMATION_DECLARE_MAP_MEMBER(X, Y, Z)                         \
  template <typename Map>                                                                  \
  Developable_approximation_named_parameters<Map, internal::Developable_common::internal_np::X, self> \
  Z(const Map& map) const                                                                  \
  {                                                                                        \
    return Developable_approximation_named_parameters<Map, internal::Developable_common::internal_np::X, self>(map, *this); \
  }
  CGAL_DEVELOPABLE_MAP_PARAMETERS(CGAL_DEVELOPABLE_APPROXIMATION_DECLARE_MAP_MEMBER)
#undef CGAL_DEVELOPABLE_APPROXIMATION_DECLARE_MAP_MEMBER
  /// \endcond
};

} // namespace Polygon_mesh_processing

namespace parameters {

/// \cond SKIP_IN_MANUAL
// Free functions that start a chain, beside CGAL's own (`CGAL::parameters::` and its alias
// `CGAL::Polygon_mesh_processing::parameters::`).
#define CGAL_DEVELOPABLE_APPROXIMATION_DECLARE_FREE_FUNCTION(X, Y, Z)                               \
  inline Polygon_mesh_processing::Developable_approximation_named_parameters<                       \
    double, Polygon_mesh_processing::internal::Developable_common::internal_np::X>                                                \
  Z(double value)                                                                                   \
  {                                                                                                 \
    return Polygon_mesh_processing::Developable_approximation_named_parameters<                     \
      double, Polygon_mesh_processing::internal::Developable_common::internal_np::X>(value);                                      \
  }
CGAL_DEVELOPABLE_PARAMETERS(CGAL_DEVELOPABLE_APPROXIMATION_DECLARE_FREE_FUNCTION)
#undef CGAL_DEVELOPABLE_APPROXIMATION_DECLARE_FREE_FUNCTION
#define CGAL_DEVELOPABLE_APPROXIMATION_DECLARE_MAP_FREE_FUNCTION(X, Y, Z)                           \
  template <typename Map>                                                                           \
  Polygon_mesh_processing::Developable_approximation_named_parameters<                              \
    Map, Polygon_mesh_processing::internal::Developable_common::internal_np::X>                     \
  Z(const Map& map)                                                                                 \
  {                                                                                                 \
    return Polygon_mesh_processing::Developable_approximation_named_parameters<                     \
      Map, Polygon_mesh_processing::internal::Developable_common::internal_np::X>(map);             \
  }
CGAL_DEVELOPABLE_MAP_PARAMETERS(CGAL_DEVELOPABLE_APPROXIMATION_DECLARE_MAP_FREE_FUNCTION)
#undef CGAL_DEVELOPABLE_APPROXIMATION_DECLARE_MAP_FREE_FUNCTION
/// \endcond

/*!
 * \ingroup PkgDevelopableApproximationRefApproximation
 * An empty pack of this package's type: the way to start a chain with a \cgal parameter and go on
 * with this package's, e.g.
 * `CGAL::parameters::developable_approximation_parameters().number_of_iterations(50).minimum_cone_angle(5)`
 * (`CGAL::parameters::number_of_iterations(50).minimum_cone_angle(5)` does not compile; see
 * `CGAL::Polygon_mesh_processing::Developable_approximation_named_parameters`).
 */
inline Polygon_mesh_processing::Developable_approximation_named_parameters<
  bool, CGAL::internal_np::all_default_t>
developable_approximation_parameters()
{
  return Polygon_mesh_processing::Developable_approximation_named_parameters<
    bool, CGAL::internal_np::all_default_t>();
}

/*!
 * \ingroup PkgDevelopableApproximationRefApproximation
 * The <em>quality preset</em>: a result as developable as the paper's, or more, and less than half
 * as far from the input, with no figure to give. Its bound follows the mesh: the function first
 * runs the flow at its defaults (the paper's parameters), which measures the largest distance
 * \f$ D \f$ the flow moves a vertex of this mesh, then runs again from that result brought within
 * \f$ 0.37\,D \f$ of the input, and keeps every vertex within it (`maximum_deviation_ratio(0.37)`).
 * The second run pulls toward the input (`position_weight(0).input_position_weight(10)`), starts at
 * the cone angle 20 degrees and stops at 5 (`initial_cone_angle(20).minimum_cone_angle(5)`), with a
 * finer convergence test (`convergence_threshold(2e-4)`) and at most 36 iterations
 * (`number_of_iterations(36)`); both runs together take 1.6 to 1.9 times as long as a run at the
 * defaults. \ref DevApproxSteering gives
 * its measured effect, on the meshes it was developed on and on meshes it was not tuned on.
 * Further parameters chain on, and override the preset's; a `maximum_deviation(d)` chained on
 * bounds the result by \f$ \min(d, 0.37\,D) \f$:
 * \code
 * CGAL::parameters::developable_approximation_quality_parameters().maximum_deviation(0.5)
 * \endcode
 */
inline auto developable_approximation_quality_parameters()
{
  return developable_approximation_parameters()
    .minimum_cone_angle(5)
    .initial_cone_angle(20)
    .position_weight(0)
    .input_position_weight(10)
    .convergence_threshold(2e-4)
    .number_of_iterations(36)
    .maximum_deviation_ratio(0.37);
}

/*!
 * \ingroup PkgDevelopableApproximationRefApproximation
 * The quality preset with a fixed tolerance: one run from the input in which no vertex moves
 * farther than `maximum_deviation` from its input position, in the mesh's units. Compared with the
 * defaults (the paper's parameters), the cone angle stops at `minimum_cone_angle(5)`, the data
 * term pulls toward the input (`position_weight(0).input_position_weight(10)`) and the convergence
 * test is finer (`convergence_threshold(1e-4)`). Where the user has a tolerance, this gives the
 * most developable result within it; without one, the preset without argument chooses the bound
 * from the mesh. Further parameters chain on, and override the preset's:
 * \code
 * CGAL::parameters::developable_approximation_quality_parameters(0.5).number_of_iterations(200)
 * \endcode
 * A `maximum_deviation` that is not \f$ > 0 \f$ makes the function refuse the run with
 * `INVALID_PARAMETER`, as for any invalid parameter.
 */
inline auto developable_approximation_quality_parameters(double maximum_deviation)
{
  return developable_approximation_parameters()
    .minimum_cone_angle(5)
    .position_weight(0)
    .input_position_weight(10)
    .convergence_threshold(1e-4)
    .maximum_deviation(maximum_deviation);
}

} // namespace parameters
} // namespace CGAL

#undef CGAL_DEVELOPABLE_PARAMETERS
#undef CGAL_DEVELOPABLE_MAP_PARAMETERS

#endif // CGAL_POLYGON_MESH_PROCESSING_DEVELOPABLE_APPROXIMATION_NAMED_PARAMETERS_H
