// What the benchmark programs share: reading a mesh, timing a run, and measuring its result
// (angle-defect statistics, Hausdorff distance to the input, peak memory).
#ifndef DEVELOPABLE_APPROXIMATION_BENCHMARK_SUPPORT_H
#define DEVELOPABLE_APPROXIMATION_BENCHMARK_SUPPORT_H

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Polygon_mesh_processing/developable_approximation.h>
#include <CGAL/Polygon_mesh_processing/internal/Developable_approximation/angle_defects.h>
#include <CGAL/Polygon_mesh_processing/bbox.h>
#include <CGAL/Polygon_mesh_processing/distance.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <sys/resource.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

namespace benchmark_support {

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
namespace PMP = CGAL::Polygon_mesh_processing;
namespace impl = PMP::internal::Developable_approximation;

// The meshes to measure: the command line's, else the shared test meshes when they are there,
// else CGAL's fandisk from the demo data.
inline std::vector<std::string> input_meshes(int argc, char* argv[], const std::vector<std::string>& shared_names)
{
  std::vector<std::string> files(argv + 1, argv + argc);
  if(!files.empty())
    return files;
  for(const char* dir : { "../shared/data/meshes", "../../shared/data/meshes", "/work/shared/data/meshes" })
    if(std::filesystem::exists(dir))
    {
      for(const std::string& name : shared_names)
        files.push_back(std::string(dir) + "/" + name);
      return files;
    }
  files.push_back(DEVELOPABLE_DEFAULT_MESH);
  return files;
}

inline bool read(const std::string& file, Mesh& mesh)
{
  if(!CGAL::IO::read_polygon_mesh(file, mesh) || is_empty(mesh))
  {
    std::fprintf(stderr, "cannot read %s\n", file.c_str());
    return false;
  }
  return true;
}

struct Run
{
  PMP::Developable_approximation_result result;
  double total_seconds = 0;
  double local_seconds = 0;  // summed over iterations
  double global_seconds = 0; // summed over iterations
  double mean_neighborhood = 0;
  double setup_seconds() const { return total_seconds - local_seconds - global_seconds; }
  double per_iteration() const
  {
    return result.number_of_iterations ? (local_seconds + global_seconds) / double(result.number_of_iterations) : 0;
  }
};

template <typename ConcurrencyTag>
Run run(Mesh& mesh, const impl::Settings& settings)
{
  Run r;
  auto visitor = [&r](const PMP::Developable_approximation_iteration& it) {
    r.local_seconds += it.local_step_seconds;
    r.global_seconds += it.global_step_seconds;
    r.mean_neighborhood += it.mean_neighborhood_size;
    return true;
  };
  const auto start = std::chrono::steady_clock::now();
  r.result = impl::developable_approximation_with_settings<ConcurrencyTag>(
    mesh, settings, CGAL::parameters::visitor(visitor));
  r.total_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if(r.result.number_of_iterations)
    r.mean_neighborhood /= double(r.result.number_of_iterations);
  return r;
}

inline impl::Angle_defect_statistics defects(const Mesh& mesh)
{
  return impl::Angle_defect_statistics::of(impl::interior_angle_defects(mesh));
}

inline double bbox_diagonal(const Mesh& mesh)
{
  const CGAL::Bbox_3 b = PMP::bbox(mesh);
  return std::sqrt(CGAL::square(b.xmax() - b.xmin()) + CGAL::square(b.ymax() - b.ymin()) +
                   CGAL::square(b.zmax() - b.zmin()));
}

// Symmetric Hausdorff distance between input and output, in percent of the input's bounding box
// diagonal, to within 0.01 % of it.
inline double hausdorff_percent(const Mesh& input, const Mesh& output)
{
  const double diagonal = bbox_diagonal(input);
  const double d = PMP::bounded_error_symmetric_Hausdorff_distance<CGAL::Sequential_tag>(
    input, output, 1e-4 * diagonal);
  return 100. * d / diagonal;
}

inline double peak_rss_mb()
{
  rusage usage;
  getrusage(RUSAGE_SELF, &usage);
  return double(usage.ru_maxrss) / 1024.;
}

} // namespace benchmark_support

#endif
