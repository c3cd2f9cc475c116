// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The text of an SVG file being written: strings, coordinates to 0.01 (millimetres, in the
// package's drawings) and colours; it remembers whether a coordinate was not finite, so that the
// writer can refuse to write such a file.

#ifndef CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_COMMON_SVG_TEXT_H
#define CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_COMMON_SVG_TEXT_H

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
