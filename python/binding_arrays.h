// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The Python module's side of the arrays: NumPy arrays checked and converted to a
// CGAL::Surface_mesh (V: n x 3 reals, F: m x 3 integers, edges: k x 2 vertex indices), and the
// results turned back into new arrays. A refused array raises developable.Error (a ValueError)
// through `Refusal`; the caller's arrays are only read.

#ifndef DEVELOPABLE_PYTHON_BINDING_ARRAYS_H
#define DEVELOPABLE_PYTHON_BINDING_ARRAYS_H

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h> // std::optional, std::vector (in every file: the casters must agree)

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/global_control.h>
#endif

namespace developable_python {

namespace py = pybind11;

typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
typedef Kernel::Point_3 Point_3;
typedef CGAL::Surface_mesh<Point_3> Mesh;
typedef Mesh::Vertex_index Vertex;
typedef Mesh::Face_index Face;
typedef Mesh::Edge_index Edge;
typedef Mesh::Halfedge_index Halfedge;

// An argument taken as any object (the functions below check and convert it), shown in the
// signatures of help() under the type name of `Name::name`.
template <typename Name>
class Any_object : public py::object
{
public:
  PYBIND11_OBJECT_DEFAULT(Any_object, py::object, [](PyObject*) { return 1; })
};
struct Array_like_name
{
  static constexpr auto name = py::detail::const_name("numpy.typing.ArrayLike");
};
struct Optional_array_like_name
{
  static constexpr auto name = py::detail::const_name("Optional[numpy.typing.ArrayLike]");
};
struct Path_like_name // a str, bytes or an os.PathLike, read with os.fsdecode()
{
  static constexpr auto name = py::detail::const_name("os.PathLike");
};
struct Optional_callback_name // the progress callback: a callable or None
{
  static constexpr auto name =
    py::detail::const_name("Optional[Callable[[Developable_approximation_iteration], Optional[bool]]]");
};
typedef Any_object<Array_like_name> Array_like;
typedef Any_object<Optional_array_like_name> Optional_array_like;
typedef Any_object<Path_like_name> Path_like;
typedef Any_object<Optional_callback_name> Optional_callback;

typedef py::array_t<double, py::array::c_style | py::array::forcecast> Real_array;
typedef py::array_t<std::int64_t, py::array::c_style | py::array::forcecast> Index_array;

// Raised as developable.Error(message) with `status` set (see developable_module.cpp).
struct Refusal
{
  std::string status, message;
};

[[noreturn]] inline void refuse(const std::string& status, const std::string& message) { throw Refusal{ status, message }; }

// A library result that did not succeed becomes a Refusal with its status's name.
template <typename Result>
void refuse_unless(const Result& result, const char* const* status_names)
{
  if(!result)
    refuse(status_names[int(result.status)], result.message);
}

// `object` as a C-contiguous float64 array of shape (rows, columns) (rows free if < 0), copied
// if it is of another real or integer type or layout. Booleans, complex numbers and other objects
// are refused, as are other shapes.
Real_array real_array(py::handle object, const char* name, py::ssize_t columns, py::ssize_t rows = -1,
                      py::ssize_t depth = 0);
// The same for integers (any width, signed or not), as int64; reals and booleans are refused.
Index_array index_array(py::handle object, const char* name, py::ssize_t columns, py::ssize_t rows = -1);

// A mesh made of V's rows (vertex i is V[i]) and F's rows (face j is F[j], its corners in order);
// refuses a face with an index out of [0, n) or twice the same index, and faces that do not
// make an oriented 2-manifold (as CGAL::Surface_mesh::add_face() finds them). The GIL may be
// released: it touches no Python object.
struct Mesh_arrays
{
  const double* points = nullptr;
  std::size_t number_of_vertices = 0;
  const std::int64_t* faces = nullptr;
  std::size_t number_of_faces = 0;
};
Mesh_arrays mesh_arrays(const Real_array& V, const Index_array& F);
void make_mesh(const Mesh_arrays& arrays, Mesh& mesh);

// The edges of `rows` (k x 2 vertex indices) in `mesh`; refuses a pair that is not an edge.
std::vector<Edge> edges_of(const Mesh& mesh, const Index_array& rows, const char* name);
// The edges, as a sorted k x 2 array of (i, j) with i < j.
Index_array edge_array(const Mesh& mesh, const std::vector<Edge>& edges);
// A vertex mask from None, a boolean mask of n values or an array of vertex indices.
std::vector<char> vertex_mask(py::handle object, const char* name, std::size_t number_of_vertices);
// A face value per face (length m), as int64, each in [0, m) (patch ids).
Index_array patch_array(py::handle object, std::size_t number_of_faces);

// The points of `mesh` as a new n x 3 array.
Real_array points_array(const Mesh& mesh);
// The points of `rows` (n x 3) into a vertex property of `mesh`.
void copy_points(const Real_array& rows, Mesh& mesh, Mesh::Property_map<Vertex, Point_3>& map);

// The corners of face f in F's order: corner c is the halfedge of f whose target is F[f][c].
std::vector<Halfedge> corner_halfedges(const Mesh& mesh, const Mesh_arrays& arrays);

// At most `threads` threads in the scope of this object (0: no limit).
class Thread_limit
{
public:
  explicit Thread_limit(long long threads);

private:
#ifdef CGAL_LINKED_WITH_TBB
  std::unique_ptr<tbb::global_control> m_control;
#endif
};

} // namespace developable_python

namespace pybind11 {
namespace detail {
template <typename Name>
struct handle_type_name<developable_python::Any_object<Name> >
{
  static constexpr auto name = Name::name;
};
} // namespace detail
} // namespace pybind11

#endif // DEVELOPABLE_PYTHON_BINDING_ARRAYS_H
