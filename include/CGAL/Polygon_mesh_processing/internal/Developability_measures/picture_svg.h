// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Writes a picture (picture_drawing.h) as one SVG page in millimetres (one unit of the view box
// is 1 mm). Each polygon is a closed path filled and stroked thinly with its fill (the stroke
// closes the hairline gaps that antialiasing leaves between filled triangles); a run of polygons
// of one fill with no lines but on the last is one path of several subpaths, which draws the same
// and makes the file about three times smaller. Coordinates are written to 0.01 mm. The file is
// committed at once (Developable_common/file_commit.h): a failure leaves no partial file.

#ifndef CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABILITY_MEASURES_PICTURE_SVG_H
#define CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABILITY_MEASURES_PICTURE_SVG_H

#include <CGAL/Polygon_mesh_processing/internal/Developability_measures/picture_drawing.h>
#include <CGAL/Polygon_mesh_processing/internal/Developable_common/svg_text.h>

#include <cstddef>
#include <string>

namespace CGAL {
namespace Polygon_mesh_processing {
namespace internal {
namespace Developability_measures {

inline void write_picture_lines(Developable_common::Svg_text& svg, const Picture_polygon& p, Line_kind kind)
{
  const char* css_class = line_style(kind).css_class;
  bool any = false;
  for(const Picture_line& line : p.lines)
  {
    if(line.kind != kind)
      continue;
    svg << (any ? "M" : "<path class=\"") << (any ? "" : css_class) << (any ? "" : "\" d=\"M");
    svg.number(line.from[0]) << " ";
    svg.number(line.from[1]) << "L";
    svg.number(line.to[0]) << " ";
    svg.number(line.to[1]);
    any = true;
  }
  if(any)
    svg << "\"/>\n";
}

inline bool write_picture_svg(const Picture_drawing& drawing, const std::string& filename, std::string& error)
{
  Developable_common::Svg_text svg;
  svg.begin_page(drawing.width, drawing.height);
  // The lines' classes from their styles, which the PNG writer draws too.
  svg << "<style>\npath{stroke-width:0.1;stroke-linejoin:round}\n";
  for(Line_kind kind : all_line_kinds)
  {
    const Line_style style = line_style(kind);
    svg << "." << style.css_class << "{fill:none;stroke:";
    svg.colour(style.colour) << ";stroke-width:";
    svg.number(style.width) << ";stroke-linecap:round";
    for(std::size_t i = 0; i < style.dashes.size(); ++i)
    {
      svg << (i == 0 ? ";stroke-dasharray:" : ",");
      svg.number(style.dashes[i]);
    }
    svg << "}\n";
  }
  svg << "text{font-family:sans-serif;fill:#000000}\n</style>\n<rect width=\"";
  svg.number(drawing.width) << "\" height=\"";
  svg.number(drawing.height) << "\" fill=\"#ffffff\"/>\n";
  for(std::size_t k = 0; k < drawing.polygons.size();)
  {
    std::size_t end = k + 1;
    while(end < drawing.polygons.size() && drawing.polygons[end].fill == drawing.polygons[k].fill &&
          drawing.polygons[end - 1].lines.empty())
      ++end;
    svg << "<path fill=\"";
    svg.colour(drawing.polygons[k].fill) << "\" stroke=\"";
    svg.colour(drawing.polygons[k].fill) << "\" d=\"";
    for(std::size_t j = k; j < end; ++j)
    {
      const Picture_polygon& p = drawing.polygons[j];
      for(std::size_t i = 0; i < p.corners.size(); ++i)
      {
        svg << (i == 0 ? "M" : "L");
        svg.number(p.corners[i][0]) << " ";
        svg.number(p.corners[i][1]);
      }
      svg << "Z";
    }
    svg << "\"/>\n";
    for(Line_kind kind : all_line_kinds)
      write_picture_lines(svg, drawing.polygons[end - 1], kind);
    k = end;
  }
  for(const Picture_text& text : drawing.texts)
  {
    svg << "<text x=\"";
    svg.number(text.at[0]) << "\" y=\"";
    svg.number(text.at[1]) << "\" font-size=\"";
    svg.number(text.size) << "\"" << (text.centred ? " text-anchor=\"middle\"" : "")
                          << (text.bold ? " font-weight=\"bold\"" : "") << ">" << text.text << "</text>\n";
  }
  return svg.end_page_and_commit(filename, "the picture", error);
}

} // namespace Developability_measures
} // namespace internal
} // namespace Polygon_mesh_processing
} // namespace CGAL

#endif // CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABILITY_MEASURES_PICTURE_SVG_H
