// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Writes a picture (picture_drawing.h) as a PNG image with cairo, drawn as the SVG writer draws it
// (picture_svg.h), at `pixels_per_mm`. Included only where cairo is
// (CGAL_DEVELOPABLE_APPROXIMATION_WITH_CAIRO). The file is committed at once.

#ifndef CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABILITY_MEASURES_PICTURE_PNG_H
#define CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABILITY_MEASURES_PICTURE_PNG_H

#include <CGAL/Polygon_mesh_processing/internal/Developability_measures/picture_drawing.h>
#include <CGAL/Polygon_mesh_processing/internal/Developable_common/cairo_document.h>
#include <CGAL/Polygon_mesh_processing/internal/Developable_common/file_commit.h>

#include <cairo.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>

namespace CGAL {
namespace Polygon_mesh_processing {
namespace internal {
namespace Developability_measures {

inline void set_colour(cairo_t* cr, std::uint32_t c)
{
  cairo_set_source_rgb(cr, double((c >> 16) & 0xff) / 255, double((c >> 8) & 0xff) / 255, double(c & 0xff) / 255);
}

// Writes `drawing` to `filename`; `pixel_width` and `pixel_height` get the image's size. Returns
// false with `error` set, and writes nothing, if a coordinate is not finite, the image would be
// larger than cairo allows, or cairo fails.
inline bool write_picture_png(const Picture_drawing& drawing, double pixels_per_mm, const std::string& filename,
                              std::size_t& pixel_width, std::size_t& pixel_height, std::string& error)
{
  auto finite = [](const Page_point& p) { return std::isfinite(p[0]) && std::isfinite(p[1]); };
  for(const Picture_polygon& p : drawing.polygons)
    for(const Page_point& c : p.corners)
      if(!finite(c))
      {
        error = "the picture has a coordinate that is not finite; nothing written to " + filename;
        return false;
      }
  const double w = std::ceil(drawing.width * pixels_per_mm), h = std::ceil(drawing.height * pixels_per_mm);
  if(!(w >= 1 && h >= 1 && w <= 32767 && h <= 32767))
  {
    error = "the picture would be " + std::to_string(w) + " x " + std::to_string(h) +
            " pixels, outside cairo's 1 to 32767; nothing written to " + filename;
    return false;
  }
  Developable_common::Cairo_document document;
  document.surface = cairo_image_surface_create(CAIRO_FORMAT_RGB24, int(w), int(h));
  document.cr = cairo_create(document.surface);
  cairo_t* cr = document.cr;
  cairo_scale(cr, pixels_per_mm, pixels_per_mm);
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
  for(const Picture_polygon& p : drawing.polygons)
  {
    for(std::size_t i = 0; i < p.corners.size(); ++i)
      (i == 0 ? cairo_move_to : cairo_line_to)(cr, p.corners[i][0], p.corners[i][1]);
    cairo_close_path(cr);
    set_colour(cr, p.fill);
    cairo_set_line_width(cr, 0.1);
    cairo_fill_preserve(cr);
    cairo_stroke(cr);
    for(Line_kind kind : all_line_kinds)
    {
      bool any = false;
      for(const Picture_line& line : p.lines)
        if(line.kind == kind)
        {
          cairo_move_to(cr, line.from[0], line.from[1]);
          cairo_line_to(cr, line.to[0], line.to[1]);
          any = true;
        }
      if(!any)
        continue;
      const Line_style style = line_style(kind);
      set_colour(cr, style.colour);
      cairo_set_line_width(cr, style.width);
      cairo_set_dash(cr, style.dashes.data(), int(style.dashes.size()), 0);
      cairo_stroke(cr);
      cairo_set_dash(cr, nullptr, 0, 0);
    }
  }
  cairo_set_source_rgb(cr, 0, 0, 0);
  for(const Picture_text& text : drawing.texts)
  {
    cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL,
                           text.bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
    cairo_set_font_size(cr, text.size);
    double x = text.at[0];
    if(text.centred)
    {
      cairo_text_extents_t extents;
      cairo_text_extents(cr, text.text.c_str(), &extents);
      x -= 0.5 * extents.x_advance;
    }
    cairo_move_to(cr, x, text.at[1]);
    cairo_show_text(cr, text.text.c_str());
  }
  cairo_surface_flush(document.surface);
  std::string bytes;
  if(cairo_status(cr) != CAIRO_STATUS_SUCCESS ||
     cairo_surface_write_to_png_stream(document.surface, Developable_common::append_bytes, &bytes) != CAIRO_STATUS_SUCCESS)
  {
    error = std::string("cairo could not draw the picture (") + cairo_status_to_string(cairo_status(cr)) +
            "); nothing written to " + filename;
    return false;
  }
  pixel_width = std::size_t(w);
  pixel_height = std::size_t(h);
  return Developable_common::commit_file(filename, bytes, error);
}

} // namespace Developability_measures
} // namespace internal
} // namespace Polygon_mesh_processing
} // namespace CGAL

#endif // CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABILITY_MEASURES_PICTURE_PNG_H
