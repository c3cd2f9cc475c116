// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The steps of make_cut_pattern() and write_cut_pattern() that the compiled library
// CGAL::Developable_approximation_library holds, declared for a translation unit that links it
// (CGAL_DEVELOPABLE_APPROXIMATION_USE_LIBRARY): everything after the flat pieces are read from the
// user's maps (outlines, marks, allowance and tabs, nesting, the writers), compiled once in the
// library. A header-only translation unit defines them inline instead (pattern_steps.h).

#ifndef CGAL_POLYGON_MESH_PROCESSING_INTERNAL_CUT_PATTERN_COMPILED_STEPS_H
#define CGAL_POLYGON_MESH_PROCESSING_INTERNAL_CUT_PATTERN_COMPILED_STEPS_H

#include <CGAL/Polygon_mesh_processing/Cut_pattern_result.h>
#include <CGAL/Polygon_mesh_processing/internal/Cut_pattern/cut_pattern_data.h>
#include <CGAL/Polygon_mesh_processing/internal/Cut_pattern/flat_pieces.h>
#include <CGAL/Polygon_mesh_processing/internal/Cut_pattern/pattern_options.h>

#include <string>
#include <vector>

namespace CGAL {
namespace Polygon_mesh_processing {
namespace internal {
namespace Cut_pattern {

// pattern_steps.h
bool make_pattern(const std::vector<Flat_piece>& pieces, const Pattern_options& options, Pattern& pattern,
                  Cut_pattern_result& result);
bool write_pattern(const Pattern& pattern, Pattern_format format, Cut_pattern_pdf_page pdf_page,
                   const std::string& filename, Cut_pattern_result& result);

} // namespace Cut_pattern
} // namespace internal
} // namespace Polygon_mesh_processing
} // namespace CGAL

#endif // CGAL_POLYGON_MESH_PROCESSING_INTERNAL_CUT_PATTERN_COMPILED_STEPS_H
