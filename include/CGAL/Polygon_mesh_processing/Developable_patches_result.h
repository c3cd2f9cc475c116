// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Public types: what segment_developable_patches(), unfold_developable_patches(),
// refine_developable_patches() and merge_developable_patches() report, per patch and for the whole mesh.

#ifndef CGAL_POLYGON_MESH_PROCESSING_DEVELOPABLE_PATCHES_RESULT_H
#define CGAL_POLYGON_MESH_PROCESSING_DEVELOPABLE_PATCHES_RESULT_H

#include <cstddef>
#include <string>
#include <vector>

namespace CGAL {
namespace Polygon_mesh_processing {

/*!
 * \ingroup PkgDevelopableApproximationRefPieces
 * Outcome of `segment_developable_patches()` and `unfold_developable_patches()`. Every value but
 * `SUCCESS` means that no output map was written.
 */
enum class Developable_patches_status
{
  SUCCESS = 0,            ///< the patches were computed (or laid flat) and the output maps written
  EMPTY_MESH,             ///< the mesh has no face
  NOT_TRIANGLE_MESH,      ///< a face is not a triangle
  INVALID_MESH,           ///< the halfedge structure is not valid (`CGAL::is_valid_polygon_mesh()`; isolated vertices are allowed)
  NON_FINITE_COORDINATES, ///< a vertex has a NaN or infinite coordinate
  INVALID_PARAMETER       ///< a named parameter is out of its range, or a patch id of `face_patch_map` is not in [0, number of faces)
};

/*!
 * \ingroup PkgDevelopableApproximationRefPieces
 * Returns a short English name of `status`, such as `"invalid mesh"`.
 */
inline const char* to_string(Developable_patches_status status)
{
  switch(status)
  {
    case Developable_patches_status::SUCCESS: return "success";
    case Developable_patches_status::EMPTY_MESH: return "empty mesh";
    case Developable_patches_status::NOT_TRIANGLE_MESH: return "not a triangle mesh";
    case Developable_patches_status::INVALID_MESH: return "invalid mesh";
    case Developable_patches_status::NON_FINITE_COORDINATES: return "non-finite coordinates";
    case Developable_patches_status::INVALID_PARAMETER: return "invalid parameter";
  }
  return "unknown status";
}

/*!
 * \ingroup PkgDevelopableApproximationRefPieces
 * How a patch was laid flat.
 */
enum class Patch_unfolding_method
{
  NONE,      ///< not laid out
  ISOMETRIC, ///< triangle by triangle across the edges of a breadth-first tree, each with its exact shape
  ARAP       ///< the isometric layout refined as rigidly as possible (the local-global ARAP of Liu et al. 2008)
};

/*!
 * \ingroup PkgDevelopableApproximationRefPieces
 * One patch laid flat: its size and how much the flat piece differs from it. The <em>strain</em>
 * of an edge is \f$ |\ell_{2D} / \ell_{3D} - 1| \f$, its relative change of length (edges of zero
 * length are left out).
 */
struct Developable_patch_report
{
  /// the number of faces
  std::size_t number_of_faces = 0;
  /// the area of the patch in 3D, in squared mesh units
  double area = 0;
  /// the signed area of the flat piece, in squared mesh units
  double unfolded_area = 0;
  /// `unfolded_area / area` (1 for a piece cut without stretching)
  double area_ratio = 1;
  /// the largest strain of its edges
  double max_edge_strain = 0;
  /// the root mean square of the strains of its edges, each edge counted once
  double rms_edge_strain = 0;
  /// the number of faces whose flat triangle is flipped or flat, among faces of positive area
  std::size_t number_of_flipped_faces = 0;
  /// whether the patch is a topological disk: edge-connected, with one border loop that passes each
  /// of its vertices once, and Euler characteristic 1
  bool is_disk = false;
  /// whether the border of the flat piece is a simple polygon (no self-intersection); with no flipped
  /// face this means that the piece does not overlap itself
  bool outline_is_simple = false;
  /// the length of its border, in mesh units
  double outline_length = 0;
  /// how it was laid flat
  Patch_unfolding_method method = Patch_unfolding_method::NONE;
  /// the number of its fold edges (see `Developable_patches_result::number_of_fold_edges`)
  std::size_t number_of_fold_edges = 0;
  /// whether the piece can be made from a flat sheet within the strain bound: a disk, no flipped
  /// face, a simple outline, and `max_edge_strain` at most the bound
  bool within_strain_bound = false;
};

/*!
 * \ingroup PkgDevelopableApproximationRefPieces
 * What `segment_developable_patches()` and `unfold_developable_patches()` return.
 */
struct Developable_patches_result
{
  /// `SUCCESS`, or why the input was refused (then no output map was written)
  Developable_patches_status status = Developable_patches_status::SUCCESS;
  /// a sentence saying why the input was refused, empty on success
  std::string message;
  /// the number of patches; the patch ids are `0` to `number_of_patches - 1`
  std::size_t number_of_patches = 0;
  /// the total length of the seams (edges between two patches), in mesh units
  double seam_length = 0;
  /// the largest edge strain over all pieces
  double max_edge_strain = 0;
  /// the root mean square of the edge strains over all pieces, each edge of each piece counted once
  double rms_edge_strain = 0;
  /// the share of the mesh's area in pieces within the strain bound, in [0, 1]
  double area_share_within_strain_bound = 0;
  /// the strain bound the pieces were measured against
  double maximum_edge_strain = 0;
  /// the fold angle the folds were found with, in degrees (named parameter `fold_angle`)
  double fold_angle = 30;
  /// the number of fold edges: edges inside a piece (neither seam nor border) whose two faces'
  /// normals differ by more than `fold_angle`; the piece is made by folding its flat sheet there
  std::size_t number_of_fold_edges = 0;
  /// of them, the mountain folds (the edge is convex seen from the side the face normals point
  /// to); the others are valley folds
  std::size_t number_of_mountain_fold_edges = 0;
  /// the total length of the fold edges, in mesh units
  double fold_length = 0;
  /// the largest angle between the normals of the two faces of a fold edge, in degrees
  double max_fold_angle = 0;
  /// one report per patch, in the order of the patch ids
  std::vector<Developable_patch_report> patches;

  /// `true` if `status` is `SUCCESS`
  explicit operator bool() const { return status == Developable_patches_status::SUCCESS; }
  /// whether the input was accepted and every piece is within the strain bound
  bool all_within_strain_bound() const
  {
    for(const Developable_patch_report& p : patches)
      if(!p.within_strain_bound)
        return false;
    return bool(*this);
  }
};

/*!
 * \ingroup PkgDevelopableApproximationRefPieces
 * What `refine_developable_patches()` returns. An <em>inner vertex</em> is an interior vertex of
 * the mesh all of whose faces are in one patch, with no user seam at it; its angle defect is
 * \f$ 2\pi \f$ minus the sum of its face angles, in radians.
 */
struct Developable_refinement_result
{
  /// `SUCCESS`, or why the input was refused (then the mesh was not modified)
  Developable_patches_status status = Developable_patches_status::SUCCESS;
  /// a sentence saying why the input was refused, empty on success
  std::string message;
  /// the number of Gauss-Newton steps taken
  std::size_t number_of_iterations = 0;
  /// the number of inner vertices
  std::size_t number_of_inner_vertices = 0;
  /// the number of inner vertices whose |angle defect| is above the bound after the refinement
  std::size_t number_of_inner_vertices_above_bound = 0;
  /// the largest |angle defect| of an inner vertex before the refinement
  double initial_max_inner_angle_defect = 0;
  /// the largest |angle defect| of an inner vertex after the refinement
  double max_inner_angle_defect = 0;
  /// the bound on the |angle defect| of inner vertices (named parameter `maximum_angle_defect`)
  double maximum_angle_defect = 0;
  /// the largest distance of a vertex from its reference position after the refinement
  double max_deviation = 0;
  /// the bound on that distance (named parameter `maximum_deviation`)
  double maximum_deviation = 0;
  /// the number of moving vertices held at their distance bound
  std::size_t number_of_vertices_at_deviation_bound = 0;
  /// the largest |angle defect| of an inner vertex of each patch after the refinement, by patch id
  /// (0 for a patch without inner vertex)
  std::vector<double> max_inner_angle_defect_of_patch;

  /// `true` if `status` is `SUCCESS`
  explicit operator bool() const { return status == Developable_patches_status::SUCCESS; }
  /// whether the input was accepted and every inner vertex is within the angle-defect bound
  bool all_within_angle_defect_bound() const
  {
    return bool(*this) && number_of_inner_vertices_above_bound == 0;
  }
};

/*!
 * \ingroup PkgDevelopableApproximationRefPieces
 * What `merge_developable_patches()` returns.
 */
struct Developable_merging_result
{
  /// `SUCCESS`, or why the input was refused (then neither the mesh nor the maps were modified)
  Developable_patches_status status = Developable_patches_status::SUCCESS;
  /// a sentence saying why the input was refused, empty on success
  std::string message;
  /// the number of patches given (the largest patch id plus one)
  std::size_t initial_number_of_patches = 0;
  /// the number of merges done
  std::size_t number_of_merges = 0;
  /// the number of merging runs: more than one when `target_number_of_patches` was given without
  /// `maximum_deviation` and the deviation bound was doubled to reach the target
  std::size_t number_of_runs = 0;
  /// the patches of the result, laid flat and measured as by `unfold_developable_patches()`: their
  /// number, the seam length, the strains, the folds and one report per patch
  Developable_patches_result patches;
  /// the inner angle defects (per patch too) and the deviation of the result; its
  /// `number_of_iterations` is that of the first refinement of all patches
  Developable_refinement_result refinement;

  /// `true` if `status` is `SUCCESS`
  explicit operator bool() const { return status == Developable_patches_status::SUCCESS; }
};

} // namespace Polygon_mesh_processing
} // namespace CGAL

#endif // CGAL_POLYGON_MESH_PROCESSING_DEVELOPABLE_PATCHES_RESULT_H
