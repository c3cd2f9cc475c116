// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// What write_assembly_map() reads from the user's mesh and maps, in the package's own types: the
// input of its steps that do not depend on the user's types (assembly_map_steps.h).

#ifndef CGAL_POLYGON_MESH_PROCESSING_INTERNAL_CUT_PATTERN_ASSEMBLY_MAP_INPUT_H
#define CGAL_POLYGON_MESH_PROCESSING_INTERNAL_CUT_PATTERN_ASSEMBLY_MAP_INPUT_H

#include <CGAL/Polygon_mesh_processing/internal/Developable_common/indexed_triangle_mesh.h>

#include <cstddef>
#include <vector>

namespace CGAL {
namespace Polygon_mesh_processing {
namespace internal {
namespace Cut_pattern {

struct Assembly_map_input
{
  Developable_common::Indexed_triangle_mesh mesh;
  std::vector<Developable_common::Index> patch_of;    // per face, checked to be in [0, number of faces)
  std::vector<char> edge_is_seam; // per edge: a seam inside a patch
  std::size_t number_of_patches = 0; // the largest patch id + 1
};

} // namespace Cut_pattern
} // namespace internal
} // namespace Polygon_mesh_processing
} // namespace CGAL

#endif // CGAL_POLYGON_MESH_PROCESSING_INTERNAL_CUT_PATTERN_ASSEMBLY_MAP_INPUT_H
