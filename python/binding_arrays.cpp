// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// NumPy arrays to and from the CGAL::Surface_mesh the package's functions run on.

#include "binding_arrays.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <utility>

#include <CGAL/boost/graph/iterator.h>

namespace developable_python {

namespace {

std::string shape_text(const py::array& a)
{
  std::string text = "(";
  for(py::ssize_t i = 0; i < a.ndim(); ++i)
    text += (i ? ", " : "") + std::to_string(a.shape(i));
  return text + (a.ndim() == 1 ? ",)" : ")");
}

void check_shape(const py::array& a, const char* name, py::ssize_t rows, py::ssize_t columns, py::ssize_t depth,
                 const char* expected)
{
  const py::ssize_t ndim = depth > 0 ? 3 : 2;
  bool ok = a.ndim() == ndim && a.shape(1) == columns && (rows < 0 || a.shape(0) == rows);
  if(ok && depth > 0)
    ok = a.shape(2) == depth;
  if(!ok)
    refuse("INVALID_ARRAY", std::string(name) + " must be an array of shape " + expected + ", got shape " + shape_text(a));
}

// `rows_symbol` stands for a number of rows that is free (n vertices, m faces, k edges).
std::string expected_shape(py::ssize_t rows, py::ssize_t columns, py::ssize_t depth, const char* rows_symbol)
{
  std::string text = "(" + (rows < 0 ? std::string(rows_symbol) : std::to_string(rows)) +
                     ", " + std::to_string(columns);
  if(depth > 0)
    text += ", " + std::to_string(depth);
  return text + ")";
}

// The object as an array without converting its values (so that its kind can be checked).
py::array as_array(py::handle object, const char* name)
{
  if(object.is_none())
    refuse("INVALID_ARRAY", std::string(name) + " must be an array, got None");
  try
  {
    return py::array::ensure(object);
  }
  catch(const py::error_already_set&)
  {
  }
  refuse("INVALID_ARRAY", std::string(name) + " cannot be read as an array");
}

} // namespace

Real_array real_array(py::handle object, const char* name, py::ssize_t columns, py::ssize_t rows, py::ssize_t depth)
{
  py::array a = as_array(object, name);
  if(!a)
    refuse("INVALID_ARRAY", std::string(name) + " cannot be read as an array");
  const char kind = a.dtype().kind();
  if(kind != 'f' && kind != 'i' && kind != 'u')
    refuse("INVALID_ARRAY", std::string(name) + " must hold real numbers, got an array of dtype " +
                              std::string(py::str(a.dtype())));
  check_shape(a, name, rows, columns, depth, expected_shape(rows, columns, depth, "n").c_str());
  return Real_array::ensure(a);
}

Index_array index_array(py::handle object, const char* name, py::ssize_t columns, py::ssize_t rows)
{
  py::array a = as_array(object, name);
  const char kind = a.dtype().kind();
  // An empty list reads as float64: accepted as no row.
  const bool empty = a.size() == 0;
  if(kind != 'i' && kind != 'u' && !empty)
    refuse("INVALID_ARRAY", std::string(name) + " must hold integers, got an array of dtype " +
                              std::string(py::str(a.dtype())));
  if(empty && a.ndim() == 1 && columns > 0)
    return Index_array(std::vector<py::ssize_t>{ 0, columns });
  if(columns > 0)
    check_shape(a, name, rows, columns, 0, expected_shape(rows, columns, 0, columns == 3 ? "m" : "k").c_str());
  else if(a.ndim() != 1 || (rows >= 0 && a.shape(0) != rows))
    refuse("INVALID_ARRAY", std::string(name) + " must be an array of shape (" +
                              (rows < 0 ? std::string("k") : std::to_string(rows)) + ",), got shape " + shape_text(a));
  // uint64 values beyond int64 would wrap to negative ones: refused here, with their value.
  if(kind == 'u' && a.itemsize() == 8 && !empty)
  {
    const py::object largest = a.attr("max")();
    if(largest.cast<std::uint64_t>() > std::uint64_t(INT64_MAX))
      refuse("INVALID_ARRAY", std::string(name) + " holds the index " + std::string(py::str(largest)) +
                                ", beyond any vertex");
  }
  return Index_array::ensure(a);
}

Mesh_arrays mesh_arrays(const Real_array& V, const Index_array& F)
{
  Mesh_arrays arrays;
  arrays.points = V.data();
  arrays.number_of_vertices = std::size_t(V.shape(0));
  arrays.faces = F.data();
  arrays.number_of_faces = std::size_t(F.shape(0));
  return arrays;
}

void make_mesh(const Mesh_arrays& arrays, Mesh& mesh)
{
  const std::size_t n = arrays.number_of_vertices;
  mesh.clear();
  mesh.reserve(Mesh::size_type(n), Mesh::size_type(3 * arrays.number_of_faces / 2 + 3),
               Mesh::size_type(arrays.number_of_faces));
  for(std::size_t i = 0; i < n; ++i)
    mesh.add_vertex(Point_3(arrays.points[3 * i], arrays.points[3 * i + 1], arrays.points[3 * i + 2]));
  for(std::size_t f = 0; f < arrays.number_of_faces; ++f)
  {
    const std::int64_t* corner = arrays.faces + 3 * f;
    for(int c = 0; c < 3; ++c)
      if(corner[c] < 0 || std::uint64_t(corner[c]) >= n)
        refuse("INVALID_ARRAY", "F[" + std::to_string(f) + "] = (" + std::to_string(corner[0]) + ", " +
                                  std::to_string(corner[1]) + ", " + std::to_string(corner[2]) +
                                  ") has an index out of [0, " + std::to_string(n) + ")");
    if(corner[0] == corner[1] || corner[1] == corner[2] || corner[0] == corner[2])
      refuse("INVALID_MESH", "F[" + std::to_string(f) + "] = (" + std::to_string(corner[0]) + ", " +
                               std::to_string(corner[1]) + ", " + std::to_string(corner[2]) +
                               ") has twice the same vertex");
    if(mesh.add_face(Vertex(Mesh::size_type(corner[0])), Vertex(Mesh::size_type(corner[1])),
                     Vertex(Mesh::size_type(corner[2]))) == Mesh::null_face())
      refuse("INVALID_MESH", "F[" + std::to_string(f) + "] = (" + std::to_string(corner[0]) + ", " +
                               std::to_string(corner[1]) + ", " + std::to_string(corner[2]) +
                               ") does not fit the faces before it into an oriented 2-manifold mesh (an edge "
                               "with three faces, two faces that traverse an edge the same way, or a "
                               "non-manifold vertex)");
  }
}

std::vector<Edge> edges_of(const Mesh& mesh, const Index_array& rows, const char* name)
{
  std::vector<Edge> edges;
  const std::int64_t* pair = rows.data();
  const std::size_t n = mesh.number_of_vertices();
  for(py::ssize_t r = 0; r < rows.shape(0); ++r, pair += 2)
  {
    // Named only when refused (not a string per edge).
    const auto row = [&] {
      return std::string(name) + "[" + std::to_string(r) + "] = (" + std::to_string(pair[0]) + ", " +
             std::to_string(pair[1]) + ")";
    };
    if(pair[0] < 0 || pair[1] < 0 || std::uint64_t(pair[0]) >= n || std::uint64_t(pair[1]) >= n)
      refuse("INVALID_ARRAY", row() + " has an index out of [0, " + std::to_string(n) + ")");
    const Halfedge h = mesh.halfedge(Vertex(Mesh::size_type(pair[0])), Vertex(Mesh::size_type(pair[1])));
    if(h == Mesh::null_halfedge())
      refuse("INVALID_ARRAY", row() + " is not an edge of F");
    edges.push_back(mesh.edge(h));
  }
  return edges;
}

Index_array edge_array(const Mesh& mesh, const std::vector<Edge>& edges)
{
  std::vector<std::array<std::int64_t, 2> > rows;
  rows.reserve(edges.size());
  for(const Edge e : edges)
  {
    std::int64_t i = std::int64_t(mesh.source(mesh.halfedge(e)).idx());
    std::int64_t j = std::int64_t(mesh.target(mesh.halfedge(e)).idx());
    rows.push_back({ { (std::min)(i, j), (std::max)(i, j) } });
  }
  std::sort(rows.begin(), rows.end());
  Index_array out(std::vector<py::ssize_t>{ py::ssize_t(rows.size()), 2 });
  std::int64_t* data = out.mutable_data();
  for(std::size_t r = 0; r < rows.size(); ++r)
  {
    data[2 * r] = rows[r][0];
    data[2 * r + 1] = rows[r][1];
  }
  return out;
}

std::vector<char> vertex_mask(py::handle object, const char* name, std::size_t number_of_vertices)
{
  std::vector<char> mask(number_of_vertices, 0);
  if(object.is_none())
    return mask;
  py::array a = as_array(object, name);
  if(a.dtype().kind() == 'b')
  {
    if(a.ndim() != 1 || std::size_t(a.shape(0)) != number_of_vertices)
      refuse("INVALID_ARRAY", std::string(name) + " as a boolean mask must have shape (" +
                                std::to_string(number_of_vertices) + ",), got shape " + shape_text(a));
    const py::array_t<bool, py::array::c_style | py::array::forcecast> b = py::array_t<bool, py::array::c_style | py::array::forcecast>::ensure(a);
    for(std::size_t i = 0; i < number_of_vertices; ++i)
      mask[i] = b.data()[i] ? 1 : 0;
    return mask;
  }
  const Index_array indices = index_array(a, name, 0);
  for(py::ssize_t r = 0; r < indices.shape(0); ++r)
  {
    const std::int64_t i = indices.data()[r];
    if(i < 0 || std::uint64_t(i) >= number_of_vertices)
      refuse("INVALID_ARRAY", std::string(name) + "[" + std::to_string(r) + "] = " + std::to_string(i) +
                                " is out of [0, " + std::to_string(number_of_vertices) + ")");
    mask[std::size_t(i)] = 1;
  }
  return mask;
}

Index_array patch_array(py::handle object, std::size_t number_of_faces)
{
  const Index_array patches = index_array(object, "face_patch", 0, py::ssize_t(number_of_faces));
  for(std::size_t f = 0; f < number_of_faces; ++f)
    if(patches.data()[f] < 0 || std::uint64_t(patches.data()[f]) >= number_of_faces)
      refuse("INVALID_PARAMETER", "face_patch[" + std::to_string(f) + "] = " + std::to_string(patches.data()[f]) +
                                    " is not a patch id in [0, " + std::to_string(number_of_faces) + ")");
  return patches;
}

Real_array points_array(const Mesh& mesh)
{
  Real_array out(std::vector<py::ssize_t>{ py::ssize_t(mesh.number_of_vertices()), 3 });
  double* data = out.mutable_data();
  for(const Vertex v : mesh.vertices())
    for(int k = 0; k < 3; ++k)
      data[3 * std::size_t(v.idx()) + k] = mesh.point(v)[k];
  return out;
}

void copy_points(const Real_array& rows, Mesh& mesh, Mesh::Property_map<Vertex, Point_3>& map)
{
  const double* p = rows.data();
  for(const Vertex v : mesh.vertices())
  {
    const std::size_t i = std::size_t(v.idx());
    map[v] = Point_3(p[3 * i], p[3 * i + 1], p[3 * i + 2]);
  }
}

std::vector<Halfedge> corner_halfedges(const Mesh& mesh, const Mesh_arrays& arrays)
{
  // Face f is F[f] (make_mesh() adds the faces in order); corner c the halfedge ending at F[f][c].
  std::vector<Halfedge> corners(3 * arrays.number_of_faces);
  for(const Face f : mesh.faces())
  {
    const std::size_t j = std::size_t(f.idx());
    for(const Halfedge h : CGAL::halfedges_around_face(mesh.halfedge(f), mesh))
      for(int c = 0; c < 3; ++c)
        if(std::int64_t(mesh.target(h).idx()) == arrays.faces[3 * j + c])
          corners[3 * j + c] = h;
  }
  return corners;
}

Thread_limit::Thread_limit(long long threads)
{
  if(threads < 0)
    refuse("INVALID_PARAMETER", "number_of_threads must be >= 0 (0: all cores), got " + std::to_string(threads));
#ifdef CGAL_LINKED_WITH_TBB
  if(threads > 0)
    m_control.reset(new tbb::global_control(tbb::global_control::max_allowed_parallelism, std::size_t(threads)));
#endif
}

} // namespace developable_python
