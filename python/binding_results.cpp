// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The result classes: each field read-only, under its C++ name; `as_dict()` and a repr that
// lists them.

#include "binding_results.h"


#include <string>
#include <vector>

namespace developable_python {

const char* const approximation_status_names[] = { "SUCCESS", "EMPTY_MESH", "NOT_TRIANGLE_MESH", "INVALID_MESH",
                                                   "NON_FINITE_COORDINATES", "INVALID_PARAMETER",
                                                   "FACTORIZATION_FAILED", "SOLVE_FAILED" };
const char* const angle_defect_status_names[] = { "SUCCESS", "EMPTY_MESH", "INVALID_MESH", "NON_FINITE_COORDINATES",
                                                  "INVALID_PARAMETER" };
const char* const surface_deviation_status_names[] = { "SUCCESS", "EMPTY_MESH", "NOT_TRIANGLE_MESH", "INVALID_MESH",
                                                       "NON_FINITE_COORDINATES", "COORDINATES_TOO_LARGE",
                                                       "DEGENERATE_REFERENCE", "INVALID_PARAMETER" };
const char* const patches_status_names[] = { "SUCCESS", "EMPTY_MESH", "NOT_TRIANGLE_MESH", "INVALID_MESH",
                                             "NON_FINITE_COORDINATES", "INVALID_PARAMETER" };
const char* const cut_pattern_status_names[] = { "SUCCESS", "EMPTY_MESH", "NOT_TRIANGLE_MESH", "INVALID_MESH",
                                                 "NON_FINITE_COORDINATES", "INVALID_PARAMETER", "INVALID_PIECE",
                                                 "PIECE_TOO_LARGE", "FORMAT_UNAVAILABLE", "WRITE_FAILED" };
const char* const unfolding_method_names[] = { "NONE", "ISOMETRIC", "ARAP" };

// The names must follow the enumerations: a new enumerator at the end fails to compile here.
static_assert(int(PMP::Developable_approximation_status::SOLVE_FAILED) == 7, "approximation_status_names");
static_assert(int(PMP::Angle_defect_status::INVALID_PARAMETER) == 4, "angle_defect_status_names");
static_assert(int(PMP::Surface_deviation_status::INVALID_PARAMETER) == 7, "surface_deviation_status_names");
static_assert(int(PMP::Developable_patches_status::INVALID_PARAMETER) == 5, "patches_status_names");
static_assert(int(PMP::Cut_pattern_status::WRITE_FAILED) == 9, "cut_pattern_status_names");
static_assert(int(PMP::Patch_unfolding_method::ARAP) == 2, "unfolding_method_names");

namespace {

// A class whose fields are listed as they are declared, for as_dict() and the repr.
template <typename T>
class Result_class
{
public:
  Result_class(py::module_& m, const char* name, const char* doc) : m_class(m, name, doc), m_names(new std::vector<std::string>) {}

  template <typename Member>
  Result_class& field(const char* name, Member T::*member)
  {
    m_class.def_readonly(name, member);
    m_names->push_back(name);
    return *this;
  }
  template <typename Getter>
  Result_class& property(const char* name, Getter getter)
  {
    m_class.def_property_readonly(name, getter);
    m_names->push_back(name);
    return *this;
  }
  // Adds as_dict() and __repr__ (a result is a value: printed whole).
  void done()
  {
    const std::shared_ptr<std::vector<std::string> > names = m_names;
    m_class.def("as_dict", [names](py::object self) {
      // Nested results (the reports of the pieces) as dicts too, so that json.dumps() takes it.
      const auto plain = [](py::object value) -> py::object {
        return py::hasattr(value, "as_dict") ? value.attr("as_dict")() : value;
      };
      py::dict d;
      for(const std::string& n : *names)
      {
        py::object value = self.attr(n.c_str());
        if(py::isinstance<py::list>(value))
        {
          py::list items;
          for(py::handle item : value)
            items.append(plain(py::reinterpret_borrow<py::object>(item)));
          value = items;
        }
        d[py::str(n)] = plain(value);
      }
      return d;
    }, "The fields as a dict (nested results as dicts).");
    m_class.def("__repr__", [names](py::object self) {
      std::string text = std::string(py::str(self.attr("__class__").attr("__name__"))) + "(";
      for(std::size_t i = 0; i < names->size(); ++i)
      {
        // Long lists (the pieces of a pattern) are summarised: a repr is read on a terminal.
        const py::object value = self.attr((*names)[i].c_str());
        const bool long_list = py::isinstance<py::list>(value) && py::len(value) > 3;
        text += (i ? ", " : "") + (*names)[i] + "=" +
                (long_list ? "[... " + std::to_string(py::len(value)) + " items]" : std::string(py::repr(value)));
      }
      return text + ")";
    });
  }
  py::class_<T>& cls() { return m_class; }

private:
  py::class_<T> m_class;
  std::shared_ptr<std::vector<std::string> > m_names;
};

template <typename T>
auto status_of(const char* const* names)
{
  return [names](const T& r) { return std::string(names[int(r.status)]); };
}

} // namespace

void register_results(py::module_& m)
{
  typedef PMP::Developable_approximation_result Approximation;
  Result_class<Approximation>(m, "Developable_approximation_result", "What developable_approximation() did.")
    .property("status", status_of<Approximation>(approximation_status_names))
    .field("message", &Approximation::message)
    .field("number_of_iterations", &Approximation::number_of_iterations)
    .field("converged", &Approximation::converged)
    .field("stopped_by_visitor", &Approximation::stopped_by_visitor)
    .field("max_displacement", &Approximation::max_displacement)
    .field("final_cone_angle", &Approximation::final_cone_angle)
    .property("normalization_center", [](const Approximation& r) {
      return py::make_tuple(r.normalization_center[0], r.normalization_center[1], r.normalization_center[2]);
    })
    .field("normalization_scale", &Approximation::normalization_scale)
    .field("max_deviation", &Approximation::max_deviation)
    .field("reference_run_iterations", &Approximation::reference_run_iterations)
    .field("reference_run_max_deviation", &Approximation::reference_run_max_deviation)
    .property("max_displacement_in_mesh_units", &Approximation::max_displacement_in_mesh_units)
    .property("max_deviation_in_mesh_units", &Approximation::max_deviation_in_mesh_units)
    .done();

  typedef PMP::Developable_approximation_iteration Iteration;
  Result_class<Iteration>(m, "Developable_approximation_iteration", "The report of one iteration, given to the callback.")
    .field("iteration", &Iteration::iteration)
    .field("in_reference_run", &Iteration::in_reference_run)
    .field("cone_angle", &Iteration::cone_angle)
    .field("max_displacement", &Iteration::max_displacement)
    .field("vertices_at_deviation_bound", &Iteration::vertices_at_deviation_bound)
    .field("mean_neighborhood_size", &Iteration::mean_neighborhood_size)
    .field("neighborhood_seconds", &Iteration::neighborhood_seconds)
    .field("normal_fit_seconds", &Iteration::normal_fit_seconds)
    .field("local_step_seconds", &Iteration::local_step_seconds)
    .field("global_step_seconds", &Iteration::global_step_seconds)
    .done();

  typedef PMP::Angle_defect_statistics Statistics;
  Result_class<Statistics>(m, "Angle_defect_statistics", "The statistics of the angle defects of a mesh (radians).")
    .property("status", status_of<Statistics>(angle_defect_status_names))
    .field("message", &Statistics::message)
    .field("number_of_interior_vertices", &Statistics::number_of_interior_vertices)
    .field("number_of_developable_vertices", &Statistics::number_of_developable_vertices)
    .field("developable_fraction", &Statistics::developable_fraction)
    .field("mean", &Statistics::mean)
    .field("median", &Statistics::median)
    .field("percentile_90", &Statistics::percentile_90)
    .field("max", &Statistics::max)
    .field("total", &Statistics::total)
    .done();

  typedef PMP::Surface_deviation Deviation;
  Result_class<Deviation>(m, "Surface_deviation", "How far a mesh is from a reference (mesh units).")
    .property("status", status_of<Deviation>(surface_deviation_status_names))
    .field("message", &Deviation::message)
    .field("hausdorff_distance", &Deviation::hausdorff_distance)
    .field("reference_to_mesh", &Deviation::reference_to_mesh)
    .field("mesh_to_reference", &Deviation::mesh_to_reference)
    .field("max_vertex_distance", &Deviation::max_vertex_distance)
    .field("reference_diagonal", &Deviation::reference_diagonal)
    .field("error_bound", &Deviation::error_bound)
    .done();

  typedef PMP::Developable_patch_report Patch;
  Result_class<Patch>(m, "Developable_patch_report", "One patch laid flat.")
    .field("number_of_faces", &Patch::number_of_faces)
    .field("area", &Patch::area)
    .field("unfolded_area", &Patch::unfolded_area)
    .field("area_ratio", &Patch::area_ratio)
    .field("max_edge_strain", &Patch::max_edge_strain)
    .field("rms_edge_strain", &Patch::rms_edge_strain)
    .field("number_of_flipped_faces", &Patch::number_of_flipped_faces)
    .field("is_disk", &Patch::is_disk)
    .field("outline_is_simple", &Patch::outline_is_simple)
    .field("outline_length", &Patch::outline_length)
    .property("method", [](const Patch& p) { return std::string(unfolding_method_names[int(p.method)]); })
    .field("number_of_fold_edges", &Patch::number_of_fold_edges)
    .field("within_strain_bound", &Patch::within_strain_bound)
    .done();

  typedef PMP::Developable_patches_result Patches_result;
  Result_class<Patches_result>(m, "Developable_patches_result", "The patches of a mesh and their flat pieces.")
    .property("status", status_of<Patches_result>(patches_status_names))
    .field("message", &Patches_result::message)
    .field("number_of_patches", &Patches_result::number_of_patches)
    .field("seam_length", &Patches_result::seam_length)
    .field("max_edge_strain", &Patches_result::max_edge_strain)
    .field("rms_edge_strain", &Patches_result::rms_edge_strain)
    .field("area_share_within_strain_bound", &Patches_result::area_share_within_strain_bound)
    .field("maximum_edge_strain", &Patches_result::maximum_edge_strain)
    .field("fold_angle", &Patches_result::fold_angle)
    .field("number_of_fold_edges", &Patches_result::number_of_fold_edges)
    .field("number_of_mountain_fold_edges", &Patches_result::number_of_mountain_fold_edges)
    .field("fold_length", &Patches_result::fold_length)
    .field("max_fold_angle", &Patches_result::max_fold_angle)
    .field("patches", &Patches_result::patches)
    .property("all_within_strain_bound", &Patches_result::all_within_strain_bound)
    .done();

  typedef PMP::Developable_refinement_result Refinement;
  Result_class<Refinement>(m, "Developable_refinement_result", "What refine_developable_patches() did.")
    .property("status", status_of<Refinement>(patches_status_names))
    .field("message", &Refinement::message)
    .field("number_of_iterations", &Refinement::number_of_iterations)
    .field("number_of_inner_vertices", &Refinement::number_of_inner_vertices)
    .field("number_of_inner_vertices_above_bound", &Refinement::number_of_inner_vertices_above_bound)
    .field("initial_max_inner_angle_defect", &Refinement::initial_max_inner_angle_defect)
    .field("max_inner_angle_defect", &Refinement::max_inner_angle_defect)
    .field("maximum_angle_defect", &Refinement::maximum_angle_defect)
    .field("max_deviation", &Refinement::max_deviation)
    .field("maximum_deviation", &Refinement::maximum_deviation)
    .field("number_of_vertices_at_deviation_bound", &Refinement::number_of_vertices_at_deviation_bound)
    .field("max_inner_angle_defect_of_patch", &Refinement::max_inner_angle_defect_of_patch)
    .property("all_within_angle_defect_bound", &Refinement::all_within_angle_defect_bound)
    .done();

  typedef PMP::Developable_merging_result Merging;
  Result_class<Merging>(m, "Developable_merging_result", "What merge_developable_patches() did.")
    .property("status", status_of<Merging>(patches_status_names))
    .field("message", &Merging::message)
    .field("initial_number_of_patches", &Merging::initial_number_of_patches)
    .field("number_of_merges", &Merging::number_of_merges)
    .field("number_of_runs", &Merging::number_of_runs)
    .field("patches", &Merging::patches)
    .field("refinement", &Merging::refinement)
    .done();

  typedef PMP::Cut_pattern_piece_report Piece;
  Result_class<Piece>(m, "Cut_pattern_piece_report", "One piece of a cut pattern (the pattern's unit).")
    .field("patch", &Piece::patch)
    .field("number", &Piece::number)
    .field("sheet", &Piece::sheet)
    .field("area_3d", &Piece::area_3d)
    .field("flat_area", &Piece::flat_area)
    .field("cut_area", &Piece::cut_area)
    .field("number_of_tabs", &Piece::number_of_tabs)
    .field("outline_vertices", &Piece::outline_vertices)
    .field("outline_sharp_turns", &Piece::outline_sharp_turns)
    .field("outline_reflex_turns", &Piece::outline_reflex_turns)
    .field("outline_turns", &Piece::outline_turns)
    .field("number_of_mountain_fold_lines", &Piece::number_of_mountain_fold_lines)
    .field("number_of_valley_fold_lines", &Piece::number_of_valley_fold_lines)
    .done();

  typedef PMP::Cut_pattern_result Pattern;
  Result_class<Pattern>(m, "Cut_pattern_result", "What write_cut_pattern() wrote.")
    .property("status", status_of<Pattern>(cut_pattern_status_names))
    .field("message", &Pattern::message)
    .field("number_of_pieces", &Pattern::number_of_pieces)
    .field("number_of_sheets", &Pattern::number_of_sheets)
    .field("sheet_width", &Pattern::sheet_width)
    .field("sheet_height", &Pattern::sheet_height)
    .field("number_of_pages", &Pattern::number_of_pages)
    .field("unit", &Pattern::unit)
    .field("number_of_seam_marks", &Pattern::number_of_seam_marks)
    .field("number_of_tabs", &Pattern::number_of_tabs)
    .field("number_of_mountain_fold_lines", &Pattern::number_of_mountain_fold_lines)
    .field("number_of_valley_fold_lines", &Pattern::number_of_valley_fold_lines)
    .field("longest_mate_mismatch", &Pattern::longest_mate_mismatch)
    .field("smallest_text_height", &Pattern::smallest_text_height)
    .field("number_of_leaders", &Pattern::number_of_leaders)
    .field("number_of_crowded_marks", &Pattern::number_of_crowded_marks)
    .field("material_utilisation", &Pattern::material_utilisation)
    .field("full_sheet_utilisation", &Pattern::full_sheet_utilisation)
    .field("sheets_lower_bound", &Pattern::sheets_lower_bound)
    .field("pieces", &Pattern::pieces)
    .done();

  Result_class<Patches>(m, "Patches",
                        "The pieces of a mesh: face_patch (m,) patch id per face; seam_edges (k, 2) vertex index "
                        "pairs (i < j, sorted); fold_edges (j, 2) and fold_angles (j,) in degrees (> 0 mountain, "
                        "< 0 valley); uv (m, 3, 2) the flat position of vertex F[f, c] in the piece of face f, or "
                        "None before unfolding; report, the Developable_patches_result.")
    .field("face_patch", &Patches::face_patch)
    .field("seam_edges", &Patches::seam_edges)
    .field("fold_edges", &Patches::fold_edges)
    .field("fold_angles", &Patches::fold_angles)
    .field("uv", &Patches::uv)
    .field("report", &Patches::report)
    .done();
}

} // namespace developable_python
