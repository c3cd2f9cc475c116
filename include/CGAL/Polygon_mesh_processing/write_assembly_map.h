// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Public API: write_assembly_map(), a page of views of the model with its pieces coloured and
// numbered as on the cut pattern, so that whoever assembles the cut pieces sees which goes where.

#ifndef CGAL_POLYGON_MESH_PROCESSING_WRITE_ASSEMBLY_MAP_H
#define CGAL_POLYGON_MESH_PROCESSING_WRITE_ASSEMBLY_MAP_H

#include <CGAL/Polygon_mesh_processing/Assembly_map_result.h>
#include <CGAL/Polygon_mesh_processing/Developable_approximation_named_parameters.h>
#include <CGAL/Polygon_mesh_processing/internal/Cut_pattern/assembly_map_input.h>
#ifdef CGAL_DEVELOPABLE_APPROXIMATION_USE_LIBRARY
#include <CGAL/Polygon_mesh_processing/internal/Cut_pattern/assembly_map_compiled_steps.h>
#else
#include <CGAL/Polygon_mesh_processing/internal/Cut_pattern/assembly_map_steps.h>
#endif
#include <CGAL/Polygon_mesh_processing/internal/Developable_common/indexed_triangle_mesh.h>
#include <CGAL/Polygon_mesh_processing/internal/Developable_common/mesh_checks.h>
#include <CGAL/Polygon_mesh_processing/internal/Developable_common/outcome.h>
#include <CGAL/Polygon_mesh_processing/internal/Developable_common/patch_ids.h>

#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/Named_function_parameters.h>
#include <CGAL/property_map.h>

#include <boost/graph/graph_traits.hpp>

#include <string>
#include <vector>

namespace CGAL {
namespace Polygon_mesh_processing {

/*!
 * \ingroup PkgDevelopableApproximationRefPatterns
 *
 * \brief writes to `filename` (SVG, extension `.svg`) a page of views of `tmesh` on which every
 * piece of `face_patch_map` is coloured and numbered with the number that `make_cut_pattern()`
 * gives it and the cut pattern writes in its middle (in an order to assemble the pieces;
 * `Assembly_map_result::piece_numbers` lists them by patch id): an assembly map, which shows
 * where each cut piece goes on the model.
 *
 * The page (in millimetres, about 430 mm wide) holds eight orthographic views in two rows: front
 * (seen from \f$ -y \f$), right (\f$ +x \f$), top (\f$ +z \f$) and an oblique view from the
 * \f$ (+x, -y, +z) \f$ corner, then back, left, bottom and the opposite oblique view, so that every
 * side of the model is seen (\f$ z \f$ is taken as up). In each view the faces are filled with a
 * colour per piece, lit by their normal; hidden faces are removed exactly; the piece borders (the
 * mesh's border, the edges between two patches and the seams of `edge_is_constrained_map`) are
 * drawn as dark lines; and each piece's number is written on the largest part of the piece that
 * the view shows, at least 3.2 mm high, clear of the other numbers. A piece too small for its
 * number on every view gets it once beside the model, with a thin line to the piece. See
 * \ref DevApproxAssemblyMap.
 *
 * \tparam TriangleMesh a model of `FaceListGraph`, `EdgeListGraph` and `HalfedgeListGraph`
 * \tparam FacePatchMap a model of `ReadablePropertyMap` with
 *         `boost::graph_traits<TriangleMesh>::%face_descriptor` as key type and an integer type as
 *         value type
 * \tparam NamedParameters a sequence of \ref bgl_namedparameters "Named Parameters"
 *
 * \param filename the file to write, ending in `.svg`
 * \param tmesh a triangle mesh; it is not modified
 * \param face_patch_map the patch id of every face, from `0` to `num_faces(tmesh) - 1`, as
 *        `segment_developable_patches()` fills it
 * \param np an optional sequence of \ref bgl_namedparameters "Named Parameters" among the ones
 *        listed below
 *
 * \cgalNamedParamsBegin
 *   \cgalParamNBegin{edge_is_constrained_map}
 *     \cgalParamDescription{the seams cut inside patches (the `edge_is_seam_map` filled by
 *       `segment_developable_patches()`), drawn as piece borders; edges between two patches are
 *       drawn in any case}
 *     \cgalParamType{a class model of `ReadablePropertyMap` with
 *       `boost::graph_traits<TriangleMesh>::%edge_descriptor` as key type and `bool` as value type}
 *     \cgalParamDefault{no seam inside patches}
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
 * \cgalNamedParamsEnd
 *
 * \pre `filename` ends in `.svg`, `tmesh` is a valid triangle mesh
 * (`CGAL::is_valid_polygon_mesh()`, isolated vertices allowed) with at least one face and finite
 * coordinates, and every patch id is in [0, `num_faces(tmesh)`). All are checked before anything is
 * computed: a call that breaks one is refused with a status and a message, and writes nothing.
 *
 * \returns the number of pieces, how many are numbered on some view, those seen but left without
 * a number (no room on them nor beside the model) and those seen nowhere, the page size, and a
 * report per view; a status other
 * than `SUCCESS` and a message if nothing was written: a file name that does not end in `.svg`, a
 * mesh that is empty, invalid, not made of triangles or with a non-finite coordinate (checked as
 * `write_cut_pattern()` does), a patch id out of range, or a file that cannot be written. The
 * file is written under a temporary name and renamed over `filename` when complete (an existing
 * file is replaced), so that no partial file is left.
 *
 * \cgalExample{Developable_approximation/developable_pieces_example.cpp}
 *
 * \sa `write_cut_pattern()`, `segment_developable_patches()`
 */
template <typename TriangleMesh, typename FacePatchMap, typename NamedParameters = parameters::Default_named_parameters>
Assembly_map_result write_assembly_map(const std::string& filename, const TriangleMesh& tmesh,
                                       const FacePatchMap& face_patch_map,
                                       const NamedParameters& np = parameters::default_values())
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  typedef boost::graph_traits<TriangleMesh> Graph_traits;
  typedef typename GetGeomTraits<TriangleMesh, NamedParameters>::type Geom_traits;
  typedef typename CGAL::internal_np::Lookup_named_param_def<
    CGAL::internal_np::edge_is_constrained_t, NamedParameters,
    Static_boolean_property_map<typename Graph_traits::edge_descriptor, false> >::type Seam_map;
  namespace impl = internal::Cut_pattern;
  namespace common = internal::Developable_common;

  const Geom_traits gt = choose_parameter<Geom_traits>(get_parameter(np, CGAL::internal_np::geom_traits));
  const auto vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point),
                                    get_const_property_map(CGAL::vertex_point, tmesh));
  const Seam_map seams = choose_parameter<Seam_map>(get_parameter(np, CGAL::internal_np::edge_is_constrained));

  Assembly_map_result result;
  const std::string extension = filename.size() >= 4 ? filename.substr(filename.size() - 4) : std::string();
  if(extension != ".svg" && extension != ".SVG")
  {
    common::refuse(result, Assembly_map_status::INVALID_PARAMETER,
                   "the assembly map's file name must end in .svg, got \"" + filename + "\"");
    return result;
  }
  if(!common::check_mesh<common::Faces_accepted::TRIANGLES>(tmesh, vpm, gt, "mesh", result))
    return result;

  std::vector<typename Graph_traits::face_descriptor> faces_in_order;
  for(auto f : faces(tmesh))
    faces_in_order.push_back(f);
  impl::Assembly_map_input input;
  common::Mesh_descriptors<TriangleMesh> descriptors;
  common::index_triangle_mesh(tmesh, vpm, gt, faces_in_order, input.mesh, descriptors);
  common::Patches_of_faces patches;
  std::string error;
  if(!common::read_patch_ids(descriptors.faces, face_patch_map, patches, error))
  {
    common::refuse(result, Assembly_map_status::INVALID_PARAMETER, error);
    return result;
  }
  input.patch_of = std::move(patches.patch_of);
  input.number_of_patches = patches.faces.size();
  for(const auto& e : descriptors.edges)
    input.edge_is_seam.push_back(get(seams, e) ? 1 : 0);
  impl::make_and_write_assembly_map(input, filename, result);
  return result;
}

} // namespace Polygon_mesh_processing
} // namespace CGAL

#endif // CGAL_POLYGON_MESH_PROCESSING_WRITE_ASSEMBLY_MAP_H
