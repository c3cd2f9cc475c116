// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// make_cut_pattern() and write_cut_pattern() of a mesh in one place: their named parameters read
// and checked, the mesh checked, the flat pieces read from the user's maps (flat_pieces.h), then
// the pattern made by the step that does not depend on the user's types (pattern_steps.h).

#ifndef CGAL_POLYGON_MESH_PROCESSING_INTERNAL_CUT_PATTERN_PATTERN_FROM_MESH_H
#define CGAL_POLYGON_MESH_PROCESSING_INTERNAL_CUT_PATTERN_PATTERN_FROM_MESH_H

#include <CGAL/Polygon_mesh_processing/Cut_pattern_result.h>
#include <CGAL/Polygon_mesh_processing/internal/Cut_pattern/cut_pattern_data.h>
#include <CGAL/Polygon_mesh_processing/internal/Cut_pattern/flat_pieces.h>
#include <CGAL/Polygon_mesh_processing/internal/Cut_pattern/pattern_options.h>
#include <CGAL/Polygon_mesh_processing/internal/Developable_common/mesh_checks.h>
#include <CGAL/Polygon_mesh_processing/internal/Developable_patches/fold_settings.h>
#ifdef CGAL_DEVELOPABLE_APPROXIMATION_USE_LIBRARY
#include <CGAL/Polygon_mesh_processing/internal/Cut_pattern/compiled_steps.h>
#else
#include <CGAL/Polygon_mesh_processing/internal/Cut_pattern/pattern_steps.h>
#endif

#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/Named_function_parameters.h>
#include <CGAL/property_map.h>

#include <boost/graph/graph_traits.hpp>

#include <vector>

namespace CGAL {
namespace Polygon_mesh_processing {
namespace internal {
namespace Cut_pattern {

// Fills `pattern` from the mesh; with `format` given, refuses first the sheets that its pages
// (`pdf_page`) cannot hold, so that no work is done for a file that cannot be written. Returns false, with
// `result` set and `pattern` empty, if anything is refused.
template <typename TriangleMesh, typename FacePatchMap, typename HalfedgeUVMap, typename NamedParameters>
bool pattern_from_mesh(const TriangleMesh& tmesh, const FacePatchMap& face_patch_map,
                       const HalfedgeUVMap& halfedge_uv_map, const NamedParameters& np, const Pattern_format* format,
                       Cut_pattern_pdf_page pdf_page, Pattern& pattern, Cut_pattern_result& result)
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  typedef boost::graph_traits<TriangleMesh> Graph_traits;
  typedef typename GetGeomTraits<TriangleMesh, NamedParameters>::type Geom_traits;
  typedef typename CGAL::internal_np::Lookup_named_param_def<
    CGAL::internal_np::edge_is_constrained_t, NamedParameters,
    Static_boolean_property_map<typename Graph_traits::edge_descriptor, false> >::type Seam_map;
  namespace common = Developable_common;

  pattern = Pattern();
  const Geom_traits gt = choose_parameter<Geom_traits>(get_parameter(np, CGAL::internal_np::geom_traits));
  const auto vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point),
                                    get_const_property_map(CGAL::vertex_point, tmesh));
  const Seam_map seams = choose_parameter<Seam_map>(get_parameter(np, CGAL::internal_np::edge_is_constrained));

  Developable_patches::Fold_settings folds;
  std::string fold_error;
  if(!Developable_patches::fold_settings(np, folds, fold_error))
    return common::refuse(result, Cut_pattern_status::INVALID_PARAMETER, fold_error);
  const Pattern_parameters given = pattern_parameters(np);
  Pattern_options options;
  double scale = 1;
  if(!make_pattern_options(given, options, scale, result) || (format && !check_sheet_for_pdf(*format, pdf_page, options, result)) ||
     !common::check_mesh<common::Faces_accepted::TRIANGLES>(tmesh, vpm, gt, "mesh", result))
    return false;
  std::vector<Flat_piece> pieces;
  if(!extract_flat_pieces(tmesh, face_patch_map, halfedge_uv_map, seams, vpm, gt, scale, folds.angle, pieces, result))
    return false;
  default_spacing_without_sheet(given, pieces, options);
  return make_pattern(pieces, options, pattern, result);
}

} // namespace Cut_pattern
} // namespace internal
} // namespace Polygon_mesh_processing
} // namespace CGAL

#endif // CGAL_POLYGON_MESH_PROCESSING_INTERNAL_CUT_PATTERN_PATTERN_FROM_MESH_H
