// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Public API: write_cut_pattern(), the flat pieces of a mesh written as a cut pattern (SVG, DXF or
// PDF) for cutting machines and people: numbered pieces, marked seams, allowance or glue tabs,
// nested on sheets.

#ifndef CGAL_POLYGON_MESH_PROCESSING_WRITE_CUT_PATTERN_H
#define CGAL_POLYGON_MESH_PROCESSING_WRITE_CUT_PATTERN_H

#include <CGAL/Polygon_mesh_processing/Cut_pattern_result.h>
#include <CGAL/Polygon_mesh_processing/Developable_approximation_named_parameters.h>
#include <CGAL/Polygon_mesh_processing/internal/Cut_pattern/flat_pieces.h>
#include <CGAL/Polygon_mesh_processing/internal/Cut_pattern/pattern_options.h>
#include <CGAL/Polygon_mesh_processing/internal/Developable_patches/fold_settings.h>
#ifdef CGAL_DEVELOPABLE_APPROXIMATION_USE_LIBRARY
#include <CGAL/Polygon_mesh_processing/internal/Cut_pattern/compiled_steps.h>
#else
#include <CGAL/Polygon_mesh_processing/internal/Cut_pattern/pattern_steps.h>
#endif
#include <CGAL/Polygon_mesh_processing/internal/Developable_common/mesh_checks.h>

#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/Named_function_parameters.h>
#include <CGAL/property_map.h>

#include <boost/graph/graph_traits.hpp>

#include <string>
#include <vector>

namespace CGAL {
namespace Polygon_mesh_processing {

/*!
 * \ingroup PkgDevelopableApproximationRef
 *
 * \brief writes the flat pieces of `tmesh` to `filename` as a cut pattern at true scale: SVG
 * (extension `.svg`), DXF (`.dxf`, AutoCAD 2000) or PDF (`.pdf`), for laser and knife cutters,
 * plotters and printers.
 *
 * The pieces are the patches of `face_patch_map` laid flat by `halfedge_uv_map`, as filled by
 * `segment_developable_patches()` and `unfold_developable_patches()`; each must be a topological
 * disk whose flat outline is a simple polygon (which these functions guarantee). The file has six
 * layers:
 * - `CUT`: one closed polygon per piece, where the sheet is cut: the outline, or the outline grown
 *   by `seam_allowance`, or the outline with glue tabs;
 * - `FOLD`: where a glue tab folds, or, with an allowance, the outline (the line to sew or glue on);
 * - `MOUNTAIN` and `VALLEY`: the folds inside the pieces, the edges whose two faces' normals differ
 *   by more than `fold_angle` (as the pieces functions report them), one polyline per crease, seen
 *   from the printed side (the outside of the surface: a mountain fold is convex there), mountain
 *   dash-dot and valley dashed, as papercraft patterns draw them; the fold's angle (the largest
 *   along the crease, between the normals: 90 degrees for a cube's edge) is written beside it in
 *   `LABEL`;
 * - `LABEL`: the piece's number (its patch id) in its middle, and on each seam a letter code, the
 *   same on the two pieces that meet there, placed inside each piece along the seam. No text is
 *   smaller than `minimum_text_height`; each lies inside its piece, off the fold lines and the
 *   other texts (a text is taken as a box 1.0 cap height wide per character plus 0.2, and 1.6 cap
 *   heights tall); a code or angle that finds no room beside its line goes further inside the
 *   piece, joined to its line by a leader line. Marks that find no room at all (a piece too small
 *   for them) are counted in `Cut_pattern_result::number_of_crowded_marks`;
 * - `SHEET`: the sheets, side by side, on which the pieces are nested without overlap.
 *
 * A PDF file (written with cairo) is made to be printed at 100 %: either one page per sheet, of
 * the sheet's size (for plotters and large-format printers; a sheet side may be at most 5080 mm,
 * the largest page PDF readers open), or, with `pdf_page` `A4` or `LETTER`, each sheet cut into
 * tiles of that paper, in the orientation that needs fewer tiles. A tile shows its part of the
 * sheet inside a 12 mm margin; neighbouring tiles overlap by 10 mm and carry the same
 * registration marks (a circle and a cross) in the overlap, so that laid one on the other the
 * marks coincide. Crop marks show the corners of each tile's part and where the neighbour's
 * begins; the top margin names the tile (sheet, row and column, counted from the sheet's top
 * left), and the bottom margin has a 50 mm bar to check the print's scale. The layers are drawn in
 * the order and colours above and told apart by line style, since PDF pages keep no layers here:
 * `CUT` solid red, `FOLD` dashed blue, `MOUNTAIN` dash-dot brown, `VALLEY` dashed green, `SHEET`
 * grey, the labels as text (searchable, at their cap height); lines have fixed widths on paper
 * (0.2 mm for a cut) and the pieces are not filled.
 *
 * Nesting (as `nest_polygons()` does) keeps the pieces `sheet_margin` off the sheet's edges and
 * places them at the lowest and then leftmost free place of the first sheet where they fit, gaps
 * between pieces included, turned to their minimum-area bounding rectangle or an eighth turn of
 * it, in an order that a short search improves; it never mirrors a piece. Pieces are kept at least
 * `piece_spacing` apart (the test is conservative, on a fine grid, so pieces never overlap). Glue
 * tabs have 45-degree ends and go on
 * one of the two pieces of each seam, where they do not overlap the piece itself.
 *
 * \tparam TriangleMesh a model of `FaceListGraph`, `EdgeListGraph` and `HalfedgeListGraph`
 * \tparam FacePatchMap a model of `ReadablePropertyMap` with
 *         `boost::graph_traits<TriangleMesh>::%face_descriptor` as key type and an integer type as
 *         value type
 * \tparam HalfedgeUVMap a model of `ReadablePropertyMap` with
 *         `boost::graph_traits<TriangleMesh>::%halfedge_descriptor` as key type and a 2D point type
 *         with `x()` and `y()` as value type
 * \tparam NamedParameters a sequence of \ref bgl_namedparameters "Named Parameters"
 *
 * \param filename the file to write, ending in `.svg`, `.dxf` or `.pdf`
 * \param tmesh a triangle mesh; it is not modified
 * \param face_patch_map the patch id of every face, from `0` to `num_faces(tmesh) - 1` (the patch
 *        ids of the pattern's pieces)
 * \param halfedge_uv_map for every halfedge `h` of a face, the flat position of `target(h, tmesh)`
 *        in the piece of `face(h, tmesh)`, in mesh units
 * \param np an optional sequence of \ref bgl_namedparameters "Named Parameters" among the ones
 *        listed below
 *
 * \cgalNamedParamsBegin
 *   \cgalParamNBegin{length_unit_in_millimeters}
 *     \cgalParamDescription{the length of one mesh unit in millimetres: `1` (mm), `10` (cm),
 *       `1000` (m) or `25.4` (inch) write the file in that unit; any other value writes it in
 *       millimetres}
 *     \cgalParamType{`double`, \f$ > 0 \f$}
 *     \cgalParamDefault{`1`}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{sheet_width}
 *     \cgalParamDescription{the width of a sheet, in mesh units; `0` with `sheet_height` `0`: one
 *       square sheet large enough for all pieces}
 *     \cgalParamType{`double`, \f$ \ge 0 \f$}
 *     \cgalParamDefault{`0`}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{sheet_height}
 *     \cgalParamDescription{the height of a sheet, in mesh units}
 *     \cgalParamType{`double`, \f$ \ge 0 \f$, positive if and only if `sheet_width` is}
 *     \cgalParamDefault{`0`}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{seam_allowance}
 *     \cgalParamDescription{a uniform margin added around each piece for sewing or gluing, in mesh
 *       units: a round offset (the Minkowski sum with a 32-gon circumscribed about the disk of
 *       this radius, CGAL's `minkowski_sum_2()`), so every point of the cut line is at least this
 *       and at most 1.005 times this from the outline, sharp corners included; `0`: none}
 *     \cgalParamType{`double`, \f$ \ge 0 \f$}
 *     \cgalParamDefault{`0`}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{glue_tab_width}
 *     \cgalParamDescription{the width of the glue tabs added on one side of each seam, in mesh
 *       units; `0`: no tabs. Tabs and an allowance exclude each other.}
 *     \cgalParamType{`double`, \f$ \ge 0 \f$}
 *     \cgalParamDefault{`0`}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{piece_spacing}
 *     \cgalParamDescription{the smallest distance between two nested pieces, in mesh units}
 *     \cgalParamType{`double`, \f$ \ge 0 \f$}
 *     \cgalParamDefault{0.5 % of the sheet's shorter side}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{cut_line_tolerance}
 *     \cgalParamDescription{how far the cut lines may leave the pieces' outlines, in mesh units:
 *       each seam and each stretch of the mesh's border is simplified within it (Douglas-Peucker),
 *       the two sides of a seam keeping the same mesh vertices, so that they are the same line
 *       (of the same length up to the flattening's strain); never farther than
 *       `maximum_edge_strain` times the chord that replaces the outline; `0`: the outlines as they are}
 *     \cgalParamType{`double`, \f$ \ge 0 \f$}
 *     \cgalParamDefault{0.2 mm, in mesh units (`0.2 / length_unit_in_millimeters`)}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{maximum_edge_strain}
 *     \cgalParamDescription{the strain budget of the pieces (as given to
 *       `unfold_developable_patches()`): bounds the simplification of the cut lines}
 *     \cgalParamType{`double`, in (0, 1)}
 *     \cgalParamDefault{`0.005`}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{sheet_margin}
 *     \cgalParamDescription{the smallest distance between a piece and the sheet's edge, in mesh
 *       units}
 *     \cgalParamType{`double`, \f$ \ge 0 \f$}
 *     \cgalParamDefault{`piece_spacing`}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{minimum_text_height}
 *     \cgalParamDescription{the smallest cap height of a text (piece numbers, seam codes, fold
 *       angles), in mesh units; piece numbers are at most five times this}
 *     \cgalParamType{`double`, \f$ > 0 \f$}
 *     \cgalParamDefault{2 mm, in mesh units (`2 / length_unit_in_millimeters`)}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{fold_angle}
 *     \cgalParamDescription{an edge inside a piece whose two faces' normals differ by more than
 *       this angle, in degrees, is drawn as a fold}
 *     \cgalParamType{`double`, in (0, 180)}
 *     \cgalParamDefault{`30`}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{pdf_page}
 *     \cgalParamDescription{the pages of a PDF file: one per sheet, of its size, or each sheet on
 *       overlapping tiles of A4 or US Letter paper (see above); ignored for SVG and DXF}
 *     \cgalParamType{`CGAL::Polygon_mesh_processing::Cut_pattern_pdf_page`}
 *     \cgalParamDefault{`Cut_pattern_pdf_page::SHEET`}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{edge_is_constrained_map}
 *     \cgalParamDescription{the seams cut inside patches (the `edge_is_seam_map` filled by
 *       `segment_developable_patches()`); edges between two patches are cut in any case}
 *     \cgalParamType{a class model of `ReadablePropertyMap` with
 *       `boost::graph_traits<TriangleMesh>::%edge_descriptor` as key type and `bool` as value type}
 *     \cgalParamDefault{no seam inside patches}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{vertex_point_map}
 *     \cgalParamDescription{a property map associating points to the vertices of `tmesh` (for the
 *       pieces' 3D areas)}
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
 * \returns the number of pieces and sheets, the material utilisation and a report per piece; a
 * status other than `SUCCESS` and a message if nothing was written: a parameter out of range (in
 * mesh units, or once converted to the pattern's unit), a mesh that is empty, invalid, not made of
 * triangles or with a non-finite coordinate (checked as `segment_developable_patches()` does), a
 * patch id out of range, a piece that is not a disk or not simple, a piece larger than the sheet
 * (the message names it and gives its size), a PDF page per sheet larger than 5080 mm or tiles
 * that would take more than 10000 pages (`INVALID_PARAMETER`), DXF without dxflib or PDF without
 * cairo (`FORMAT_UNAVAILABLE`, the message names the Debian package), or a file that cannot be
 * written. `number_of_pages` is the number of pages of a PDF file.
 * The file is written under a temporary name and renamed over `filename` when complete (an existing
 * file is replaced), so that no partial file is left.
 *
 * \sa `segment_developable_patches()`, `unfold_developable_patches()`
 */
template <typename TriangleMesh, typename FacePatchMap, typename HalfedgeUVMap,
          typename NamedParameters = parameters::Default_named_parameters>
Cut_pattern_result write_cut_pattern(const std::string& filename, const TriangleMesh& tmesh,
                                     const FacePatchMap& face_patch_map, const HalfedgeUVMap& halfedge_uv_map,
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

  Cut_pattern_result result;
  internal::Developable_patches::Fold_settings folds;
  std::string fold_error;
  if(!internal::Developable_patches::fold_settings(np, folds, fold_error))
  {
    common::refuse(result, Cut_pattern_status::INVALID_PARAMETER, fold_error);
    return result;
  }
  const impl::Pattern_parameters given = impl::pattern_parameters(np);
  impl::Pattern_format format;
  impl::Pattern_options options;
  double scale = 1;
  if(!impl::make_pattern_options(filename, given, format, options, scale, result) ||
     !common::check_mesh<common::Faces_accepted::TRIANGLES>(tmesh, vpm, gt, "mesh", result))
    return result;
  std::vector<impl::Flat_piece> pieces;
  if(!impl::extract_flat_pieces(tmesh, face_patch_map, halfedge_uv_map, seams, vpm, gt, scale, folds.angle, pieces,
                                 result))
    return result;
  impl::default_spacing_without_sheet(given, pieces, options);
  impl::make_and_write_pattern(pieces, options, format, filename, result);
  return result;
}

} // namespace Polygon_mesh_processing
} // namespace CGAL

#endif // CGAL_POLYGON_MESH_PROCESSING_WRITE_CUT_PATTERN_H
