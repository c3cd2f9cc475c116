// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// One patch laid flat (a position per local vertex) and what a maker needs to know of it: its
// topology (a disk?), the strain of its edges, flipped triangles, and whether its outline is a
// simple polygon. Patch_layout_builder (patch_layout_builder.h) makes and measures it.

#ifndef CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_PATCHES_PATCH_LAYOUT_H
#define CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_PATCHES_PATCH_LAYOUT_H

#include <CGAL/Polygon_mesh_processing/internal/Developable_patches/patch_outline.h>

#include <Eigen/Core>

#include <cstddef>
#include <vector>

namespace CGAL {
namespace Polygon_mesh_processing {
namespace internal {
namespace Developable_patches {

enum class Layout_method
{
  NONE,
  ISOMETRIC,
  ARAP
};

struct Patch_measures
{
  std::size_t number_of_faces = 0;
  double area = 0;          // in 3D
  double unfolded_area = 0; // in the plane
  double max_edge_strain = 0;
  double rms_edge_strain = 0;
  std::size_t number_of_flipped_faces = 0;
  bool is_disk = false;
  bool outline_is_simple = false;
  double outline_length = 0; // in 3D
  std::size_t number_of_edges = 0; // of the flat piece: a seam inside the patch counts twice
  Layout_method method = Layout_method::NONE;

  bool makeable(double maximum_edge_strain) const
  {
    return is_disk && outline_is_simple && number_of_flipped_faces == 0 && max_edge_strain <= maximum_edge_strain;
  }
};

// A patch in its local numbering (patch_outline.h), laid flat: a position per local vertex.
struct Patch_layout : Local_patch
{
  std::vector<Eigen::Vector2d> uv; // per local vertex
  Patch_outline outline;
  Patch_measures measures;
};

} // namespace Developable_patches
} // namespace internal
} // namespace Polygon_mesh_processing
} // namespace CGAL

#endif // CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_PATCHES_PATCH_LAYOUT_H
