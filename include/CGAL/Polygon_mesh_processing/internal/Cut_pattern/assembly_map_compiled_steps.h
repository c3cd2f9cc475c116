// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The step of write_assembly_map() that the compiled library CGAL::Developable_approximation_library
// holds, declared for a translation unit that links it (CGAL_DEVELOPABLE_APPROXIMATION_USE_LIBRARY):
// everything after the mesh, its patch ids and its seams are read from the user's types (the
// views, what they see, the drawing order, the numbers, the writer). A header-only translation
// unit defines it inline instead (assembly_map_steps.h).

#ifndef CGAL_POLYGON_MESH_PROCESSING_INTERNAL_CUT_PATTERN_ASSEMBLY_MAP_COMPILED_STEPS_H
#define CGAL_POLYGON_MESH_PROCESSING_INTERNAL_CUT_PATTERN_ASSEMBLY_MAP_COMPILED_STEPS_H

#include <CGAL/Polygon_mesh_processing/Assembly_map_result.h>
#include <CGAL/Polygon_mesh_processing/internal/Cut_pattern/assembly_map_input.h>

#include <string>

namespace CGAL {
namespace Polygon_mesh_processing {
namespace internal {
namespace Cut_pattern {

// assembly_map_steps.h
bool make_and_write_assembly_map(const Assembly_map_input& in, const std::string& filename,
                                 Assembly_map_result& result);

} // namespace Cut_pattern
} // namespace internal
} // namespace Polygon_mesh_processing
} // namespace CGAL

#endif // CGAL_POLYGON_MESH_PROCESSING_INTERNAL_CUT_PATTERN_ASSEMBLY_MAP_COMPILED_STEPS_H
