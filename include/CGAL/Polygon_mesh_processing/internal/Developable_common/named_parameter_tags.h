// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The tags of the package's named parameters, one list for every function of the package. They
// live in their own namespace so that they cannot clash with CGAL's (nor hide `CGAL::internal_np`
// from the code of CGAL's Polygon_mesh_processing).
//
// The lists CGAL_DEVELOPABLE_PARAMETERS(X) and CGAL_DEVELOPABLE_MAP_PARAMETERS(X) are read once more by
// Developable_approximation_named_parameters.h, which makes the member and free functions from it
// and then undefines them: include this header through that one only.

#ifndef CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_COMMON_NAMED_PARAMETER_TAGS_H
#define CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_COMMON_NAMED_PARAMETER_TAGS_H

// X(tag type, tag value, name of the function), as CGAL's own parameters_interface.h.
#define CGAL_DEVELOPABLE_PARAMETERS(X)                                                            \
  X(minimum_cone_angle_t, minimum_cone_angle, minimum_cone_angle)                                 \
  X(initial_cone_angle_t, initial_cone_angle, initial_cone_angle)                                 \
  X(cone_angle_decay_t, cone_angle_decay, cone_angle_decay)                                       \
  X(neighborhood_radius_t, neighborhood_radius, neighborhood_radius)                              \
  X(neighborhood_radius_in_edge_lengths_t, neighborhood_radius_in_edge_lengths, neighborhood_radius_in_edge_lengths) \
  X(weight_falloff_t, weight_falloff, weight_falloff)                                             \
  X(position_weight_t, position_weight, position_weight)                                          \
  X(fairing_weight_t, fairing_weight, fairing_weight)                                             \
  X(convergence_threshold_t, convergence_threshold, convergence_threshold)                        \
  X(input_position_weight_t, input_position_weight, input_position_weight)                        \
  X(maximum_deviation_t, maximum_deviation, maximum_deviation)                                    \
  X(maximum_deviation_ratio_t, maximum_deviation_ratio, maximum_deviation_ratio)                  \
  X(angle_defect_threshold_t, angle_defect_threshold, angle_defect_threshold)                     \
  X(relative_hausdorff_error_bound_t, relative_hausdorff_error_bound, relative_hausdorff_error_bound) \
  X(maximum_edge_strain_t, maximum_edge_strain, maximum_edge_strain)                              \
  X(length_unit_in_millimeters_t, length_unit_in_millimeters, length_unit_in_millimeters)         \
  X(sheet_width_t, sheet_width, sheet_width)                                                      \
  X(sheet_height_t, sheet_height, sheet_height)                                                   \
  X(seam_allowance_t, seam_allowance, seam_allowance)                                             \
  X(glue_tab_width_t, glue_tab_width, glue_tab_width)                                             \
  X(piece_spacing_t, piece_spacing, piece_spacing)                                                \
  X(sheet_margin_t, sheet_margin, sheet_margin)                                                   \
  X(minimum_text_height_t, minimum_text_height, minimum_text_height)                              \
  X(cut_line_tolerance_t, cut_line_tolerance, cut_line_tolerance)                                 \
  X(maximum_angle_defect_t, maximum_angle_defect, maximum_angle_defect)                           \
  X(sharp_edge_angle_t, sharp_edge_angle, sharp_edge_angle)                                       \
  X(allow_folds_t, allow_folds, allow_folds)                                                      \
  X(fold_angle_t, fold_angle, fold_angle)                                                         \
  X(target_number_of_patches_t, target_number_of_patches, target_number_of_patches)

// The parameters whose value is not a double (a property map, an enumeration), of any type, in
// the same form.
#define CGAL_DEVELOPABLE_MAP_PARAMETERS(X)                                                        \
  X(reference_point_map_t, reference_point_map, reference_point_map)                              \
  X(edge_fold_angle_map_t, edge_fold_angle_map, edge_fold_angle_map)                              \
  X(pdf_page_t, pdf_page, pdf_page)

namespace CGAL {
namespace Polygon_mesh_processing {
namespace internal {
namespace Developable_common {
namespace internal_np {

#define CGAL_DEVELOPABLE_DECLARE_TAG(X, Y, Z) enum X { Y };
CGAL_DEVELOPABLE_PARAMETERS(CGAL_DEVELOPABLE_DECLARE_TAG)
CGAL_DEVELOPABLE_MAP_PARAMETERS(CGAL_DEVELOPABLE_DECLARE_TAG)
#undef CGAL_DEVELOPABLE_DECLARE_TAG

} // namespace internal_np
} // namespace Developable_common
} // namespace internal
} // namespace Polygon_mesh_processing
} // namespace CGAL

#endif // CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_COMMON_NAMED_PARAMETER_TAGS_H
