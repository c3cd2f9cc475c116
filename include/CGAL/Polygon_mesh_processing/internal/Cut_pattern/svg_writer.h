// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Writes a cut pattern as SVG at true scale, always in millimetres: the document's width and height
// are in mm and one unit of its view box is one millimetre, whatever the pattern's unit (SVG has no
// metre, and renderers such as librsvg fail on fonts a thousandth of a unit high). One group per
// layer, named as the DXF layers (CUT, FOLD, MOUNTAIN, VALLEY, LABEL, SHEET) and marked as layers for Inkscape:
// cutters and plotters select by layer. The y axis is flipped (SVG's points down), so that the
// pieces are not mirrored.
//
// The file is committed at once (Developable_common/file_commit.h): a failure leaves no partial
// file, and an existing file is replaced.

#ifndef CGAL_POLYGON_MESH_PROCESSING_INTERNAL_CUT_PATTERN_SVG_WRITER_H
#define CGAL_POLYGON_MESH_PROCESSING_INTERNAL_CUT_PATTERN_SVG_WRITER_H

#include <CGAL/Polygon_mesh_processing/internal/Cut_pattern/cut_pattern_data.h>
#include <CGAL/Polygon_mesh_processing/internal/Developable_common/file_commit.h>
#include <CGAL/Polygon_mesh_processing/internal/Developable_common/flat_polygon.h>

#include <CGAL/number_type_config.h>

#include <algorithm>
#include <cmath>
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

// Where the pattern's points go in the document: millimetres, sheets side by side, y flipped.
struct Svg_frame
{
  double mm = 1;      // millimetres per unit of the pattern
  double pitch = 0;   // from one sheet to the next, in the pattern's unit
  double height = 0;  // of the sheets, in the pattern's unit
  mutable bool finite = true; // false once a coordinate written was not finite
  mutable std::size_t first_touching_cut_line = std::size_t(-1); // a cut line that touches itself once written

  double x(const Pattern_piece& piece, const Point_2d& p) const { return mm * (p[0] + double(piece.sheet) * pitch); }
  double y(const Point_2d& p) const { return mm * (height - p[1]); }
  std::string point(const Pattern_piece& piece, const Point_2d& p) const
  {
    const double px = x(piece, p), py = y(p);
    finite = finite && std::isfinite(px) && std::isfinite(py);
    std::ostringstream s;
    s << std::setprecision(17) << px << ',' << py; // exact: a rounded outline may touch itself
    return s.str();
  }
};

inline std::string svg_number(double value)
{
  std::ostringstream s;
  s << std::setprecision(10) << value;
  return s.str();
}

// The start of a layer group, named as the DXF layers and marked as a layer for Inkscape.
inline void open_layer(std::ostringstream& svg, const char* name, const std::string& style)
{
  svg << "<g id=\"" << name << "\" inkscape:groupmode=\"layer\" inkscape:label=\"" << name << "\" " << style << ">\n";
}

inline void write_sheet_layer(std::ostringstream& svg, const Pattern& pattern, const Svg_frame& frame,
                              std::size_t sheets, double line)
{
  open_layer(svg, "SHEET", "fill=\"none\" stroke=\"#999999\" stroke-width=\"" + svg_number(line) + "\"");
  for(std::size_t k = 0; k < sheets; ++k)
    svg << "  <rect x=\"" << frame.mm * double(k) * frame.pitch << "\" y=\"0\" width=\"" << frame.mm * pattern.sheet_width
        << "\" height=\"" << frame.mm * frame.height << "\"/>\n";
  svg << "</g>\n";
}

inline void write_cut_layer(std::ostringstream& svg, const Pattern& pattern, const Svg_frame& frame, double line)
{
  open_layer(svg, "CUT", "fill=\"#f4f0e6\" stroke=\"#d00000\" stroke-width=\"" + svg_number(line) + "\"");
  for(const Pattern_piece& piece : pattern.pieces)
  {
    svg << "  <path id=\"piece-" << piece.patch << "\" d=\"M";
    Polyline_2d written; // in the document's coordinates: scaled, flipped and moved, so rounded again
    for(std::size_t i = 0; i < piece.cut_line.size(); ++i)
    {
      svg << (i == 0 ? " " : " L ") << frame.point(piece, piece.cut_line[i]);
      written.push_back({ { frame.x(piece, piece.cut_line[i]), frame.y(piece.cut_line[i]) } });
    }
    svg << " Z\"/>\n";
    if(frame.first_touching_cut_line == std::size_t(-1) && !Developable_common::is_simple_polygon(written))
      frame.first_touching_cut_line = piece.patch;
  }
  svg << "</g>\n";
}

// The fold lines of one kind (`lines` selects them from a piece) in a layer of their own.
template <typename Lines>
void write_fold_layer(std::ostringstream& svg, const Pattern& pattern, const Svg_frame& frame, const char* name,
                      const std::string& style, Lines lines)
{
  open_layer(svg, name, "fill=\"none\" " + style);
  for(const Pattern_piece& piece : pattern.pieces)
    for(const Polyline_2d& fold : lines(piece))
    {
      svg << "  <polyline points=\"";
      for(std::size_t i = 0; i < fold.size(); ++i)
        svg << (i == 0 ? "" : " ") << frame.point(piece, fold[i]);
      svg << "\"/>\n";
    }
  svg << "</g>\n";
}

inline void write_label_layer(std::ostringstream& svg, const Pattern& pattern, const Svg_frame& frame, double line)
{
  open_layer(svg, "LABEL", "fill=\"#000000\" font-family=\"sans-serif\" text-anchor=\"middle\" dominant-baseline=\"central\"");
  for(const Pattern_piece& piece : pattern.pieces)
    for(const Pattern_text& label : piece.labels)
    {
      const double x = frame.x(piece, label.position), y = frame.y(label.position);
      frame.finite = frame.finite && std::isfinite(x) && std::isfinite(y) && std::isfinite(label.height) &&
                     std::isfinite(label.angle);
      // Font size is about 1.4 times the cap height; the rotation is clockwise in SVG's frame.
      svg << "  <text x=\"" << x << "\" y=\"" << y << "\" font-size=\"" << 1.4 * frame.mm * label.height << "\"";
      if(label.angle != 0)
        svg << " transform=\"rotate(" << -label.angle * 180 / CGAL_PI << ' ' << x << ' ' << y << ")\"";
      svg << ">" << xml_escaped(label.text) << "</text>\n";
    }
  // The leaders from a seam or fold to its mark, where the mark had to move away.
  for(const Pattern_piece& piece : pattern.pieces)
    for(const Polyline_2d& leader : piece.leaders)
    {
      svg << "  <polyline fill=\"none\" stroke=\"#000000\" stroke-width=\"" << svg_number(line / 3) << "\" points=\"";
      for(std::size_t i = 0; i < leader.size(); ++i)
        svg << (i == 0 ? "" : " ") << frame.point(piece, leader[i]);
      svg << "\"/>\n";
    }
  svg << "</g>\n";
}

inline bool write_pattern_svg(const Pattern& pattern, const std::string& filename, std::string& error)
{
  const std::size_t sheets = (std::max)(std::size_t(1), pattern.number_of_sheets);
  Svg_frame frame;
  frame.mm = pattern.unit == "cm" ? 10. : pattern.unit == "m" ? 1000. : pattern.unit == "in" ? 25.4 : 1.;
  frame.pitch = pattern.sheet_width + sheet_gap(pattern);
  frame.height = pattern.sheet_height;
  const double width = sheets * frame.pitch - sheet_gap(pattern);
  const double line = 0.001 * frame.mm * (std::max)(pattern.sheet_width, pattern.sheet_height);

  std::ostringstream svg;
  svg << std::setprecision(10);
  svg << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      << "<svg xmlns=\"http://www.w3.org/2000/svg\" xmlns:inkscape=\"http://www.inkscape.org/namespaces/inkscape\"\n"
      << "     width=\"" << frame.mm * width << "mm\" height=\"" << frame.mm * frame.height << "mm\" viewBox=\"0 0 "
      << frame.mm * width << ' ' << frame.mm * frame.height << "\">\n";
  write_sheet_layer(svg, pattern, frame, sheets, line);
  write_cut_layer(svg, pattern, frame, line);
  // Tab and allowance score lines dashed (blue); the papercraft conventions for the folds inside
  // the pieces: mountain dash-dot (brown), valley dashed (green), a little thicker.
  const std::string score_width = "stroke-width=\"" + svg_number(line) + "\" ";
  const std::string fold_width = "stroke-width=\"" + svg_number(1.5 * line) + "\" ";
  write_fold_layer(svg, pattern, frame, "FOLD",
                   "stroke=\"#0050d0\" " + score_width + "stroke-dasharray=\"" + svg_number(4 * line) + ',' + svg_number(2 * line) + "\"",
                   [](const Pattern_piece& p) -> const std::vector<Polyline_2d>& { return p.fold_lines; });
  write_fold_layer(svg, pattern, frame, "MOUNTAIN",
                   "stroke=\"#a05000\" " + fold_width + "stroke-dasharray=\"" + svg_number(6 * line) + ',' +
                     svg_number(2 * line) + ',' + svg_number(line) + ',' + svg_number(2 * line) + "\"",
                   [](const Pattern_piece& p) -> const std::vector<Polyline_2d>& { return p.mountain_folds; });
  write_fold_layer(svg, pattern, frame, "VALLEY",
                   "stroke=\"#008040\" " + fold_width + "stroke-dasharray=\"" + svg_number(4 * line) + ',' + svg_number(2 * line) + "\"",
                   [](const Pattern_piece& p) -> const std::vector<Polyline_2d>& { return p.valley_folds; });
  write_label_layer(svg, pattern, frame, line);
  svg << "</svg>\n";
  if(!frame.finite)
  {
    error = "the pattern has a coordinate that is not finite; nothing written to " + filename;
    return false;
  }
  if(frame.first_touching_cut_line != std::size_t(-1))
  {
    error = "the cut line of patch " + std::to_string(frame.first_touching_cut_line) +
            " touches itself once converted to the SVG's millimetres (its outline comes within rounding of itself); "
            "nothing written to " + filename;
    return false;
  }
  return Developable_common::commit_file(filename, svg.str(), error);
}

} // namespace Cut_pattern
} // namespace internal
} // namespace Polygon_mesh_processing
} // namespace CGAL

#endif // CGAL_POLYGON_MESH_PROCESSING_INTERNAL_CUT_PATTERN_SVG_WRITER_H
