// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Public API: make_cut_pattern(), the flat pieces of a mesh made into a placed cut pattern in
// memory (cut lines, allowance or glue tabs, seam and fold marks, numbers in assembly order,
// nesting on sheets), for write_cut_pattern() or for a program that drives its own cutter.

#ifndef CGAL_POLYGON_MESH_PROCESSING_MAKE_CUT_PATTERN_H
#define CGAL_POLYGON_MESH_PROCESSING_MAKE_CUT_PATTERN_H

#include <CGAL/Polygon_mesh_processing/Cut_pattern.h>
#include <CGAL/Polygon_mesh_processing/Cut_pattern_result.h>
#include <CGAL/Polygon_mesh_processing/Developable_approximation_named_parameters.h>
#include <CGAL/Polygon_mesh_processing/internal/Cut_pattern/pattern_from_mesh.h>

#include <CGAL/Named_function_parameters.h>

namespace CGAL {
namespace Polygon_mesh_processing {

/*!
 * \ingroup PkgDevelopableApproximationRefPatterns
 *
 * \brief makes the flat pieces of `tmesh` into a cut pattern at true scale, placed on sheets:
 * every piece's cut line, outline, fold lines, marks and placement (`Cut_pattern`), which
 * `write_cut_pattern()` writes as SVG, DXF or PDF.
 *
 * The pieces are the patches of `face_patch_map` laid flat by `halfedge_uv_map`, as filled by
 * `segment_developable_patches()` and `unfold_developable_patches()`; each must be a topological
 * disk whose flat outline is a simple polygon (which these functions guarantee). For each piece
 * the pattern holds:
 * - the <b>outline</b>: each seam and each stretch of the mesh's border simplified once within
 *   `cut_line_tolerance` (Douglas-Peucker), the two sides of a seam keeping the same mesh
 *   vertices, so that they have the same length up to the flattening's strain;
 * - the <b>cut line</b>: the outline, the outline grown by `seam_allowance` (a round offset), or
 *   the outline with glue tabs of `glue_tab_width` on one of the two pieces of each seam; and the
 *   <b>fold lines</b> where the tabs fold, or with an allowance the outline;
 * - the <b>folds</b> inside the piece, the edges sharper than `fold_angle`, one polyline per
 *   crease, mountain or valley seen from the printed side (the outside of the surface);
 * - the <b>marks</b>: the piece's number, a letter code on each seam (the same on the two pieces
 *   that meet there) and each fold's angle, inside the piece and no smaller than
 *   `minimum_text_height`; a mark that finds no room beside its line is joined to it by a leader
 *   line, and one that finds no room at all is counted in
 *   `Cut_pattern_result::number_of_crowded_marks`.
 *
 * The pieces are numbered in an order to assemble them (the largest first, then each time the
 * piece that shares the longest seam with those numbered before it; `write_assembly_map()` writes
 * the same numbers), and nested on sheets as `nest_polygons()` does: at least `piece_spacing`
 * apart, `sheet_margin` off the sheet's edges, turned but never mirrored, never overlapping. See
 * \ref DevApproxCutPatterns.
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
 * \param tmesh a triangle mesh; it is not modified
 * \param face_patch_map the patch id of every face, from `0` to `num_faces(tmesh) - 1` (the patch
 *        ids of the pattern's pieces)
 * \param halfedge_uv_map for every halfedge `h` of a face, the flat position of `target(h, tmesh)`
 *        in the piece of `face(h, tmesh)`, in mesh units
 * \param pattern the placed pattern, replaced (empty if the function refuses)
 * \param np an optional sequence of \ref bgl_namedparameters "Named Parameters" among the ones
 *        listed below
 *
 * \cgalNamedParamsBegin
 *   \cgalParamNBegin{length_unit_in_millimeters}
 *     \cgalParamDescription{the length of one mesh unit in millimetres: `1` (mm), `10` (cm),
 *       `1000` (m) or `25.4` (inch) make the pattern in that unit (`Cut_pattern::unit`, the unit
 *       of its files); any other value makes it in millimetres}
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
 *       units: a round offset, every point of the cut line at least this and at most 1.005 times
 *       this from the outline, sharp corners included; `0`: none}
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
 *     \cgalParamDescription{how far the cut lines may leave the pieces' outlines, in mesh units,
 *       and never farther than `maximum_edge_strain` times the chord that replaces the outline;
 *       `0`: the outlines as they are}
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
 * \pre `tmesh` is a valid triangle mesh (`CGAL::is_valid_polygon_mesh()`, isolated vertices
 * allowed) with at least one face and finite coordinates; every patch id is in [0,
 * `num_faces(tmesh)`), every patch is a topological disk with a finite, simple flat outline, every
 * named parameter is in its range in mesh units and once converted to the pattern's unit, and every
 * piece fits a sheet. All are checked (the last while the pieces are nested): a call that breaks
 * one is refused with a status and a message, and `pattern` is left empty.
 *
 * \returns the pattern's figures (pieces, sheets against the area bound, material used, marks,
 * seams, outlines: all computed from `pattern`, as `write_cut_pattern()` reports them); a status
 * other than `SUCCESS` and a message, with `pattern` empty, if a precondition is broken, such as
 * `INVALID_PIECE` for a piece that is not a disk or not simple, or `PIECE_TOO_LARGE` for a piece
 * larger than the sheet (the message names it and gives its size).
 *
 * \cgalExample{Developable_approximation/developable_cut_pattern_example.cpp}
 *
 * \sa `write_cut_pattern()`, `segment_developable_patches()`, `unfold_developable_patches()`
 */
template <typename TriangleMesh, typename FacePatchMap, typename HalfedgeUVMap,
          typename NamedParameters = parameters::Default_named_parameters>
Cut_pattern_result make_cut_pattern(const TriangleMesh& tmesh, const FacePatchMap& face_patch_map,
                                    const HalfedgeUVMap& halfedge_uv_map, Cut_pattern& pattern,
                                    const NamedParameters& np = parameters::default_values())
{
  Cut_pattern_result result;
  internal::Cut_pattern::pattern_from_mesh(tmesh, face_patch_map, halfedge_uv_map, np, nullptr,
                                           Cut_pattern_pdf_page::SHEET, pattern, result);
  return result;
}

} // namespace Polygon_mesh_processing
} // namespace CGAL

#endif // CGAL_POLYGON_MESH_PROCESSING_MAKE_CUT_PATTERN_H
