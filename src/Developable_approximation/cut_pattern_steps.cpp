// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The compiled library CGAL::Developable_approximation_library: the steps of write_cut_pattern()
// (the pattern put together, nested and written) and of write_assembly_map() (the views drawn,
// numbered and written), compiled once here with external linkage instead of inline in every
// user's translation unit.

#define CGAL_DEVELOPABLE_APPROXIMATION_BUILDING_LIBRARY

#include <CGAL/Polygon_mesh_processing/internal/Cut_pattern/compiled_steps.h>
#include <CGAL/Polygon_mesh_processing/internal/Cut_pattern/pattern_steps.h>
#include <CGAL/Polygon_mesh_processing/internal/Cut_pattern/assembly_map_compiled_steps.h>
#include <CGAL/Polygon_mesh_processing/internal/Cut_pattern/assembly_map_steps.h>
