// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The pieces on NumPy arrays: segmentation into developable patches, their flat layouts, the
// refinement and the merging.

#include "binding_results.h"

#include <CGAL/Polygon_mesh_processing/merge_developable_patches.h>
#include <CGAL/Polygon_mesh_processing/refine_developable_patches.h>
#include <CGAL/Polygon_mesh_processing/segment_developable_patches.h>
#include <CGAL/Polygon_mesh_processing/unfold_developable_patches.h>


namespace developable_python {

namespace {

const auto add_sharp_edge_angle = [](const auto& np, double v) { return np.sharp_edge_angle(v); };
const auto add_maximum_deviation = [](const auto& np, double v) { return np.maximum_deviation(v); };
const auto add_target = [](const auto& np, double v) { return np.target_number_of_patches(v); };

// The mesh of (V, F) with the maps the functions read and write.
struct Piece_mesh
{
  Real_array V;
  Index_array F;
  Mesh_arrays arrays;
  Index_array user_seam_rows;
  Mesh mesh;
  Mesh::Property_map<Face, int> patch;
  Mesh::Property_map<Edge, bool> seam, user_seam;
  Mesh::Property_map<Edge, double> fold;
  Mesh::Property_map<Vertex, Point_3> reference; // for the refinement and the merging
  Mesh::Property_map<Vertex, bool> fixed;

  Piece_mesh(py::handle V_object, py::handle F_object, py::handle seam_edges)
    : V(real_array(V_object, "V", 3)), F(index_array(F_object, "F", 3)), arrays(mesh_arrays(V, F)),
      user_seam_rows(seam_edges.is_none() ? Index_array(std::vector<py::ssize_t>{ 0, 2 })
                                          : index_array(seam_edges, "seam_edges", 2))
  {
  }
  // Makes the mesh (with the GIL released).
  void build()
  {
    make_mesh(arrays, mesh);
    patch = mesh.add_property_map<Face, int>("f:developable_python_patch", 0).first;
    seam = mesh.add_property_map<Edge, bool>("e:developable_python_seam", false).first;
    user_seam = mesh.add_property_map<Edge, bool>("e:developable_python_user_seam", false).first;
    fold = mesh.add_property_map<Edge, double>("e:developable_python_fold", 0.).first;
    for(const Edge e : edges_of(mesh, user_seam_rows, "seam_edges"))
      user_seam[e] = true;
  }
  void add_reference_and_fixed_vertices(const Real_array& reference_points, const std::vector<char>& is_fixed)
  {
    reference = mesh.add_property_map<Vertex, Point_3>("v:developable_python_reference").first;
    copy_points(reference_points, mesh, reference);
    fixed = mesh.add_property_map<Vertex, bool>("v:developable_python_fixed", false).first;
    for(const Vertex v : mesh.vertices())
      fixed[v] = is_fixed[v.idx()] != 0;
  }
  void set_patches(const Index_array& face_patch)
  {
    for(const Face f : mesh.faces())
      patch[f] = int(face_patch.data()[f.idx()]);
  }
  // The seams of a layout: the edges between two patches and the user seams, not the border.
  void seams_from_patches()
  {
    for(const Edge e : mesh.edges())
    {
      const Halfedge h = mesh.halfedge(e);
      seam[e] = !mesh.is_border(e) && (user_seam[e] || patch[mesh.face(h)] != patch[mesh.face(mesh.opposite(h))]);
    }
  }
  // The Python view of the pieces (with the GIL held).
  Patches patches(const PMP::Developable_patches_result& report) const
  {
    Patches out;
    out.face_patch = Index_array(std::vector<py::ssize_t>{ py::ssize_t(mesh.number_of_faces()) });
    for(const Face f : mesh.faces())
      out.face_patch.mutable_data()[f.idx()] = patch[f];
    std::vector<Edge> seams, folds;
    for(const Edge e : mesh.edges())
    {
      if(seam[e])
        seams.push_back(e);
      if(fold[e] != 0)
        folds.push_back(e);
    }
    out.seam_edges = edge_array(mesh, seams);
    out.fold_edges = edge_array(mesh, folds);
    out.fold_angles = Real_array(std::vector<py::ssize_t>{ py::ssize_t(folds.size()) });
    // In the order of the sorted rows of fold_edges.
    for(py::ssize_t r = 0; r < out.fold_edges.shape(0); ++r)
    {
      const Vertex a(Mesh::size_type(out.fold_edges.data()[2 * r])), b(Mesh::size_type(out.fold_edges.data()[2 * r + 1]));
      out.fold_angles.mutable_data()[r] = fold[mesh.edge(mesh.halfedge(a, b))];
    }
    out.report = report;
    return out;
  }
};

Patches segment(Array_like V, Array_like F, Optional_array_like seam_edges, double maximum_edge_strain,
                std::optional<double> sharp_edge_angle, bool allow_folds, double fold_angle)
{
  Piece_mesh in(V, F, seam_edges);
  PMP::Developable_patches_result result;
  {
    py::gil_scoped_release release;
    in.build();
    const auto np = CGAL::parameters::maximum_edge_strain(maximum_edge_strain)
                      .edge_is_constrained_map(in.user_seam)
                      .allow_folds(allow_folds)
                      .fold_angle(fold_angle)
                      .edge_fold_angle_map(in.fold);
    result = with_optional(np, sharp_edge_angle, add_sharp_edge_angle, [&](const auto& with) {
      return PMP::segment_developable_patches(in.mesh, in.patch, in.seam, with);
    });
  }
  refuse_unless(result, patches_status_names);
  return in.patches(result);
}

Patches unfold(Array_like V, Array_like F, Array_like face_patch, Optional_array_like seam_edges, double maximum_edge_strain,
               double fold_angle)
{
  Piece_mesh in(V, F, seam_edges);
  const Index_array patches = patch_array(face_patch, in.arrays.number_of_faces);
  Real_array uv(std::vector<py::ssize_t>{ py::ssize_t(in.arrays.number_of_faces), 3, 2 });
  double* uv_out = uv.mutable_data();
  PMP::Developable_patches_result result;
  {
    py::gil_scoped_release release;
    in.build();
    in.set_patches(patches);
    in.seams_from_patches();
    auto uv_map = in.mesh.add_property_map<Halfedge, Kernel::Point_2>("h:developable_python_uv").first;
    result = PMP::unfold_developable_patches(in.mesh, in.patch, uv_map,
                                             CGAL::parameters::maximum_edge_strain(maximum_edge_strain)
                                               .edge_is_constrained_map(in.user_seam)
                                               .fold_angle(fold_angle)
                                               .edge_fold_angle_map(in.fold));
    if(result)
    {
      const std::vector<Halfedge> corners = corner_halfedges(in.mesh, in.arrays);
      for(std::size_t c = 0; c < corners.size(); ++c)
      {
        uv_out[2 * c] = uv_map[corners[c]].x();
        uv_out[2 * c + 1] = uv_map[corners[c]].y();
      }
    }
  }
  refuse_unless(result, patches_status_names);
  Patches out = in.patches(result);
  out.uv = uv;
  return out;
}

// The positions the deviation bound is measured from: `reference_points`, or V.
Real_array reference_rows(py::handle reference_points, const Piece_mesh& in)
{
  return reference_points.is_none() ? in.V : real_array(reference_points, "reference_points", 3, in.V.shape(0));
}

// What the refinement and the merging read beside the mesh (with the GIL held), and set on it.
struct Refinement_arrays
{
  Index_array patches;
  Real_array reference;
  std::vector<char> fixed;

  Refinement_arrays(py::handle face_patch, py::handle reference_points, py::handle vertex_is_constrained,
                    const Piece_mesh& in)
    : patches(patch_array(face_patch, in.arrays.number_of_faces)), reference(reference_rows(reference_points, in)),
      fixed(vertex_mask(vertex_is_constrained, "vertex_is_constrained", in.arrays.number_of_vertices))
  {
  }
  void set_up(Piece_mesh& in) const
  {
    in.set_patches(patches);
    in.add_reference_and_fixed_vertices(reference, fixed);
  }
};

py::tuple refine(Array_like V, Array_like F, Array_like face_patch, Optional_array_like reference_points,
                 double maximum_angle_defect, std::optional<double> maximum_deviation, long long number_of_iterations,
                 Optional_array_like vertex_is_constrained, Optional_array_like seam_edges, std::optional<double> sharp_edge_angle)
{
  Piece_mesh in(V, F, seam_edges);
  const Refinement_arrays given(face_patch, reference_points, vertex_is_constrained, in);
  PMP::Developable_refinement_result result;
  {
    py::gil_scoped_release release;
    in.build();
    given.set_up(in);
    const auto np = CGAL::parameters::maximum_angle_defect(maximum_angle_defect)
                      .reference_point_map(in.reference)
                      .number_of_iterations(number_of_iterations)
                      .vertex_is_constrained_map(in.fixed)
                      .edge_is_constrained_map(in.user_seam);
    result = with_optional(np, sharp_edge_angle, add_sharp_edge_angle, [&](const auto& with_angle) {
      return with_optional(with_angle, maximum_deviation, add_maximum_deviation, [&](const auto& with) {
        return PMP::refine_developable_patches(in.mesh, in.patch, with);
      });
    });
  }
  refuse_unless(result, patches_status_names);
  return py::make_tuple(points_array(in.mesh), result);
}

py::tuple merge(Array_like V, Array_like F, Array_like face_patch, Optional_array_like reference_points,
                double maximum_edge_strain, double maximum_angle_defect, std::optional<double> maximum_deviation,
                long long number_of_iterations, Optional_array_like vertex_is_constrained, Optional_array_like seam_edges,
                std::optional<double> sharp_edge_angle, bool allow_folds, double fold_angle,
                std::optional<long long> target_number_of_patches)
{
  Piece_mesh in(V, F, seam_edges);
  const Refinement_arrays given(face_patch, reference_points, vertex_is_constrained, in);
  std::optional<double> target;
  if(target_number_of_patches)
    target = double(*target_number_of_patches);
  PMP::Developable_merging_result result;
  {
    py::gil_scoped_release release;
    in.build();
    given.set_up(in);
    const auto np = CGAL::parameters::maximum_edge_strain(maximum_edge_strain)
                      .maximum_angle_defect(maximum_angle_defect)
                      .reference_point_map(in.reference)
                      .number_of_iterations(number_of_iterations)
                      .vertex_is_constrained_map(in.fixed)
                      .edge_is_constrained_map(in.user_seam)
                      .allow_folds(allow_folds)
                      .fold_angle(fold_angle)
                      .edge_fold_angle_map(in.fold);
    result = with_optional(np, sharp_edge_angle, add_sharp_edge_angle, [&](const auto& with_angle) {
      return with_optional(with_angle, maximum_deviation, add_maximum_deviation, [&](const auto& with_bound) {
        return with_optional(with_bound, target, add_target, [&](const auto& with) {
          return PMP::merge_developable_patches(in.mesh, in.patch, in.seam, with);
        });
      });
    });
  }
  refuse_unless(result, patches_status_names);
  return py::make_tuple(points_array(in.mesh), in.patches(result.patches), result);
}

} // namespace

void register_pieces(py::module_& m)
{
  using namespace pybind11::literals;
  m.def("segment_developable_patches", &segment, "V"_a, "F"_a, py::kw_only(), "seam_edges"_a = py::none(),
        "maximum_edge_strain"_a = 0.005, "sharp_edge_angle"_a = py::none(), "allow_folds"_a = true,
        "fold_angle"_a = 30.,
        R"(Cuts (V, F) into patches that each unfold within maximum_edge_strain
(CGAL::Polygon_mesh_processing::segment_developable_patches()); returns a Patches (uv None).
seam_edges: (k, 2) vertex index pairs that must be seams (user seams); sharp_edge_angle (degrees,
if given): the edges sharper than it are seams too; allow_folds, fold_angle: creases are kept
inside a patch as folds.)");
  m.def("unfold_developable_patches", &unfold, "V"_a, "F"_a, "face_patch"_a, py::kw_only(),
        "seam_edges"_a = py::none(), "maximum_edge_strain"_a = 0.005, "fold_angle"_a = 30.,
        R"(Lays every patch of face_patch ((m,) ids in [0, m)) flat
(CGAL::Polygon_mesh_processing::unfold_developable_patches()); returns a Patches with uv, (m, 3, 2):
uv[f, c] is the flat position of vertex F[f, c] in its piece. seam_edges: cuts inside the patches
(as the seam that opens a cylinder).)");
  m.def("refine_developable_patches", &refine, "V"_a, "F"_a, "face_patch"_a, py::kw_only(),
        "reference_points"_a = py::none(), "maximum_angle_defect"_a = 5e-4, "maximum_deviation"_a = py::none(),
        "number_of_iterations"_a = 50, "vertex_is_constrained"_a = py::none(), "seam_edges"_a = py::none(),
        "sharp_edge_angle"_a = py::none(),
        R"(Moves the vertices so that every patch becomes exactly developable, within maximum_deviation
(default: 1 % of the reference's bounding-box diagonal) of reference_points (default: V)
(CGAL::Polygon_mesh_processing::refine_developable_patches()); returns (new V, result).)");
  m.def("merge_developable_patches", &merge, "V"_a, "F"_a, "face_patch"_a, py::kw_only(),
        "reference_points"_a = py::none(), "maximum_edge_strain"_a = 0.005, "maximum_angle_defect"_a = 5e-4,
        "maximum_deviation"_a = py::none(), "number_of_iterations"_a = 50, "vertex_is_constrained"_a = py::none(),
        "seam_edges"_a = py::none(), "sharp_edge_angle"_a = py::none(), "allow_folds"_a = true,
        "fold_angle"_a = 30., "target_number_of_patches"_a = py::none(),
        R"(Merges neighbouring patches while the merged piece can be made exactly developable within the
bounds, refining as refine_developable_patches() does
(CGAL::Polygon_mesh_processing::merge_developable_patches()); target_number_of_patches (if given)
stops at that many pieces, and without maximum_deviation lets the bound widen to reach it.
Returns (new V, Patches (uv None), Developable_merging_result).)");
}

} // namespace developable_python
