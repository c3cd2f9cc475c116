// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The text of an SVG file being written: the page in millimetres (one unit of the view box is
// 1 mm), strings, coordinates to 0.01 mm and colours; it remembers whether a coordinate was not
// finite, so that the file is refused then, and is committed at once (file_commit.h), so that a
// failure leaves no partial file.

#ifndef CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_COMMON_SVG_TEXT_H
#define CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_COMMON_SVG_TEXT_H

#include <CGAL/Polygon_mesh_processing/internal/Developable_common/file_commit.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>

namespace CGAL {
namespace Polygon_mesh_processing {
namespace internal {
namespace Developable_common {

class Svg_text
{
public:
  // The XML declaration and the opening tag of a page `width` x `height` mm; `namespaces` adds
  // attributes to the tag (e.g. Inkscape's namespace).
  void begin_page(double width, double height, const char* namespaces = "")
  {
    *this << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\"" << namespaces
          << " width=\"";
    number(width) << "mm\" height=\"";
    number(height) << "mm\" viewBox=\"0 0 ";
    number(width) << " ";
    number(height) << "\">\n";
  }
  // Closes the page and writes it to `filename`; returns false with `error` set, and writes
  // nothing, if a coordinate was not finite (`what` names the drawing) or the file cannot be
  // written.
  bool end_page_and_commit(const std::string& filename, const std::string& what, std::string& error)
  {
    text += "</svg>\n";
    if(!finite)
    {
      error = what + " has a coordinate that is not finite; nothing written to " + filename;
      return false;
    }
    return commit_file(filename, text, error);
  }

  Svg_text& operator<<(const std::string& s)
  {
    text += s;
    return *this;
  }
  Svg_text& operator<<(const char* s)
  {
    text += s;
    return *this;
  }
  // A coordinate, to 0.01 mm; false in `finite` once one is not finite.
  Svg_text& number(double x)
  {
    finite = finite && std::isfinite(x);
    char buffer[32];
    std::snprintf(buffer, sizeof(buffer), "%.2f", x);
    text += buffer;
    return *this;
  }
  Svg_text& colour(std::uint32_t c)
  {
    char buffer[8];
    std::snprintf(buffer, sizeof(buffer), "#%06x", unsigned(c & 0xffffff));
    text += buffer;
    return *this;
  }
  std::string text;
  bool finite = true;
};

} // namespace Developable_common
} // namespace internal
} // namespace Polygon_mesh_processing
} // namespace CGAL

#endif // CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_COMMON_SVG_TEXT_H
