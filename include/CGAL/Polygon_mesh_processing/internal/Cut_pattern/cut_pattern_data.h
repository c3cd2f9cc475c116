// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The cut pattern in memory, as the file writers (SVG, DXF, PDF) see it: the public Cut_pattern
// (Cut_pattern.h), under the short names the pattern's steps use. Everything the writers draw is
// computed before (outline, allowance, tabs, labels, nesting), so the writers draw the same
// pattern and differ only in syntax.

#ifndef CGAL_POLYGON_MESH_PROCESSING_INTERNAL_CUT_PATTERN_CUT_PATTERN_DATA_H
#define CGAL_POLYGON_MESH_PROCESSING_INTERNAL_CUT_PATTERN_CUT_PATTERN_DATA_H

#include <CGAL/Polygon_mesh_processing/Cut_pattern.h>
#include <CGAL/Polygon_mesh_processing/internal/Developable_common/flat_polygon.h>

namespace CGAL {
namespace Polygon_mesh_processing {
namespace internal {
namespace Cut_pattern {

using Developable_common::Point_2d;
using Developable_common::Polyline_2d;
using Developable_common::signed_area;

typedef Cut_pattern_text Pattern_text;
typedef Cut_pattern_piece Pattern_piece;
typedef Polygon_mesh_processing::Cut_pattern Pattern;

// The writers' SVG and DXF files put the sheets side by side, this far apart.
inline double sheet_gap(const Pattern& pattern) { return 0.05 * pattern.sheet_width; }

} // namespace Cut_pattern
} // namespace internal
} // namespace Polygon_mesh_processing
} // namespace CGAL

#endif // CGAL_POLYGON_MESH_PROCESSING_INTERNAL_CUT_PATTERN_CUT_PATTERN_DATA_H
