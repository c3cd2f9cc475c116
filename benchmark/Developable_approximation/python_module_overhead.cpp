// The Python module's overhead: developable.developable_approximation() on NumPy arrays against
// the C++ call on a CGAL::Surface_mesh, in one process (the interpreter is embedded), alternating
// the two so that the machine's drift falls on both. The module's call converts V and F, builds
// the mesh, runs the same function and copies the points back; the C++ call's time excludes
// reading the mesh and building it. Prints, per mesh, the median of each over the rounds and the
// overhead (module - C++) / C++, and checks that both give the same points to the last bit.
// Usage: python_module_overhead [--rounds N] [MESH ...]
//   Meshes default to bunny of ../shared/data (when there) and CGAL's elephant; the module is
//   imported from the build folder python/ (DEVELOPABLE_PYTHON_MODULE_DIR) unless PYTHONPATH
//   finds another.
#include "benchmark_support.h"

#include <pybind11/embed.h>
#include <pybind11/numpy.h>

#include <algorithm>
#include <chrono>
#include <cstring>
#include <filesystem>

namespace py = pybind11;
using namespace benchmark_support;

namespace {

double median(std::vector<double> values)
{
  std::sort(values.begin(), values.end());
  return values[values.size() / 2];
}

} // namespace

int main(int argc, char* argv[])
{
  int rounds = 5;
  std::vector<char*> files_argv{ argv[0] };
  for(int i = 1; i < argc; ++i)
  {
    if(std::strcmp(argv[i], "--rounds") == 0 && i + 1 < argc)
      rounds = (std::max)(1, std::atoi(argv[++i]));
    else
      files_argv.push_back(argv[i]);
  }
  std::vector<std::string> files = input_meshes(int(files_argv.size()), files_argv.data(), { "bunny.off" });
  if(files_argv.size() == 1)
    files.push_back(CGAL::data_file_path("meshes/elephant.off"));

  py::scoped_interpreter interpreter;
  py::module_::import("sys").attr("path").attr("append")(DEVELOPABLE_PYTHON_MODULE_DIR);
  const py::module_ developable = py::module_::import("developable");
  const py::module_ numpy = py::module_::import("numpy");

  std::printf("%-16s %8s %8s %12s %12s %10s %s\n", "mesh", "vertices", "rounds", "C++ call s", "module s",
              "overhead", "same points");
  for(const std::string& file : files)
  {
    Mesh input;
    if(!read(file, input))
      continue;
    // The arrays a Python user has: V (n, 3) float64, F (m, 3) int64, in the mesh's order.
    const std::size_t n = input.number_of_vertices(), m = input.number_of_faces();
    py::array_t<double> V(std::vector<py::ssize_t>{ py::ssize_t(n), 3 });
    py::array_t<std::int64_t> F(std::vector<py::ssize_t>{ py::ssize_t(m), 3 });
    for(const Mesh::Vertex_index v : input.vertices())
      for(int k = 0; k < 3; ++k)
        V.mutable_data()[3 * v.idx() + k] = input.point(v)[k];
    std::size_t j = 0;
    for(const Mesh::Face_index f : input.faces())
    {
      int c = 0;
      for(const Mesh::Vertex_index v : CGAL::vertices_around_face(input.halfedge(f), input))
        F.mutable_data()[3 * j + c++] = std::int64_t(v.idx());
      ++j;
    }

    std::vector<double> cpp_seconds, module_seconds;
    bool same = true;
    for(int round = 0; round < rounds; ++round)
    {
      Mesh mesh = input;
      auto start = std::chrono::steady_clock::now();
      const PMP::Developable_approximation_result result = PMP::developable_approximation(mesh);
      cpp_seconds.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());

      start = std::chrono::steady_clock::now();
      const py::tuple answer = developable.attr("developable_approximation")(V, F);
      module_seconds.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());

      const py::array_t<double> points = answer[0].cast<py::array_t<double> >();
      for(const Mesh::Vertex_index v : mesh.vertices())
        for(int k = 0; k < 3; ++k)
          same = same && points.data()[3 * v.idx() + k] == mesh.point(v)[k];
      same = same && bool(result);
    }
    const double cpp = median(cpp_seconds), module = median(module_seconds);
    std::printf("%-16s %8zu %8d %12.4f %12.4f %9.2f%% %s\n", std::filesystem::path(file).stem().string().c_str(), n, rounds, cpp, module,
                100. * (module - cpp) / cpp, same ? "yes" : "NO");
  }
  return 0;
}
