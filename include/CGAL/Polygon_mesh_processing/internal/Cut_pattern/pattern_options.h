// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The parameters of write_cut_pattern(), read from its named parameters and checked: in mesh
// units as the user gave them, then again once converted to the pattern's unit (a huge unit can
// turn a finite sheet into an infinite one), before anything else is computed.

#ifndef CGAL_POLYGON_MESH_PROCESSING_INTERNAL_CUT_PATTERN_PATTERN_OPTIONS_H
#define CGAL_POLYGON_MESH_PROCESSING_INTERNAL_CUT_PATTERN_PATTERN_OPTIONS_H

#include <CGAL/Polygon_mesh_processing/Cut_pattern_result.h>
#include <CGAL/Polygon_mesh_processing/Developable_approximation_named_parameters.h>
#include <CGAL/Polygon_mesh_processing/internal/Cut_pattern/flat_pieces.h>
#include <CGAL/Polygon_mesh_processing/internal/Cut_pattern/pdf_pages.h>
#include <CGAL/Polygon_mesh_processing/internal/Developable_common/outcome.h>

#include <CGAL/Named_function_parameters.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Polygon_mesh_processing {
namespace internal {
namespace Cut_pattern {

enum class Pattern_format
{
  SVG,
  DXF,
  PDF
};

// In mesh units, as the named parameters give them.
struct Pattern_parameters
{
  double unit_in_mm = 1;
  double sheet_width = 0, sheet_height = 0;
  double seam_allowance = 0;
  double glue_tab_width = 0;
  // Not given (no value): derived. Any given value is checked, so that no number stands for "not
  // given" (a spacing of -1 given on purpose is refused, as any other negative one).
  std::optional<double> piece_spacing;       // not given: 0.5 % of the sheet's shorter side
  std::optional<double> sheet_margin;        // not given: the spacing
  std::optional<double> minimum_text_height; // not given: 2 mm
  std::optional<double> cut_line_tolerance;  // not given: 0.2 mm
  double maximum_edge_strain = 0.005; // the strain budget: bounds the simplification per chord
};

// In the pattern's unit, as the pattern is made.
struct Pattern_options
{
  std::string unit;               // "mm", "cm", "m" or "in"
  double sheet_width = 0, sheet_height = 0; // 0: one sheet sized to the pieces
  double seam_allowance = 0;
  double glue_tab_width = 0;
  double piece_spacing = 0;
  double sheet_margin = 0;        // no piece nearer the sheet's edge
  double minimum_text_height = 2; // no text smaller (cap height); the defaults are those of a pattern in mm
  double cut_line_tolerance = 0.2; // the simplified cut lines stay this close to the outlines
  double maximum_edge_strain = 0.005; // and this close, relative to the chord that replaces them
};

template <typename NamedParameters>
Pattern_parameters pattern_parameters(const NamedParameters& np)
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  namespace np_tags = Developable_common::internal_np;
  Pattern_parameters p;
  p.unit_in_mm = choose_parameter(get_parameter(np, np_tags::length_unit_in_millimeters), p.unit_in_mm);
  p.sheet_width = choose_parameter(get_parameter(np, np_tags::sheet_width), p.sheet_width);
  p.sheet_height = choose_parameter(get_parameter(np, np_tags::sheet_height), p.sheet_height);
  p.seam_allowance = choose_parameter(get_parameter(np, np_tags::seam_allowance), p.seam_allowance);
  p.glue_tab_width = choose_parameter(get_parameter(np, np_tags::glue_tab_width), p.glue_tab_width);
  using parameters::is_default_parameter;
  if(!is_default_parameter<NamedParameters, np_tags::piece_spacing_t>::value)
    p.piece_spacing = double(choose_parameter(get_parameter(np, np_tags::piece_spacing), 0.));
  if(!is_default_parameter<NamedParameters, np_tags::sheet_margin_t>::value)
    p.sheet_margin = double(choose_parameter(get_parameter(np, np_tags::sheet_margin), 0.));
  if(!is_default_parameter<NamedParameters, np_tags::minimum_text_height_t>::value)
    p.minimum_text_height = double(choose_parameter(get_parameter(np, np_tags::minimum_text_height), 0.));
  if(!is_default_parameter<NamedParameters, np_tags::cut_line_tolerance_t>::value)
    p.cut_line_tolerance = double(choose_parameter(get_parameter(np, np_tags::cut_line_tolerance), 0.));
  p.maximum_edge_strain = choose_parameter(get_parameter(np, np_tags::maximum_edge_strain), p.maximum_edge_strain);
  return p;
}

// Why the sizes are out of range ("" if they are not): `where` says in which units.
inline std::string invalid_size(const Pattern_options& o, const std::optional<double>& spacing,
                                const std::optional<double>& margin, const std::optional<double>& text,
                                const std::optional<double>& tolerance, const std::string& where)
{
  auto finite = [](double x) { return std::isfinite(x); };
  if(!(o.sheet_width >= 0) || !(o.sheet_height >= 0) || !finite(o.sheet_width) || !finite(o.sheet_height) ||
     (o.sheet_width > 0) != (o.sheet_height > 0))
    return "named parameters sheet_width and sheet_height must be both > 0 (or both 0: one sheet that holds all) and "
           "finite " + where;
  if(!(o.seam_allowance >= 0) || !finite(o.seam_allowance))
    return "named parameter seam_allowance must be >= 0 and finite " + where;
  if(!(o.glue_tab_width >= 0) || !finite(o.glue_tab_width))
    return "named parameter glue_tab_width must be >= 0 and finite " + where;
  if(spacing && (!(*spacing >= 0) || !finite(*spacing)))
    return "named parameter piece_spacing must be >= 0 and finite " + where;
  if(margin && (!(*margin >= 0) || !finite(*margin)))
    return "named parameter sheet_margin must be >= 0 and finite " + where;
  if(text && (!(*text > 0) || !finite(*text)))
    return "named parameter minimum_text_height must be > 0 and finite " + where;
  if(tolerance && (!(*tolerance >= 0) || !finite(*tolerance)))
    return "named parameter cut_line_tolerance must be >= 0 and finite " + where;
  return "";
}

// The file's format from its extension. Returns false, with `result` set, if the extension is
// unknown or the build lacks the format's library.
inline bool pattern_format(const std::string& filename, Pattern_format& format, Cut_pattern_result& result)
{
  using Developable_common::refuse;
  const std::string extension = filename.size() >= 4 ? filename.substr(filename.size() - 4) : std::string();
  if(extension == ".svg" || extension == ".SVG")
    format = Pattern_format::SVG;
  else if(extension == ".dxf" || extension == ".DXF")
    format = Pattern_format::DXF;
  else if(extension == ".pdf" || extension == ".PDF")
    format = Pattern_format::PDF;
  else
    return refuse(result, Cut_pattern_status::INVALID_PARAMETER,
                  "the cut pattern's file name must end in .svg, .dxf or .pdf, got \"" + filename + "\"");
#ifndef CGAL_DEVELOPABLE_APPROXIMATION_WITH_DXFLIB
  if(format == Pattern_format::DXF)
    return refuse(result, Cut_pattern_status::FORMAT_UNAVAILABLE,
                  "DXF output needs dxflib (Debian: libdxflib-dev): link CGAL::Developable_approximation found with it, "
                  "or define CGAL_DEVELOPABLE_APPROXIMATION_WITH_DXFLIB and link -ldxflib");
#endif
#ifndef CGAL_DEVELOPABLE_APPROXIMATION_WITH_CAIRO
  if(format == Pattern_format::PDF)
    return refuse(result, Cut_pattern_status::FORMAT_UNAVAILABLE,
                  "PDF output needs cairo (Debian: libcairo2-dev): link CGAL::Developable_approximation found with it, "
                  "or define CGAL_DEVELOPABLE_APPROXIMATION_WITH_CAIRO and link the flags of pkg-config cairo-pdf");
#endif
  return true;
}

// The pattern's unit, and the sizes in it; `scale` is the length of a mesh unit in the pattern's
// unit. Returns false, with `result` set, if anything is out of range.
inline bool make_pattern_options(const Pattern_parameters& p, Pattern_options& options, double& scale,
                                 Cut_pattern_result& result)
{
  using Developable_common::refuse;
  if(!(p.maximum_edge_strain > 0 && p.maximum_edge_strain < 1))
    return refuse(result, Cut_pattern_status::INVALID_PARAMETER,
                  "named parameter maximum_edge_strain must be in (0, 1), got " + std::to_string(p.maximum_edge_strain));
  options.maximum_edge_strain = p.maximum_edge_strain;
  if(!(p.unit_in_mm > 0) || !std::isfinite(p.unit_in_mm))
    return refuse(result, Cut_pattern_status::INVALID_PARAMETER,
                  "named parameter length_unit_in_millimeters must be > 0 and finite");
  Pattern_options given;
  given.sheet_width = p.sheet_width;
  given.sheet_height = p.sheet_height;
  given.seam_allowance = p.seam_allowance;
  given.glue_tab_width = p.glue_tab_width;
  std::string invalid = invalid_size(given, p.piece_spacing, p.sheet_margin, p.minimum_text_height,
                                     p.cut_line_tolerance, "(in mesh units)");
  if(invalid.empty() && p.seam_allowance > 0 && p.glue_tab_width > 0)
    invalid = "a seam allowance and glue tabs exclude each other: give one of seam_allowance, glue_tab_width";
  if(!invalid.empty())
    return refuse(result, Cut_pattern_status::INVALID_PARAMETER, invalid);

  // A named unit writes the file in it; any other length writes millimetres.
  options.unit = "mm";
  scale = p.unit_in_mm;
  for(const auto& named : { std::make_pair(1., "mm"), std::make_pair(10., "cm"), std::make_pair(1000., "m"),
                            std::make_pair(25.4, "in") })
    if(p.unit_in_mm == named.first)
    {
      options.unit = named.second;
      scale = 1;
    }
  options.sheet_width = scale * p.sheet_width;
  options.sheet_height = scale * p.sheet_height;
  options.seam_allowance = scale * p.seam_allowance;
  options.glue_tab_width = scale * p.glue_tab_width;
  const auto in_pattern_unit = [scale](const std::optional<double>& length) {
    return length ? std::optional<double>(scale * *length) : std::nullopt;
  };
  const std::optional<double> spacing = in_pattern_unit(p.piece_spacing), margin = in_pattern_unit(p.sheet_margin),
                              text = in_pattern_unit(p.minimum_text_height),
                              tolerance = in_pattern_unit(p.cut_line_tolerance);
  invalid = invalid_size(options, spacing, margin, text, tolerance,
                         "once converted to " + options.unit + " (length_unit_in_millimeters)");
  if(!invalid.empty())
    return refuse(result, Cut_pattern_status::INVALID_PARAMETER, invalid);
  options.piece_spacing = spacing ? *spacing : 0.005 * (std::min)(options.sheet_width, options.sheet_height);
  options.sheet_margin = margin ? *margin : options.piece_spacing;
  options.minimum_text_height = text ? *text : 2. / millimetres_per_unit(options.unit);
  options.cut_line_tolerance = tolerance ? *tolerance : 0.2 / millimetres_per_unit(options.unit);
  return true;
}

// Given sheets that no PDF page can hold are refused before anything is computed; with one sheet
// sized to the pieces, or for the number of sheets, the PDF writer checks again.
inline bool check_sheet_for_pdf(Pattern_format format, Cut_pattern_pdf_page pdf_page, const Pattern_options& options,
                                Cut_pattern_result& result)
{
  Pdf_pages pages;
  std::string invalid;
  return format != Pattern_format::PDF || !(options.sheet_width > 0) ||
         make_pdf_pages(options.sheet_width, options.sheet_height, 1, options.unit, pdf_page, pages, invalid) ||
         Developable_common::refuse(result, Cut_pattern_status::INVALID_PARAMETER, invalid);
}

// Without a sheet nor a spacing given, the spacing is 0.5 % of the square root of the pieces' area
// (and so is the margin, unless given).
inline void default_spacing_without_sheet(const Pattern_parameters& p, const std::vector<Flat_piece>& pieces,
                                          Pattern_options& options)
{
  if(p.piece_spacing || options.sheet_width > 0)
    return;
  double area = 0;
  for(const Flat_piece& piece : pieces)
    area += std::abs(signed_area(piece.outline));
  options.piece_spacing = 0.005 * std::sqrt(area);
  if(!p.sheet_margin)
    options.sheet_margin = options.piece_spacing;
}

} // namespace Cut_pattern
} // namespace internal
} // namespace Polygon_mesh_processing
} // namespace CGAL

#endif // CGAL_POLYGON_MESH_PROCESSING_INTERNAL_CUT_PATTERN_PATTERN_OPTIONS_H
