// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The declaration of the step of write_developability_picture() that the compiled library holds
// (picture_steps.h defines it).

#ifndef CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABILITY_MEASURES_PICTURE_COMPILED_STEPS_H
#define CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABILITY_MEASURES_PICTURE_COMPILED_STEPS_H

#include <CGAL/Polygon_mesh_processing/Developability_picture_result.h>
#include <CGAL/Polygon_mesh_processing/internal/Developability_measures/picture_input.h>

#include <string>

namespace CGAL {
namespace Polygon_mesh_processing {
namespace internal {
namespace Developability_measures {

bool make_and_write_picture(const Picture_input& in, const std::string& filename, bool png, double pixels_per_mm,
                            Developability_picture_result& result);

} // namespace Developability_measures
} // namespace internal
} // namespace Polygon_mesh_processing
} // namespace CGAL

#endif // CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABILITY_MEASURES_PICTURE_COMPILED_STEPS_H
