// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Writes a cut pattern as SVG at true scale, always in millimetres: the document's width and height
// are in mm and one unit of its view box is one millimetre, whatever the pattern's unit (SVG has no
// metre, and renderers such as librsvg fail on fonts a thousandth of a unit high). One group per
// layer, named as the DXF layers (CUT, FOLD, LABEL, SHEET) and marked as layers for Inkscape:
// cutters and plotters select by layer. The y axis is flipped (SVG's points down), so that the
// pieces are not mirrored.
//
// The file is written next to the target and renamed at the end: a failure leaves no partial file.

#ifndef CGAL_POLYGON_MESH_PROCESSING_INTERNAL_CUT_PATTERN_SVG_WRITER_H
#define CGAL_POLYGON_MESH_PROCESSING_INTERNAL_CUT_PATTERN_SVG_WRITER_H

#include <CGAL/Polygon_mesh_processing/internal/Cut_pattern/cut_pattern_data.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <string>

namespace CGAL {
namespace Polygon_mesh_processing {
namespace internal {
namespace Cut_pattern {

inline std::string xml_escaped(const std::string& text)
{
  std::string out;
  for(char c : text)
    switch(c)
    {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  return out;
}

inline bool write_pattern_svg(const Pattern& pattern, const std::string& filename, std::string& error)
{
  const std::size_t sheets = (std::max)(std::size_t(1), pattern.number_of_sheets);
  const double pitch = pattern.sheet_width + pattern.sheet_gap;
  const double width = sheets * pitch - pattern.sheet_gap, height = pattern.sheet_height;
  const double mm = pattern.unit == "cm" ? 10. : pattern.unit == "m" ? 1000. : pattern.unit == "in" ? 25.4 : 1.;
  const double line = 0.001 * mm * (std::max)(pattern.sheet_width, pattern.sheet_height);

  std::ostringstream svg;
  svg << std::setprecision(10);
  auto x_of = [&](const Pattern_piece& piece, const Point_2d& p) { return mm * (p[0] + double(piece.sheet) * pitch); };
  auto y_of = [&](const Point_2d& p) { return mm * (height - p[1]); };
  bool finite = true;
  auto point = [&](const Pattern_piece& piece, const Point_2d& p) {
    const double x = x_of(piece, p), y = y_of(p);
    finite = finite && std::isfinite(x) && std::isfinite(y);
    std::ostringstream s;
    s << std::setprecision(10) << x << ',' << y;
    return s.str();
  };

  svg << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      << "<svg xmlns=\"http://www.w3.org/2000/svg\" xmlns:inkscape=\"http://www.inkscape.org/namespaces/inkscape\"\n"
      << "     width=\"" << mm * width << "mm\" height=\"" << mm * height << "mm\" viewBox=\"0 0 " << mm * width << ' '
      << mm * height << "\">\n";
  svg << "<g id=\"SHEET\" inkscape:groupmode=\"layer\" inkscape:label=\"SHEET\" fill=\"none\" stroke=\"#999999\" stroke-width=\""
      << line << "\">\n";
  for(std::size_t k = 0; k < sheets; ++k)
    svg << "  <rect x=\"" << mm * double(k) * pitch << "\" y=\"0\" width=\"" << mm * pattern.sheet_width << "\" height=\""
        << mm * height << "\"/>\n";
  svg << "</g>\n";

  svg << "<g id=\"CUT\" inkscape:groupmode=\"layer\" inkscape:label=\"CUT\" fill=\"#f4f0e6\" stroke=\"#d00000\" stroke-width=\""
      << line << "\">\n";
  for(const Pattern_piece& piece : pattern.pieces)
  {
    svg << "  <path id=\"piece-" << piece.patch << "\" d=\"M";
    for(std::size_t i = 0; i < piece.cut_line.size(); ++i)
      svg << (i == 0 ? " " : " L ") << point(piece, piece.cut_line[i]);
    svg << " Z\"/>\n";
  }
  svg << "</g>\n";

  svg << "<g id=\"FOLD\" inkscape:groupmode=\"layer\" inkscape:label=\"FOLD\" fill=\"none\" stroke=\"#0050d0\" stroke-width=\""
      << line << "\" stroke-dasharray=\"" << 4 * line << ',' << 2 * line << "\">\n";
  for(const Pattern_piece& piece : pattern.pieces)
    for(const Polyline_2d& fold : piece.fold_lines)
    {
      svg << "  <polyline points=\"";
      for(std::size_t i = 0; i < fold.size(); ++i)
        svg << (i == 0 ? "" : " ") << point(piece, fold[i]);
      svg << "\"/>\n";
    }
  svg << "</g>\n";

  svg << "<g id=\"LABEL\" inkscape:groupmode=\"layer\" inkscape:label=\"LABEL\" fill=\"#000000\" "
         "font-family=\"sans-serif\" text-anchor=\"middle\" dominant-baseline=\"central\">\n";
  for(const Pattern_piece& piece : pattern.pieces)
    for(const Pattern_text& label : piece.labels)
    {
      const double x = x_of(piece, label.position), y = y_of(label.position);
      finite = finite && std::isfinite(x) && std::isfinite(y) && std::isfinite(label.height) && std::isfinite(label.angle);
      // Font size is about 1.4 times the cap height; the rotation is clockwise in SVG's frame.
      svg << "  <text x=\"" << x << "\" y=\"" << y << "\" font-size=\"" << 1.4 * mm * label.height << "\"";
      if(label.angle != 0)
        svg << " transform=\"rotate(" << -label.angle * 180 / CGAL_PI << ' ' << x << ' ' << y << ")\"";
      svg << ">" << xml_escaped(label.text) << "</text>\n";
    }
  svg << "</g>\n</svg>\n";

  if(!finite)
  {
    error = "the pattern has a coordinate that is not finite; nothing written to " + filename;
    return false;
  }
  const std::string partial = filename + ".part";
  {
    std::ofstream out(partial, std::ios::binary | std::ios::trunc);
    if(!out)
    {
      error = "cannot write " + filename;
      return false;
    }
    out << svg.str();
    out.close();
    if(!out)
    {
      std::remove(partial.c_str());
      error = "cannot write " + filename;
      return false;
    }
  }
  if(std::rename(partial.c_str(), filename.c_str()) != 0)
  {
    std::remove(partial.c_str());
    error = "cannot write " + filename;
    return false;
  }
  return true;
}

} // namespace Cut_pattern
} // namespace internal
} // namespace Polygon_mesh_processing
} // namespace CGAL

#endif // CGAL_POLYGON_MESH_PROCESSING_INTERNAL_CUT_PATTERN_SVG_WRITER_H
