// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// What the merging of patches (patch_merging.h) is asked and what it gives back, apart from its
// solver, so that a translation unit that links the compiled library declares the step without
// Eigen's sparse solvers.

#ifndef CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_PATCHES_MERGING_SETTINGS_H
#define CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_PATCHES_MERGING_SETTINGS_H

#include <CGAL/Polygon_mesh_processing/internal/Developable_patches/patch_layout.h>
#include <CGAL/Polygon_mesh_processing/internal/Developable_patches/refinement_settings.h>

#include <Eigen/Core>

#include <cstddef>
#include <vector>

namespace CGAL {
namespace Polygon_mesh_processing {
namespace internal {
namespace Developable_patches {

struct Merging_settings
{
  double maximum_edge_strain = 0.005;
  Refinement_settings refinement;
  // How far from the seam that disappears a merge moves vertices, in rings of the union. 4 and 8
  // gave pieces within 10 % of each other on elephant (32, 29) and fandisk (14, 13); freeing the
  // whole union took twice the time on fandisk (25 s against 11-15 s) for no fewer pieces.
  int rings = 6;
  // The Gauss-Newton steps of the refinement of a union: one that holds converges in fewer, most
  // of the time goes to those that do not. 15 against 50: elephant 30 pieces against 26 in 53 % of
  // the time, fandisk 14 against 13 in 40 %.
  std::size_t merge_iterations = 15;
  // Merging stops once there are this many patches or fewer (0: merge while the bounds hold).
  std::size_t target_number_of_patches = 0;
  // Where folds are not allowed: no edge inside a patch may have its faces' normals differ by more
  // than this, in degrees (0: no limit).
  double crease_angle_limit = 0;
  // A vertex whose angle defect is at least this (radians) is a cone that a piece may reach round,
  // opened by a slit (cone_slits.h; 0: never).
  double minimum_cone_defect = 0;
  // The seams of the result are smoothed (seam_smoothing.h) in cycles of rounds of tangential
  // moves, each cycle followed by a refinement of all patches; 0 cycles: none.
  int seam_smoothing_cycles = 4;
  int seam_smoothing_rounds = 5;
};

struct Merging_outcome
{
  std::vector<Index> patch_of;          // per face, ids 0 .. layouts.size() - 1
  std::vector<Patch_layout> layouts;    // per patch
  std::vector<Eigen::Vector3d> points;  // the refined points
  std::vector<char> edge_is_cut;        // per edge: a user seam or a slit round a cone
  Refinement_outcome refinement;        // the defects and deviations of the result
  std::size_t initial_number_of_patches = 0;
  std::size_t merges = 0;
  std::size_t first_refinement_steps = 0;   // of the refinement of all patches
  double initial_max_inner_defect = 0;      // before it
};

} // namespace Developable_patches
} // namespace internal
} // namespace Polygon_mesh_processing
} // namespace CGAL

#endif // CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_PATCHES_MERGING_SETTINGS_H
