// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The steps of segment_developable_patches(), unfold_developable_patches(),
// refine_developable_patches() and merge_developable_patches() that the compiled
// library CGAL::Developable_approximation_library holds, declared for a translation unit that
// links it (CGAL_DEVELOPABLE_APPROXIMATION_USE_LIBRARY): they work on the flat copy of the mesh
// (Patch_input), not on the user's types, so they are compiled once in the library. A
// header-only translation unit defines them inline instead (patch_steps.h).

#ifndef CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_PATCHES_COMPILED_STEPS_H
#define CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_PATCHES_COMPILED_STEPS_H

#include <CGAL/Polygon_mesh_processing/internal/Developable_patches/patch_input.h>
#include <CGAL/Polygon_mesh_processing/internal/Developable_patches/patch_layout.h>
#include <CGAL/Polygon_mesh_processing/internal/Developable_patches/merging_settings.h>
#include <CGAL/Polygon_mesh_processing/internal/Developable_patches/refinement_settings.h>

#include <vector>

namespace CGAL {
namespace Polygon_mesh_processing {
namespace internal {
namespace Developable_patches {

// patch_steps.h
void segment_patches(const Patch_input& input, double maximum_edge_strain, std::vector<Patch_layout>& layouts,
                     std::vector<Index>& patch_of);
void lay_out_patches(const Patch_input& input, double maximum_edge_strain,
                     const std::vector<std::vector<Index> >& faces_of_patches, std::vector<Patch_layout>& layouts);
void refine_patches(const Patch_input& input, const std::vector<Index>& patch_of, std::size_t number_of_patches,
                    const std::vector<Eigen::Vector3d>& reference, const std::vector<char>& is_fixed,
                    const Refinement_settings& settings, Refinement_outcome& outcome);
void merge_patches(const Patch_input& input, const std::vector<Index>& patch_of, std::size_t number_of_patches,
                   const std::vector<Eigen::Vector3d>& reference, const std::vector<char>& is_fixed,
                   const Merging_settings& settings, Merging_outcome& outcome);

} // namespace Developable_patches
} // namespace internal
} // namespace Polygon_mesh_processing
} // namespace CGAL

#endif // CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_PATCHES_COMPILED_STEPS_H
