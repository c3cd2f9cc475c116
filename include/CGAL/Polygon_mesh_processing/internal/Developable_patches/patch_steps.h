// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The steps of the pieces that do not depend on the user's types: the segmentation of the flat
// copy of a mesh into patches with their layouts, the layout of given patches, the refinement
// of a segmentation and the merging of its patches. The
// compiled library holds them; a header-only translation unit has them inline.

#ifndef CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_PATCHES_PATCH_STEPS_H
#define CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_PATCHES_PATCH_STEPS_H

#include <CGAL/Polygon_mesh_processing/internal/Developable_patches/patch_growing.h>
#include <CGAL/Polygon_mesh_processing/internal/Developable_patches/patch_input.h>
#include <CGAL/Polygon_mesh_processing/internal/Developable_patches/patch_layout.h>
#include <CGAL/Polygon_mesh_processing/internal/Developable_patches/patch_layout_builder.h>
#include <CGAL/Polygon_mesh_processing/internal/Developable_patches/patch_merging.h>
#include <CGAL/Polygon_mesh_processing/internal/Developable_patches/patch_refinement.h>

#include <cstddef>
#include <vector>

#include <CGAL/Polygon_mesh_processing/internal/Developable_common/compiled_linkage_begin.h>

namespace CGAL {
namespace Polygon_mesh_processing {
namespace internal {
namespace Developable_patches {

// The patches of segment_developable_patches() (Patch_growing), each with its layout, and the
// patch of every face.
CGAL_DEVELOPABLE_APPROXIMATION_COMPILED_STEP
void segment_patches(const Patch_input& input, double maximum_edge_strain, std::vector<Patch_layout>& layouts,
                     std::vector<Index>& patch_of)
{
  Patch_growing growing(input, maximum_edge_strain);
  growing.segment(layouts);
  patch_of = growing.patch_of();
}

// The layout of each patch of unfold_developable_patches() (an empty patch gets an empty layout).
CGAL_DEVELOPABLE_APPROXIMATION_COMPILED_STEP
void lay_out_patches(const Patch_input& input, double maximum_edge_strain,
                     const std::vector<std::vector<Index> >& faces_of_patches, std::vector<Patch_layout>& layouts)
{
  const Patch_layout_builder builder(input, maximum_edge_strain);
  layouts.assign(faces_of_patches.size(), Patch_layout());
  for(std::size_t p = 0; p < faces_of_patches.size(); ++p)
    if(!faces_of_patches[p].empty())
      builder.lay_out(faces_of_patches[p], layouts[p]);
}

// The refinement of refine_developable_patches() (Patch_refinement).
CGAL_DEVELOPABLE_APPROXIMATION_COMPILED_STEP
void refine_patches(const Patch_input& input, const std::vector<Index>& patch_of, std::size_t number_of_patches,
                    const std::vector<Eigen::Vector3d>& reference, const std::vector<char>& is_fixed,
                    const Refinement_settings& settings, Refinement_outcome& outcome)
{
  Patch_refinement refinement(input, patch_of, number_of_patches, reference, is_fixed, settings);
  refinement.run(outcome);
}

// The merging of merge_developable_patches() (Patch_merging).
CGAL_DEVELOPABLE_APPROXIMATION_COMPILED_STEP
void merge_patches(const Patch_input& input, const std::vector<Index>& patch_of, std::size_t number_of_patches,
                   const std::vector<Eigen::Vector3d>& reference, const std::vector<char>& is_fixed,
                   const Merging_settings& settings, Merging_outcome& outcome)
{
  Patch_merging merging(input, patch_of, number_of_patches, reference, is_fixed, settings);
  merging.run(outcome);
}

} // namespace Developable_patches
} // namespace internal
} // namespace Polygon_mesh_processing
} // namespace CGAL

#include <CGAL/Polygon_mesh_processing/internal/Developable_common/compiled_linkage_end.h>

#endif // CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_PATCHES_PATCH_STEPS_H
