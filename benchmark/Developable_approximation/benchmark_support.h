// What the benchmark programs share: finding and reading meshes, timing a run (per iteration),
// and measuring its result (angle-defect statistics, Hausdorff distance to the input, peak memory).
#ifndef DEVELOPABLE_APPROXIMATION_BENCHMARK_SUPPORT_H
#define DEVELOPABLE_APPROXIMATION_BENCHMARK_SUPPORT_H

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Polygon_mesh_processing/developable_approximation.h>
#include <CGAL/Polygon_mesh_processing/angle_defects.h>
#include <CGAL/Polygon_mesh_processing/bbox.h>
#include <CGAL/Polygon_mesh_processing/surface_deviation.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <sys/resource.h>
#ifdef __GLIBC__
#include <malloc.h>
#endif

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <string>
#include <vector>

namespace benchmark_support {

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
namespace PMP = CGAL::Polygon_mesh_processing;
namespace impl = PMP::internal::Developable_approximation;

// The first of `paths` that exists, or an empty string. Relative paths are from the current
// folder: the benchmarks are run from the repository (shared/ is ../shared) or its build folder.
inline std::string first_existing_path(std::initializer_list<const char*> paths)
{
  for(const char* path : paths)
    if(std::filesystem::exists(path))
      return path;
  return {};
}

// The folder of the shared test meshes (bunny_small.off, bunny.off, ...), or "" if absent.
inline std::string shared_mesh_directory()
{
  return first_existing_path({ "../shared/data/meshes", "../../shared/data/meshes" });
}

// The meshes to measure: the command line's, else the shared test meshes when they are there,
// else CGAL's fandisk from the demo data.
inline std::vector<std::string> input_meshes(int argc, char* argv[], const std::vector<std::string>& shared_names)
{
  std::vector<std::string> files(argv + 1, argv + argc);
  if(!files.empty())
    return files;
  const std::string dir = shared_mesh_directory();
  if(!dir.empty())
  {
    for(const std::string& name : shared_names)
      files.push_back(dir + "/" + name);
    return files;
  }
  files.push_back(CGAL::data_file_path("meshes/fandisk.off"));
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

// Seconds per iteration (and mean neighbourhood size) averaged over some iterations of a run.
struct Iteration_average
{
  std::size_t iterations = 0;
  double neighborhood = 0;
  double normal_fit = 0;
  double local = 0;
  double global = 0;
  double total = 0;
  double mean_neighborhood = 0;
};

struct Run
{
  PMP::Developable_approximation_result result;
  std::vector<PMP::Developable_approximation_iteration> iterations; // as the visitor saw them
  double total_seconds = 0;
  double local_seconds = 0;  // summed over iterations
  double global_seconds = 0; // summed over iterations
  double mean_neighborhood = 0;
  double setup_seconds() const { return total_seconds - local_seconds - global_seconds; }
  double per_iteration() const
  {
    return result.number_of_iterations ? (local_seconds + global_seconds) / double(result.number_of_iterations) : 0;
  }
  // Averages over the first `count` iterations (all of them if the run has fewer).
  Iteration_average average_of_first(std::size_t count) const
  {
    Iteration_average a;
    a.iterations = (std::min)(count, iterations.size());
    for(std::size_t k = 0; k < a.iterations; ++k)
    {
      a.neighborhood += iterations[k].neighborhood_seconds;
      a.normal_fit += iterations[k].normal_fit_seconds;
      a.local += iterations[k].local_step_seconds;
      a.global += iterations[k].global_step_seconds;
      a.mean_neighborhood += iterations[k].mean_neighborhood_size;
    }
    if(a.iterations)
      for(double* x : { &a.neighborhood, &a.normal_fit, &a.local, &a.global, &a.mean_neighborhood })
        *x /= double(a.iterations);
    a.total = a.local + a.global;
    return a;
  }
  Iteration_average average() const { return average_of_first(iterations.size()); }
};

// Runs the public function with every parameter of `settings` given as a named parameter.
template <typename ConcurrencyTag>
Run run(Mesh& mesh, const impl::Settings& settings)
{
  Run r;
  auto visitor = [&r](const PMP::Developable_approximation_iteration& it) {
    r.local_seconds += it.local_step_seconds;
    r.global_seconds += it.global_step_seconds;
    r.mean_neighborhood += it.mean_neighborhood_size;
    r.iterations.push_back(it);
    return true;
  };
  const auto np = CGAL::parameters::developable_approximation_parameters()
                    .number_of_iterations(settings.number_of_iterations)
                    .minimum_cone_angle(settings.minimum_cone_angle)
                    .initial_cone_angle(settings.initial_cone_angle)
                    .cone_angle_decay(settings.cone_angle_decay)
                    .weight_falloff(settings.weight_falloff)
                    .position_weight(settings.position_weight)
                    .fairing_weight(settings.fairing_weight)
                    .convergence_threshold(settings.convergence_threshold)
                    .input_position_weight(settings.input_position_weight)
                    .maximum_deviation(settings.maximum_deviation)
                    .visitor(visitor);
  const auto start = std::chrono::steady_clock::now();
  r.result = settings.relative_radius_given
               ? PMP::developable_approximation<ConcurrencyTag>(
                   mesh, np.neighborhood_radius_in_edge_lengths(settings.neighborhood_radius_in_edge_lengths))
               : PMP::developable_approximation<ConcurrencyTag>(mesh, np.neighborhood_radius(settings.neighborhood_radius));
  r.total_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if(r.result.number_of_iterations)
    r.mean_neighborhood /= double(r.result.number_of_iterations);
  return r;
}

inline PMP::Angle_defect_statistics defects(const Mesh& mesh) { return PMP::angle_defect_statistics(mesh); }

inline double bbox_diagonal(const Mesh& mesh)
{
  const CGAL::Bbox_3 b = PMP::bbox(mesh);
  return std::sqrt(CGAL::square(b.xmax() - b.xmin()) + CGAL::square(b.ymax() - b.ymin()) +
                   CGAL::square(b.zmax() - b.zmin()));
}

// Symmetric Hausdorff distance between input and output, in percent of the input's bounding box
// diagonal, to within 0.01 % of it (surface_deviation()'s default bound); NaN if not measurable.
inline double hausdorff_percent(const Mesh& input, const Mesh& output)
{
  const PMP::Surface_deviation d = PMP::surface_deviation(input, output);
  return d ? d.hausdorff_percent() : std::nan("");
}

inline bool same_points(const Mesh& a, const Mesh& b)
{
  if(num_vertices(a) != num_vertices(b))
    return false;
  for(auto v : vertices(a))
    if(a.point(v) != b.point(v))
      return false;
  return true;
}

// The process's peak resident memory since it started.
inline double peak_rss_mb()
{
  rusage usage;
  getrusage(RUSAGE_SELF, &usage);
  return double(usage.ru_maxrss) / 1024.;
}

// Peak resident memory of one stretch of work: reset() Linux's high-water mark (writing "5" to
// /proc/self/clear_refs), then mb() reads VmHWM. Freed heap memory is handed back first (glibc)
// so that the mark restarts from what is live, not from what earlier runs left in the allocator.
// Where the kernel refuses the reset, mb() is the process's peak (see since_reset()).
class Peak_rss_meter
{
public:
  void reset()
  {
#ifdef __GLIBC__
    malloc_trim(0);
#endif
    std::ofstream clear_refs("/proc/self/clear_refs");
    clear_refs << "5";
    clear_refs.flush();
    m_since_reset = bool(clear_refs) && vm_hwm_mb() > 0;
  }
  bool since_reset() const { return m_since_reset; }
  double mb() const { return m_since_reset ? vm_hwm_mb() : peak_rss_mb(); }

private:
  static double vm_hwm_mb()
  {
    std::ifstream status("/proc/self/status");
    std::string key;
    while(status >> key)
    {
      double kb = 0;
      if(key == "VmHWM:" && status >> kb)
        return kb / 1024.;
      status.ignore(1 << 12, '\n');
    }
    return -1;
  }
  bool m_since_reset = false;
};

} // namespace benchmark_support

#endif
