// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The steps of write_developability_picture() that do not depend on the user's types (the
// compiled library holds them; a header-only translation unit has them inline): the panels laid
// out side by side under their titles (picture_panels.h), the input and the result shaded by the
// |angle defect| of their vertices on one colour scale, the pieces coloured as on the assembly map
// (Cut_pattern/assembly_map_colours.h), the scale below, and the file written (picture_svg.h, or
// picture_png.h with cairo).
//
// A face's colour is that of the mean over its corners of |angle defect| / maximum, clamped to 1
// (a vertex that is not interior counts 0), in 32 steps: from a pale blue-grey (developable)
// through amber and red to dark red; the scale's maximum is the 90th percentile of the |angle
// defect| of the input's interior vertices (at least 4 thresholds), so that the input uses the
// whole scale and what is left of it on the result stands out.

#ifndef CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABILITY_MEASURES_PICTURE_STEPS_H
#define CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABILITY_MEASURES_PICTURE_STEPS_H

#include <CGAL/Polygon_mesh_processing/Developability_picture_result.h>
#include <CGAL/Polygon_mesh_processing/internal/Cut_pattern/assembly_map_colours.h>
#include <CGAL/Polygon_mesh_processing/internal/Developability_measures/picture_drawing.h>
#include <CGAL/Polygon_mesh_processing/internal/Developability_measures/picture_input.h>
#include <CGAL/Polygon_mesh_processing/internal/Developability_measures/picture_panels.h>
#include <CGAL/Polygon_mesh_processing/internal/Developability_measures/picture_svg.h>
#ifdef CGAL_DEVELOPABLE_APPROXIMATION_WITH_CAIRO
#include <CGAL/Polygon_mesh_processing/internal/Developability_measures/picture_png.h>
#endif
#include <CGAL/Polygon_mesh_processing/internal/Developable_common/outcome.h>

#include <CGAL/number_type_config.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include <CGAL/Polygon_mesh_processing/internal/Developable_common/compiled_linkage_begin.h>

namespace CGAL {
namespace Polygon_mesh_processing {
namespace internal {
namespace Developability_measures {

// The colour of the scale at t in [0, 1], at brightness `shade`.
inline std::uint32_t defect_colour(double t, double shade)
{
  static const double stops[4][3] = { { 0.83, 0.87, 0.92 }, { 0.96, 0.77, 0.40 }, { 0.86, 0.27, 0.16 }, { 0.45, 0.04, 0.04 } };
  const double x = 3 * (std::min)(1., (std::max)(0., t));
  const int k = (std::min)(2, int(x));
  const double f = x - k;
  std::uint32_t c = 0;
  for(int channel = 0; channel < 3; ++channel)
  {
    const double value = shade * ((1 - f) * stops[k][channel] + f * stops[k + 1][channel]);
    c = (c << 8) | std::uint32_t(std::lround(255 * (std::min)(1., (std::max)(0., value))));
  }
  return c;
}

inline std::string percent_text(std::size_t part, std::size_t whole)
{
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.1f %%", whole > 0 ? 100. * double(part) / double(whole) : 0.);
  return buffer;
}

inline void count_developable(const Picture_mesh& p, double threshold, Developability_picture_panel& panel)
{
  for(std::size_t v = 0; v < p.interior.size(); ++v)
    if(p.interior[v])
    {
      ++panel.number_of_interior_vertices;
      panel.number_of_developable_vertices += std::abs(p.angle_defect[v]) < threshold;
    }
}

// The |angle defect| drawn darkest (see above).
inline double colour_scale_maximum(const Picture_mesh& input, double threshold)
{
  std::vector<double> defects;
  for(std::size_t v = 0; v < input.interior.size(); ++v)
    if(input.interior[v] && std::isfinite(input.angle_defect[v]))
      defects.push_back(std::abs(input.angle_defect[v]));
  double maximum = 0;
  if(!defects.empty())
  {
    std::nth_element(defects.begin(), defects.begin() + std::ptrdiff_t((defects.size() * 9) / 10), defects.end());
    maximum = defects[(defects.size() * 9) / 10];
  }
  maximum = (std::max)(maximum, 4 * threshold);
  return maximum > 0 ? maximum : 1e-3;
}

// Writes the picture of `in` to `filename` (.svg, or .png at `pixels_per_mm`); returns false with
// `result` set if it cannot.
CGAL_DEVELOPABLE_APPROXIMATION_COMPILED_STEP
bool make_and_write_picture(const Picture_input& in, const std::string& filename, bool png, double pixels_per_mm,
                            Developability_picture_result& result)
{
  namespace common = Developable_common;
  const common::Orthographic_view view = picture_view(in.input.mesh);

  // The extent of both meshes in the view: one scale and one frame for all panels.
  double low[2] = { std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity() };
  double high[2] = { -low[0], -low[1] };
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  double n = 0;
  for(const Picture_mesh* p : { &in.input, &in.result })
  {
    const std::vector<char> used = used_vertices(p->mesh);
    for(std::size_t i = 0; i < used.size(); ++i)
      if(used[i])
      {
        const Eigen::Vector3d& q = p->mesh.points[i];
        const double c[2] = { view.right.dot(q), view.up.dot(q) };
        for(int a = 0; a < 2; ++a)
        {
          low[a] = (std::min)(low[a], c[a]);
          high[a] = (std::max)(high[a], c[a]);
        }
        centre += q;
        n += 1;
      }
  }
  centre /= (std::max)(n, 1.);
  const double extent[2] = { (std::max)(high[0] - low[0], 1e-300), (std::max)(high[1] - low[1], 1e-300) };
  const double area_width = 120, margin = 8, title = 9, gap = 6, legend = 18;
  const double area_height = (std::min)(150., (std::max)(40., area_width * extent[1] / extent[0]));
  const double scale = 0.94 * (std::min)(area_width / extent[0], area_height / extent[1]);
  // Centred on the middle of the extent.
  centre += (0.5 * (low[0] + high[0]) - view.right.dot(centre)) * view.right +
            (0.5 * (low[1] + high[1]) - view.up.dot(centre)) * view.up;

  const std::size_t number_of_panels = in.has_pieces ? 3 : 2;
  Picture_drawing drawing;
  drawing.width = 2 * margin + double(number_of_panels) * area_width + double(number_of_panels - 1) * gap;
  drawing.height = 2 * margin + title + area_height + legend;
  auto frame_of = [&](std::size_t k) {
    common::View_frame frame;
    frame.view = view;
    frame.left = margin + double(k) * (area_width + gap);
    frame.top = margin + title;
    frame.width = area_width;
    frame.height = area_height;
    frame.scale = std::isfinite(scale) ? scale : 1;
    frame.centre = centre;
    return frame;
  };

  const double threshold = in.angle_defect_threshold;
  const double maximum = colour_scale_maximum(in.input, threshold);
  result.colour_scale_maximum = maximum;
  const std::vector<std::array<unsigned char, 3> > no_borders_input(in.input.mesh.faces.size(), { { 0, 0, 0 } });
  const std::vector<std::array<unsigned char, 3> > no_borders_result(in.result.mesh.faces.size(), { { 0, 0, 0 } });
  const char* names[2] = { "input", "result" };
  const Picture_mesh* meshes[2] = { &in.input, &in.result };
  for(std::size_t k = 0; k < 2; ++k)
  {
    const Picture_mesh& p = *meshes[k];
    Developability_picture_panel panel;
    count_developable(p, threshold, panel);
    panel.title = std::string(names[k]) + ": " + percent_text(panel.number_of_developable_vertices, panel.number_of_interior_vertices) +
                  " of the interior vertices developable";
    std::vector<double> value(p.mesh.points.size(), 0);
    for(std::size_t v = 0; v < value.size(); ++v)
      if(p.interior[v])
        value[v] = std::isfinite(p.angle_defect[v]) ? (std::min)(1., std::abs(p.angle_defect[v]) / maximum) : 1.;
    auto fill = [&](common::Index f, double shade) {
      const auto& face = p.mesh.faces[f];
      const double t = (value[face[0]] + value[face[1]] + value[face[2]]) / 3;
      return defect_colour(std::round(32 * t) / 32, shade);
    };
    panel.number_of_drawn_polygons =
      draw_panel(p.mesh, frame_of(k), k == 0 ? no_borders_input : no_borders_result, fill, drawing);
    result.panels.push_back(panel);
  }
  if(in.has_pieces)
  {
    Developability_picture_panel panel;
    std::vector<char> has_faces(in.number_of_patches, 0);
    for(common::Index p : in.patch_of)
      has_faces[p] = 1;
    for(char h : has_faces)
      panel.number_of_pieces += std::size_t(h);
    const std::vector<std::array<unsigned char, 3> > borders =
      piece_borders(in.result.mesh, in.patch_of, in.edge_is_seam, in.edge_fold_angle);
    for(const auto& sides : borders)
      for(unsigned char flag : sides)
        panel.number_of_fold_edges += (flag & (mountain_flag | valley_flag)) != 0;
    panel.number_of_fold_edges /= 2; // each fold is a side of its two faces
    panel.title = "the result in " + std::to_string(panel.number_of_pieces) +
                  (panel.number_of_pieces == 1 ? " piece" : " pieces");
    Cut_pattern::Piece_colours colours;
    auto fill = [&](common::Index f, double shade) { return colours.fill(in.patch_of[f], shade); };
    panel.number_of_drawn_polygons =
      draw_panel(in.result.mesh, frame_of(2), borders, fill, drawing);
    result.panels.push_back(panel);
  }
  for(std::size_t k = 0; k < result.panels.size(); ++k)
    drawing.texts.push_back({ { { margin + double(k) * (area_width + gap), margin + 0.6 * title } }, 4, result.panels[k].title, false, false });

  // The scale: 32 steps, 90 mm long, labelled in degrees.
  const double bar_left = margin, bar_top = margin + title + area_height + 4, bar_width = 90, bar_height = 4;
  for(int step = 0; step < 32; ++step)
  {
    Picture_polygon box;
    const double x0 = bar_left + bar_width * step / 32, x1 = bar_left + bar_width * (step + 1) / 32;
    box.corners = { { { x0, bar_top } }, { { x0, bar_top + bar_height } }, { { x1, bar_top + bar_height } }, { { x1, bar_top } } };
    box.fill = defect_colour(double(step) / 31, 1);
    drawing.polygons.push_back(box);
  }
  char label[160];
  std::snprintf(label, sizeof(label), "%.3g", maximum * 180 / CGAL_PI);
  drawing.texts.push_back({ { { bar_left, bar_top + bar_height + 4.5 } }, 3.5, "0", true, false });
  drawing.texts.push_back({ { { bar_left + bar_width, bar_top + bar_height + 4.5 } }, 3.5, std::string(label) + " or more", true, false });
  std::snprintf(label, sizeof(label), "|angle defect| of the vertices, degrees (developable: below %.3g)",
                threshold * 180 / CGAL_PI);
  drawing.texts.push_back({ { { bar_left + bar_width + 18, bar_top + bar_height - 0.5 } }, 3.5, label, false, false });
  if(in.has_pieces)
    drawing.texts.push_back({ { { margin + 2 * (area_width + gap), bar_top + bar_height - 0.5 } }, 3.5,
                              result.panels[2].number_of_fold_edges > 0
                                ? "thick lines: seams; dash-dot: mountain, dashed: valley folds"
                                : "thick lines: seams",
                              false, false });
  result.width = drawing.width;
  result.height = drawing.height;

  std::string error;
  bool written = false;
#ifdef CGAL_DEVELOPABLE_APPROXIMATION_WITH_CAIRO
  if(png)
    written = write_picture_png(drawing, pixels_per_mm, filename, result.pixel_width, result.pixel_height, error);
  else
#else
  (void)pixels_per_mm;
  CGAL_assertion(!png); // refused by the caller
#endif
    written = write_picture_svg(drawing, filename, error);
  if(!written)
    return Developable_common::refuse(result, Developability_picture_status::WRITE_FAILED, error);
  return true;
}

} // namespace Developability_measures
} // namespace internal
} // namespace Polygon_mesh_processing
} // namespace CGAL

#include <CGAL/Polygon_mesh_processing/internal/Developable_common/compiled_linkage_end.h>

#endif // CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABILITY_MEASURES_PICTURE_STEPS_H
