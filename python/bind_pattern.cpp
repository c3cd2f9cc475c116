// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// write_cut_pattern() on NumPy arrays: the flat pieces to an SVG, DXF or PDF file.

#include "binding_results.h"

#include <CGAL/Polygon_mesh_processing/write_cut_pattern.h>

#include <cctype>

namespace developable_python {

namespace {


// The sizes whose defaults derive from others (the spacing from the sheet, the margin from the
// spacing, the text height and the tolerance from the unit).
struct Derived_sizes
{
  std::optional<double> piece_spacing, sheet_margin, minimum_text_height, cut_line_tolerance;
};

PMP::Cut_pattern_pdf_page pdf_page_of(std::string name)
{
  for(char& c : name)
    c = char(std::tolower(static_cast<unsigned char>(c)));
  if(name == "sheet")
    return PMP::Cut_pattern_pdf_page::SHEET;
  if(name == "a4")
    return PMP::Cut_pattern_pdf_page::A4;
  if(name == "letter")
    return PMP::Cut_pattern_pdf_page::LETTER;
  refuse("INVALID_PARAMETER", "pdf_page must be \"sheet\", \"a4\" or \"letter\", got \"" + name + "\"");
}

PMP::Cut_pattern_result write(const std::string& filename, py::handle V_object, py::handle F_object,
                              py::handle face_patch, py::handle uv_object, py::handle seam_edges,
                              double length_unit_in_millimeters, double sheet_width, double sheet_height,
                              double seam_allowance, double glue_tab_width, const Derived_sizes& sizes,
                              double maximum_edge_strain, double fold_angle, const std::string& pdf_page)
{
  const Real_array V = real_array(V_object, "V", 3);
  const Index_array F = index_array(F_object, "F", 3);
  const Mesh_arrays arrays = mesh_arrays(V, F);
  const Index_array patches = patch_array(face_patch, arrays.number_of_faces);
  const Real_array uv = real_array(uv_object, "uv", 3, F.shape(0), 2);
  const Index_array user_seam_rows =
    seam_edges.is_none() ? Index_array(std::vector<py::ssize_t>{ 0, 2 }) : index_array(seam_edges, "seam_edges", 2);
  const PMP::Cut_pattern_pdf_page page = pdf_page_of(pdf_page);
  PMP::Cut_pattern_result result;
  {
    py::gil_scoped_release release;
    Mesh mesh;
    make_mesh(arrays, mesh);
    auto patch = mesh.add_property_map<Face, int>("f:developable_python_patch", 0).first;
    for(const Face f : mesh.faces())
      patch[f] = int(patches.data()[f.idx()]);
    auto user_seam = mesh.add_property_map<Edge, bool>("e:developable_python_user_seam", false).first;
    for(const Edge e : edges_of(mesh, user_seam_rows, "seam_edges"))
      user_seam[e] = true;
    auto uv_map = mesh.add_property_map<Halfedge, Kernel::Point_2>("h:developable_python_uv").first;
    const std::vector<Halfedge> corners = corner_halfedges(mesh, arrays);
    for(std::size_t c = 0; c < corners.size(); ++c)
      uv_map[corners[c]] = Kernel::Point_2(uv.data()[2 * c], uv.data()[2 * c + 1]);
    const auto np = CGAL::parameters::length_unit_in_millimeters(length_unit_in_millimeters)
                      .sheet_width(sheet_width)
                      .sheet_height(sheet_height)
                      .seam_allowance(seam_allowance)
                      .glue_tab_width(glue_tab_width)
                      .maximum_edge_strain(maximum_edge_strain)
                      .fold_angle(fold_angle)
                      .edge_is_constrained_map(user_seam)
                      .pdf_page(page);
    const auto add_spacing = [](const auto& with, double v) { return with.piece_spacing(v); };
    const auto add_margin = [](const auto& with, double v) { return with.sheet_margin(v); };
    const auto add_text = [](const auto& with, double v) { return with.minimum_text_height(v); };
    const auto add_tolerance = [](const auto& with, double v) { return with.cut_line_tolerance(v); };
    result = with_optional(np, sizes.piece_spacing, add_spacing, [&](const auto& a) {
      return with_optional(a, sizes.sheet_margin, add_margin, [&](const auto& b) {
        return with_optional(b, sizes.minimum_text_height, add_text, [&](const auto& c) {
          return with_optional(c, sizes.cut_line_tolerance, add_tolerance, [&](const auto& with) {
            return PMP::write_cut_pattern(filename, mesh, patch, uv_map, with);
          });
        });
      });
    });
  }
  refuse_unless(result, cut_pattern_status_names);
  return result;
}

} // namespace

void register_pattern(py::module_& m)
{
  using namespace pybind11::literals;
  m.def(
    "write_cut_pattern",
    [](Path_like filename, Array_like V, Array_like F, Array_like face_patch, Array_like uv,
       Optional_array_like seam_edges, double length_unit_in_millimeters, double sheet_width, double sheet_height,
       double seam_allowance, double glue_tab_width, std::optional<double> piece_spacing,
       std::optional<double> sheet_margin, std::optional<double> minimum_text_height,
       std::optional<double> cut_line_tolerance, double maximum_edge_strain, double fold_angle,
       const std::string& pdf_page) {
      const Derived_sizes sizes{ piece_spacing, sheet_margin, minimum_text_height, cut_line_tolerance };
      // A str, bytes or an os.PathLike (pathlib.Path).
      const std::string name = py::str(py::module_::import("os").attr("fsdecode")(filename));
      return write(name, V, F, face_patch, uv, seam_edges, length_unit_in_millimeters, sheet_width, sheet_height,
                   seam_allowance, glue_tab_width, sizes, maximum_edge_strain, fold_angle, pdf_page);
    },
    "filename"_a, "V"_a, "F"_a, "face_patch"_a, "uv"_a, py::kw_only(), "seam_edges"_a = py::none(),
    "length_unit_in_millimeters"_a = 1., "sheet_width"_a = 0., "sheet_height"_a = 0., "seam_allowance"_a = 0.,
    "glue_tab_width"_a = 0., "piece_spacing"_a = py::none(), "sheet_margin"_a = py::none(),
    "minimum_text_height"_a = py::none(), "cut_line_tolerance"_a = py::none(), "maximum_edge_strain"_a = 0.005,
    "fold_angle"_a = 30., "pdf_page"_a = "sheet",
    R"(Writes the flat pieces (face_patch, uv as unfold_developable_patches() gives them) as a cut
pattern to filename (a str or a pathlib.Path), SVG, DXF or PDF by its extension (CGAL::Polygon_mesh_processing::write_cut_pattern()):
numbered pieces, seam marks, fold lines, nested on sheets of sheet_width x sheet_height (mesh
units; 0 x 0: one sheet that holds all). The sizes are in mesh units; length_unit_in_millimeters
says how long a mesh unit is. Defaults when None: piece_spacing 0.5 % of the sheet's shorter side,
sheet_margin the spacing, minimum_text_height 2 mm, cut_line_tolerance 0.2 mm. pdf_page: "sheet"
(a page per sheet), "a4" or "letter" (tiles). Returns a Cut_pattern_result; nothing is written if
it raises.)");
}

} // namespace developable_python
