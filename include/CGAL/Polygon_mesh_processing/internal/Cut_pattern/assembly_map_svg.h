// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Writes an assembly map as one SVG page, in millimetres (one unit of the view box is 1 mm). One
// group per view, marked as a layer for Inkscape and labelled with the view's title; in it the
// faces in drawing order (farthest first), each a closed path filled and stroked thinly with its
// colour (the stroke closes the hairline gaps that antialiasing leaves between filled triangles)
// and tagged with its piece (class "pN"); consecutive faces of one fill share a path. Right after a face come its piece borders (class
// "border", dark) and its outline against the background or the model behind (class "outline",
// thin grey): drawn with the face, so that a nearer face drawn later hides them too. Then the
// piece numbers (class "number"), black with a white outline (paint-order) so that they read
// over any fill; a number placed beside the model comes after its line to the piece (class
// "leader", from the dot of class "anchor" on the piece). Coordinates are written to 0.01 mm.
//
// The file is committed at once (Developable_common/file_commit.h): a failure leaves no partial
// file, and an existing file is replaced.

#ifndef CGAL_POLYGON_MESH_PROCESSING_INTERNAL_CUT_PATTERN_ASSEMBLY_MAP_SVG_H
#define CGAL_POLYGON_MESH_PROCESSING_INTERNAL_CUT_PATTERN_ASSEMBLY_MAP_SVG_H

#include <CGAL/Polygon_mesh_processing/internal/Developable_common/depth_order.h>
#include <CGAL/Polygon_mesh_processing/internal/Cut_pattern/assembly_map_labels.h>
#include <CGAL/Polygon_mesh_processing/internal/Cut_pattern/assembly_map_views.h>
#include <CGAL/Polygon_mesh_processing/internal/Developable_common/svg_text.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

namespace CGAL {
namespace Polygon_mesh_processing {
namespace internal {
namespace Cut_pattern {

using Developable_common::Drawn_polygon;

// The flags of a side of a drawn polygon.
constexpr unsigned char piece_border_side = 1, outline_side = 2;

struct Drawn_view
{
  View_frame frame;
  std::vector<Drawn_polygon> polygons;  // in drawing order
  std::vector<std::uint32_t> fills;   // per polygon, 0xRRGGBB
  std::vector<std::size_t> patches;   // per polygon
  std::vector<Map_label> labels;
};

using Developable_common::Svg_text;

// The sides of the polygons [first, end) of `view` whose flags have `bit`, as one path of
// separate segments (nothing if none).
inline void write_sides(Svg_text& svg, const Drawn_view& view, std::size_t first, std::size_t end, unsigned char bit,
                        const char* css_class)
{
  bool any = false;
  for(std::size_t k = first; k < end; ++k)
  {
    const Drawn_polygon& p = view.polygons[k];
    for(std::size_t i = 0; i < p.corners.size(); ++i)
    {
      if(!(p.side[i] & bit))
        continue;
      const Eigen::Vector3d& a = p.corners[i];
      const Eigen::Vector3d& b = p.corners[(i + 1) % p.corners.size()];
      svg << (any ? "M" : "<path class=\"") << (any ? "" : css_class) << (any ? "" : "\" d=\"M");
      svg.number(a[0]) << " ";
      svg.number(a[1]) << "L";
      svg.number(b[0]) << " ";
      svg.number(b[1]);
      any = true;
    }
  }
  if(any)
    svg << "\"/>\n";
}

inline void write_view(Svg_text& svg, const Drawn_view& view, std::size_t index, const Page_layout& page)
{
  const View_frame& f = view.frame;
  svg << "<g id=\"view-" << std::to_string(index + 1) << "\" inkscape:groupmode=\"layer\" inkscape:label=\""
      << f.view.name << "\">\n";
  svg << "<text class=\"title\" x=\"";
  svg.number(f.left) << "\" y=\"";
  svg.number(f.top - 0.3 * page.title) << "\">" << f.view.name << "</text>\n";
  auto has_lines = [](const Drawn_polygon& p) {
    return std::any_of(p.side.begin(), p.side.end(), [](unsigned char flag) { return flag != 0; });
  };
  for(std::size_t k = 0; k < view.polygons.size();)
  {
    // A run of polygons of one fill is one path of several closed subpaths, and their lines one
    // path after it: the same drawing, if the run's polygons overlap no other (their lines drawn
    // after them cover nothing drawn later), or if only the last has lines.
    std::size_t end = k + 1;
    while(end < view.polygons.size() && view.fills[end] == view.fills[k] && view.patches[end] == view.patches[k] &&
          ((!view.polygons[end - 1].overlaps && !view.polygons[end].overlaps) || !has_lines(view.polygons[end - 1])))
      ++end;
    svg << "<path class=\"p" << std::to_string(view.patches[k]) << "\" fill=\"";
    svg.colour(view.fills[k]) << "\" stroke=\"";
    svg.colour(view.fills[k]) << "\" d=\"";
    for(std::size_t j = k; j < end; ++j)
    {
      const Drawn_polygon& p = view.polygons[j];
      for(std::size_t i = 0; i < p.corners.size(); ++i)
      {
        svg << (i == 0 ? "M" : "L");
        svg.number(p.corners[i][0]) << " ";
        svg.number(p.corners[i][1]);
      }
      svg << "Z";
    }
    svg << "\"/>\n";
    write_sides(svg, view, k, end, outline_side, "outline");
    write_sides(svg, view, k, end, piece_border_side, "border");
    k = end;
  }
  for(const Map_label& label : view.labels)
  {
    if(label.leader)
    {
      // From the piece to the edge of the number's box.
      const double du = label.anchor_u - label.u, dv = label.anchor_v - label.v;
      const double t = (std::min)({ 1., std::abs(du) > 0 ? label.half_width / std::abs(du) : 1.,
                                    std::abs(dv) > 0 ? label.half_height / std::abs(dv) : 1. });
      svg << "<path class=\"leader\" d=\"M";
      svg.number(label.anchor_u) << " ";
      svg.number(label.anchor_v) << "L";
      svg.number(label.u + t * du) << " ";
      svg.number(label.v + t * dv) << "\"/>\n<circle class=\"anchor\" cx=\"";
      svg.number(label.anchor_u) << "\" cy=\"";
      svg.number(label.anchor_v) << "\" r=\"0.45\"/>\n";
    }
    // Centred on the box: the digits' baseline is 0.36 em below the middle of their height.
    svg << "<text class=\"number\" x=\"";
    svg.number(label.u) << "\" y=\"";
    svg.number(label.v + 0.36 * label.font_size) << "\" font-size=\"";
    svg.number(label.font_size) << "\" stroke-width=\"";
    svg.number(0.3 * label.font_size) << "\">" << std::to_string(label.number) << "</text>\n";
  }
  svg << "</g>\n";
}

inline bool write_assembly_map_svg(const Page_layout& page, const std::vector<Drawn_view>& views,
                                   std::size_t number_of_pieces, const std::string& filename, std::string& error)
{
  Svg_text svg;
  svg.begin_page(page.width, page.height, " xmlns:inkscape=\"http://www.inkscape.org/namespaces/inkscape\"\n    ");
  svg << "<style>\n"
      << "path{stroke-width:0.1;stroke-linejoin:round}\n"
      << ".border{fill:none;stroke:#1a1a1a;stroke-width:0.35;stroke-linecap:round}\n"
      << ".outline{fill:none;stroke:#707070;stroke-width:0.18;stroke-linecap:round}\n"
      << ".leader{fill:none;stroke:#000000;stroke-width:0.2}\n"
      << ".anchor{fill:#000000;stroke:#ffffff;stroke-width:0.15}\n"
      << "text{font-family:sans-serif}\n"
      << ".heading{font-size:6px;font-weight:bold}\n"
      << ".title{font-size:4.2px}\n"
      << ".number{font-weight:bold;text-anchor:middle;fill:#000000;stroke:#ffffff;paint-order:stroke;"
         "stroke-linejoin:round}\n"
      << "</style>\n";
  svg << "<rect width=\"";
  svg.number(page.width) << "\" height=\"";
  svg.number(page.height) << "\" fill=\"#ffffff\"/>\n";
  svg << "<text class=\"heading\" x=\"";
  svg.number(page.margin) << "\" y=\"";
  svg.number(page.margin + 6) << "\">Assembly map: " << std::to_string(number_of_pieces)
                               << (number_of_pieces == 1 ? " piece" : " pieces")
                               << ", each numbered as on the cut pattern; thick lines: where pieces meet</text>\n";
  for(std::size_t k = 0; k < views.size(); ++k)
    write_view(svg, views[k], k, page);
  return svg.end_page_and_commit(filename, "the assembly map", error);
}

} // namespace Cut_pattern
} // namespace internal
} // namespace Polygon_mesh_processing
} // namespace CGAL

#endif // CGAL_POLYGON_MESH_PROCESSING_INTERNAL_CUT_PATTERN_ASSEMBLY_MAP_SVG_H
