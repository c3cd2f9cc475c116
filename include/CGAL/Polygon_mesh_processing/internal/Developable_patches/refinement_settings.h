// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// What the refinement of a segmentation (patch_refinement.h) is asked and what it gives back,
// apart from its solver, so that a translation unit that links the compiled library declares the
// step without Eigen's sparse solvers.

#ifndef CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_PATCHES_REFINEMENT_SETTINGS_H
#define CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_PATCHES_REFINEMENT_SETTINGS_H

#include <Eigen/Core>

#include <cstddef>
#include <vector>

namespace CGAL {
namespace Polygon_mesh_processing {
namespace internal {
namespace Developable_patches {

struct Refinement_settings
{
  double maximum_angle_defect = 5e-4; // kappa, radians
  double maximum_deviation = 0;       // d, mesh units, from the reference positions
  std::size_t maximum_iterations = 50;
  // Report only the inner vertices whose defect can change and the vertices that can move (the
  // merging of patches refines a small part of a large mesh many times).
  bool measure_moving_part_only = false;
};

struct Refinement_outcome
{
  std::vector<Eigen::Vector3d> points;
  std::size_t iterations = 0;
  std::size_t inner_vertices = 0;
  std::size_t inner_vertices_above_bound = 0;
  std::size_t vertices_at_deviation_bound = 0;
  double initial_max_inner_defect = 0;
  double max_inner_defect = 0;
  double max_deviation = 0;               // from the reference positions
  std::vector<double> max_inner_defect_of_patch;
  std::vector<double> initial_max_inner_defect_of_patch;
};

} // namespace Developable_patches
} // namespace internal
} // namespace Polygon_mesh_processing
} // namespace CGAL

#endif // CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_PATCHES_REFINEMENT_SETTINGS_H
