// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Public API: write_developability_picture(), a picture to look at rather than read: the input and
// the result side by side, shaded by the angle defect of their vertices, and the result's pieces.

#ifndef CGAL_POLYGON_MESH_PROCESSING_WRITE_DEVELOPABILITY_PICTURE_H
#define CGAL_POLYGON_MESH_PROCESSING_WRITE_DEVELOPABILITY_PICTURE_H

#include <CGAL/Polygon_mesh_processing/Developability_picture_result.h>
#include <CGAL/Polygon_mesh_processing/Developable_approximation_named_parameters.h>
#include <CGAL/Polygon_mesh_processing/internal/Developability_measures/picture_input.h>
#ifdef CGAL_DEVELOPABLE_APPROXIMATION_USE_LIBRARY
#include <CGAL/Polygon_mesh_processing/internal/Developability_measures/picture_compiled_steps.h>
#else
#include <CGAL/Polygon_mesh_processing/internal/Developability_measures/picture_steps.h>
#endif
#include <CGAL/Polygon_mesh_processing/internal/Developable_common/mesh_checks.h>
#include <CGAL/Polygon_mesh_processing/internal/Developable_common/named_parameter_tags.h>
#include <CGAL/Polygon_mesh_processing/internal/Developable_common/outcome.h>
#include <CGAL/Polygon_mesh_processing/internal/Developable_common/patch_ids.h>

#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/Named_function_parameters.h>
#include <CGAL/property_map.h>

#include <boost/graph/graph_traits.hpp>

#include <cmath>
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

namespace CGAL {
namespace Polygon_mesh_processing {

/*!
 * \ingroup PkgDevelopableApproximationRefMeasures
 *
 * \brief writes to `filename` a picture of `input` and `result` side by side, shaded by the angle
 * defect of their vertices on one colour scale, and, if `np_result` has a `face_patch_map`, a
 * third panel with the pieces of `result`, each in its colour, the seams drawn as thick lines and
 * the folds of `edge_fold_angle_map` as fold lines.
 *
 * The format is that of the extension: `.svg` (in millimetres, about 260 mm wide with two panels,
 * 390 mm with three), or `.png` (the same drawing at 5 pixels per millimetre, about 1300 or 1950
 * pixels wide) if the package was built with cairo (`CGAL_DEVELOPABLE_APPROXIMATION_WITH_CAIRO`,
 * as for PDF cut patterns). All panels share one orthographic view and one scale: \f$ +y \f$ up,
 * the model seen from \f$ +z \f$ (or from \f$ +x \f$ if it is deeper along \f$ z \f$ than wide
 * along \f$ x \f$), turned 30 degrees and seen from 20 degrees above. Hidden faces are removed
 * exactly, as on the assembly map
 * (`write_assembly_map()`). A face is shaded by the mean |angle defect| of its corners (0 for a
 * vertex that is not interior), from pale blue-grey (developable) to dark red at the scale's
 * maximum, the 90th percentile of the input's |angle defects| (at least 4 times
 * `angle_defect_threshold`); each panel's title gives the share of its interior vertices that
 * are developable, as `angle_defect_statistics()` counts them. See \ref DevApproxMeasures.
 *
 * \note A model made with \f$ z \f$ up (as in CAD) is drawn on its side; `write_assembly_map()`
 * shows every side.
 *
 * \tparam TriangleMesh a model of `FaceListGraph`
 * \tparam NamedParameters1 a sequence of \ref bgl_namedparameters "Named Parameters"
 * \tparam NamedParameters2 a sequence of \ref bgl_namedparameters "Named Parameters"
 *
 * \param filename the file to write, ending in `.svg` or `.png`
 * \param input the mesh before the approximation (or any mesh to compare `result` with)
 * \param result the mesh after it
 * \param np_input an optional sequence of \ref bgl_namedparameters "Named Parameters" for `input`:
 *        `vertex_point_map` and `geom_traits`
 * \param np_result an optional sequence of \ref bgl_namedparameters "Named Parameters" for
 *        `result`, among the ones listed below
 *
 * \cgalNamedParamsBegin
 *   \cgalParamNBegin{vertex_point_map}
 *     \cgalParamDescription{a property map associating points to the vertices of `input` (in
 *       `np_input`) or of `result` (in `np_result`)}
 *     \cgalParamType{a class model of `ReadablePropertyMap` with
 *       `boost::graph_traits<TriangleMesh>::%vertex_descriptor` as key type and `%Point_3` as value type}
 *     \cgalParamDefault{`boost::get(CGAL::vertex_point, input)`, `boost::get(CGAL::vertex_point, result)`}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{geom_traits}
 *     \cgalParamDescription{an instance of a geometric traits class, for each mesh; its `FT` must
 *       convert to `double` with `CGAL::to_double()`}
 *     \cgalParamType{a class model of `Kernel`}
 *     \cgalParamDefault{a \cgal Kernel deduced from the point type, using `CGAL::Kernel_traits`}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{angle_defect_threshold}
 *     \cgalParamDescription{a vertex whose |angle defect| is below it is developable, in radians}
 *     \cgalParamType{`double`}
 *     \cgalParamDefault{`1e-3`}
 *     \cgalParamExtra{read from `np_result`, for both meshes; at least 0}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{face_patch_map}
 *     \cgalParamDescription{the pieces of `result`: a patch id per face, as
 *       `segment_developable_patches()` and `merge_developable_patches()` fill it}
 *     \cgalParamType{a class model of `ReadablePropertyMap` with
 *       `boost::graph_traits<TriangleMesh>::%face_descriptor` as key type and an integer type as value type}
 *     \cgalParamDefault{none: no pieces panel}
 *     \cgalParamExtra{read from `np_result`; every id must be in [0, number of faces)}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{edge_fold_angle_map}
 *     \cgalParamDescription{the folds inside the pieces: for every edge its fold angle in degrees,
 *       positive for a mountain fold and negative for a valley fold, `0` for an edge that is not a
 *       fold, as `unfold_developable_patches()` writes it; drawn in the pieces panel in the cut
 *       pattern's conventions (mountain dash-dot, valley dashed)}
 *     \cgalParamType{a class model of `ReadablePropertyMap` with
 *       `boost::graph_traits<TriangleMesh>::%edge_descriptor` as key type and `double` as value type}
 *     \cgalParamDefault{no fold is drawn}
 *     \cgalParamExtra{read from `np_result`, with `face_patch_map` only}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{edge_is_constrained_map}
 *     \cgalParamDescription{the seams inside the patches of `face_patch_map` (as
 *       `segment_developable_patches()` marks them), drawn as piece borders}
 *     \cgalParamType{a class model of `ReadablePropertyMap` with
 *       `boost::graph_traits<TriangleMesh>::%edge_descriptor` as key type and `bool` as value type}
 *     \cgalParamDefault{no seam inside a patch}
 *     \cgalParamExtra{read from `np_result`}
 *   \cgalParamNEnd
 * \cgalNamedParamsEnd
 *
 * \pre both meshes are valid triangle meshes (isolated vertices allowed) with at least one face and
 * finite coordinates; `filename` ends in `.svg`, or in `.png` in a build with cairo;
 * `angle_defect_threshold` is at least 0; every patch id is in [0, number of faces). All are
 * checked: a call that breaks one is refused with a status and a message, and writes no file.
 *
 * \returns what was drawn (the panels' titles and figures, the colour scale, the size), or a
 * status other than `SUCCESS` and the reason
 *
 * \cgalExample{Developable_approximation/developable_measures_example.cpp}
 *
 * \sa `angle_defect_statistics()`, `write_assembly_map()`
 */
template <typename TriangleMesh, typename NamedParameters1 = parameters::Default_named_parameters,
          typename NamedParameters2 = parameters::Default_named_parameters>
Developability_picture_result
write_developability_picture(const std::string& filename, const TriangleMesh& input, const TriangleMesh& result,
                             const NamedParameters1& np_input = parameters::default_values(),
                             const NamedParameters2& np_result = parameters::default_values())
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  using parameters::is_default_parameter;
  typedef boost::graph_traits<TriangleMesh> Graph_traits;
  typedef typename GetGeomTraits<TriangleMesh, NamedParameters1>::type Input_traits;
  typedef typename GetGeomTraits<TriangleMesh, NamedParameters2>::type Result_traits;
  typedef typename CGAL::internal_np::Lookup_named_param_def<
    CGAL::internal_np::edge_is_constrained_t, NamedParameters2,
    Static_boolean_property_map<typename Graph_traits::edge_descriptor, false> >::type Seam_map;
  typedef typename CGAL::internal_np::Lookup_named_param_def<
    CGAL::internal_np::face_patch_t, NamedParameters2,
    Constant_property_map<typename Graph_traits::face_descriptor, int> >::type Patch_map;
  typedef typename CGAL::internal_np::Lookup_named_param_def<
    internal::Developable_common::internal_np::edge_fold_angle_map_t, NamedParameters2,
    Constant_property_map<typename Graph_traits::edge_descriptor, double> >::type Fold_map;
  namespace impl = internal::Developability_measures;
  namespace common = internal::Developable_common;
  namespace np_tags = internal::Developable_common::internal_np;

  const Input_traits gt_input = choose_parameter<Input_traits>(get_parameter(np_input, CGAL::internal_np::geom_traits));
  const Result_traits gt_result =
    choose_parameter<Result_traits>(get_parameter(np_result, CGAL::internal_np::geom_traits));
  const auto vpm_input = choose_parameter(get_parameter(np_input, CGAL::internal_np::vertex_point),
                                          get_const_property_map(CGAL::vertex_point, input));
  const auto vpm_result = choose_parameter(get_parameter(np_result, CGAL::internal_np::vertex_point),
                                           get_const_property_map(CGAL::vertex_point, result));
  const double threshold = choose_parameter(get_parameter(np_result, np_tags::angle_defect_threshold), 1e-3);
  const Seam_map seams = choose_parameter<Seam_map>(get_parameter(np_result, CGAL::internal_np::edge_is_constrained));
  const bool has_pieces =
    !is_default_parameter<NamedParameters2, CGAL::internal_np::face_patch_t>::value;
  const Patch_map patch_map = choose_parameter<Patch_map>(get_parameter(np_result, CGAL::internal_np::face_patch));
  const bool has_folds = !is_default_parameter<NamedParameters2, np_tags::edge_fold_angle_map_t>::value;
  const Fold_map fold_map = choose_parameter<Fold_map>(get_parameter(np_result, np_tags::edge_fold_angle_map));

  Developability_picture_result picture;
  std::string extension = filename.size() >= 4 ? filename.substr(filename.size() - 4) : std::string();
  for(char& c : extension)
    c = char(c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c);
  const bool png = extension == ".png";
  if(extension != ".svg" && !png)
  {
    common::refuse(picture, Developability_picture_status::INVALID_PARAMETER,
                   "the picture's file name must end in .svg or .png, got \"" + filename + "\"");
    return picture;
  }
#ifndef CGAL_DEVELOPABLE_APPROXIMATION_WITH_CAIRO
  if(png)
  {
    common::refuse(picture, Developability_picture_status::FORMAT_UNAVAILABLE,
                   "this build writes no PNG picture (\"" + filename +
                     "\"): write SVG, or define CGAL_DEVELOPABLE_APPROXIMATION_WITH_CAIRO and link cairo");
    return picture;
  }
#endif
  if(!(threshold >= 0))
  {
    std::ostringstream why;
    why << "named parameter angle_defect_threshold must be >= 0 (got " << threshold << ")";
    common::refuse(picture, Developability_picture_status::INVALID_PARAMETER, why.str());
    return picture;
  }
  if(!common::check_mesh<common::Faces_accepted::TRIANGLES>(input, vpm_input, gt_input, "input", picture) ||
     !common::check_mesh<common::Faces_accepted::TRIANGLES>(result, vpm_result, gt_result, "result", picture))
    return picture;

  impl::Picture_input in;
  in.angle_defect_threshold = threshold;
  common::Mesh_descriptors<TriangleMesh> input_descriptors, result_descriptors;
  impl::make_picture_mesh(input, vpm_input, gt_input, in.input, input_descriptors);
  impl::make_picture_mesh(result, vpm_result, gt_result, in.result, result_descriptors);
  if(has_pieces)
  {
    common::Patches_of_faces patches;
    std::string error;
    if(!common::read_patch_ids(result_descriptors.faces, patch_map, patches, error))
    {
      common::refuse(picture, Developability_picture_status::INVALID_PARAMETER, error);
      return picture;
    }
    in.has_pieces = true;
    in.patch_of = std::move(patches.patch_of);
    in.number_of_patches = patches.faces.size();
    for(const auto& e : result_descriptors.edges)
    {
      in.edge_is_seam.push_back(get(seams, e) ? 1 : 0);
      if(has_folds)
      {
        // A fold angle that is not finite is not drawn (the map is the user's).
        const double angle = double(get(fold_map, e));
        in.edge_fold_angle.push_back(std::isfinite(angle) ? angle : 0.);
      }
    }
  }
  impl::make_and_write_picture(in, filename, png, 5., picture);
  return picture;
}

} // namespace Polygon_mesh_processing
} // namespace CGAL

#endif // CGAL_POLYGON_MESH_PROCESSING_WRITE_DEVELOPABILITY_PICTURE_H
