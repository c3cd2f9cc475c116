// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The measures on NumPy arrays: angle defects, their statistics, the surface deviation.

#include "binding_results.h"

#include <CGAL/Polygon_mesh_processing/angle_defects.h>
#include <CGAL/Polygon_mesh_processing/surface_deviation.h>

#include <limits>

namespace developable_python {

namespace {

// The measures accept any manifold triangle mesh the arrays make (as the approximation does).
struct Mesh_from_arrays
{
  Real_array V;
  Index_array F;
  Mesh_arrays arrays;
  Mesh_from_arrays(py::handle V_object, py::handle F_object, const char* V_name, const char* F_name)
    : V(real_array(V_object, V_name, 3)), F(index_array(F_object, F_name, 3)), arrays(mesh_arrays(V, F))
  {
  }
};

py::tuple angle_defects(Array_like V_object, Array_like F_object, double threshold)
{
  const Mesh_from_arrays in(V_object, F_object, "V", "F");
  Real_array defects(std::vector<py::ssize_t>{ in.V.shape(0) });
  double* out = defects.mutable_data();
  PMP::Angle_defect_statistics statistics;
  {
    py::gil_scoped_release release;
    Mesh mesh;
    make_mesh(in.arrays, mesh);
    auto map = mesh.add_property_map<Vertex, double>("v:developable_python_defect",
                                                     std::numeric_limits<double>::quiet_NaN()).first;
    statistics = PMP::angle_defects(mesh, map, CGAL::parameters::angle_defect_threshold(threshold));
    for(const Vertex v : mesh.vertices())
      out[v.idx()] = map[v];
  }
  refuse_unless(statistics, angle_defect_status_names);
  return py::make_tuple(defects, statistics);
}

PMP::Angle_defect_statistics angle_defect_statistics(Array_like V_object, Array_like F_object, double threshold)
{
  const Mesh_from_arrays in(V_object, F_object, "V", "F");
  PMP::Angle_defect_statistics statistics;
  {
    py::gil_scoped_release release;
    Mesh mesh;
    make_mesh(in.arrays, mesh);
    statistics = PMP::angle_defect_statistics(mesh, CGAL::parameters::angle_defect_threshold(threshold));
  }
  refuse_unless(statistics, angle_defect_status_names);
  return statistics;
}

PMP::Surface_deviation surface_deviation(Array_like V_reference, Array_like F_reference, Array_like V_object,
                                         Array_like F_object, double bound)
{
  const Mesh_from_arrays reference(V_reference, F_reference, "V_reference", "F_reference");
  const Mesh_from_arrays in(V_object, F_object, "V", "F");
  PMP::Surface_deviation deviation;
  {
    py::gil_scoped_release release;
    Mesh reference_mesh, mesh;
    make_mesh(reference.arrays, reference_mesh);
    make_mesh(in.arrays, mesh);
    deviation = PMP::surface_deviation(reference_mesh, mesh, CGAL::parameters::relative_hausdorff_error_bound(bound));
  }
  refuse_unless(deviation, surface_deviation_status_names);
  return deviation;
}

} // namespace

void register_measures(py::module_& m)
{
  using namespace pybind11::literals;
  m.def("angle_defects", &angle_defects, "V"_a, "F"_a, py::kw_only(), "angle_defect_threshold"_a = 1e-3,
        R"(The signed angle defect 2 pi - (sum of the angles at the vertex), in radians, of every interior
vertex of (V, F) (CGAL::Polygon_mesh_processing::angle_defects()); returns (defects, statistics):
defects is an (n,) float64 array, NaN at the vertices that are not interior (on the border, or
without face); statistics an Angle_defect_statistics (a vertex is developable below
angle_defect_threshold).)");
  m.def("angle_defect_statistics", &angle_defect_statistics, "V"_a, "F"_a, py::kw_only(),
        "angle_defect_threshold"_a = 1e-3,
        "The statistics of the angle defects of (V, F), an Angle_defect_statistics "
        "(CGAL::Polygon_mesh_processing::angle_defect_statistics()).");
  m.def("surface_deviation", &surface_deviation, "V_reference"_a, "F_reference"_a, "V"_a, "F"_a, py::kw_only(),
        "relative_hausdorff_error_bound"_a = 1e-4,
        R"(How far the mesh (V, F) is from the reference (V_reference, F_reference): the symmetric Hausdorff
distance and its two one-sided parts, in mesh units, within error_bound =
relative_hausdorff_error_bound x the reference's bounding-box diagonal
(CGAL::Polygon_mesh_processing::surface_deviation()); a Surface_deviation.)");
}

} // namespace developable_python
