// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The named parameter that says which creases are folds, read and checked once for the pieces
// functions (fold_lines.h) and the cut pattern, which draws the folds they report.

#ifndef CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_PATCHES_FOLD_SETTINGS_H
#define CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_PATCHES_FOLD_SETTINGS_H

#include <CGAL/Polygon_mesh_processing/internal/Developable_common/named_parameter_tags.h>

#include <CGAL/Named_function_parameters.h>

#include <string>

namespace CGAL {
namespace Polygon_mesh_processing {
namespace internal {
namespace Developable_patches {

struct Fold_settings
{
  bool allowed = true;
  double angle = 30; // degrees between the normals of the two faces
};

// The named parameter `fold_angle`; false, with `error`, if it is not in (0, 180) degrees. (The
// functions that cut read `allow_folds` themselves: the unfolding only reports folds.)
template <typename NamedParameters>
bool fold_settings(const NamedParameters& np, Fold_settings& settings, std::string& error)
{
  namespace np_tags = Developable_common::internal_np;
  settings.angle = parameters::choose_parameter(parameters::get_parameter(np, np_tags::fold_angle), 30.);
  if(settings.angle > 0 && settings.angle < 180)
    return true;
  error = "named parameter fold_angle must be in (0, 180) degrees, got " + std::to_string(settings.angle);
  return false;
}

} // namespace Developable_patches
} // namespace internal
} // namespace Polygon_mesh_processing
} // namespace CGAL

#endif // CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_PATCHES_FOLD_SETTINGS_H
