// Speed against the authors' reference implementation: how much faster per iteration is
// developable_approximation() at the paper's defaults, and how does its time grow with mesh size?
//
// Each run uses the paper's defaults with the convergence test off (as the reference, which has
// none), in parallel, at omega_min 2.5, 5 and 10 degrees, on:
//   bunny_small (2,994 v) and bunny (14,290 v): 100 iterations;
//   bunny_high (57,154 v): 20 iterations (the reference has first-20 figures only there);
//   CGAL's demo blade.off (8,231 v): 100 iterations, and sequentially at omega_min 2.5 (the
//     reference took 53 s for 100 iterations on one core);
//   bunny_high Loop-subdivided once (~228k v): 20 iterations at omega_min 2.5 only;
//   CGAL's demo fandisk.off isotropically remeshed (sharp edges kept) to about 43k vertices, a CAD
//     part with large flat regions: 100 iterations at omega_min 2.5;
//   with --huge, bunny_high Loop-subdivided twice (~915k v, 1.83M faces): 20 iterations at
//     omega_min 2.5 with neighborhood_radius_in_edge_lengths(11), its set-up and peak RSS.
// It prints seconds per iteration (neighbourhood collection, normal fit, global step, as the
// visitor reports them), the set-up (the call's time minus its iterations), the mean neighbourhood
// size, the ratio reference / ours on the same basis (100 iterations, or the first 20), the peak
// RSS of each run, the result (median and mean |angle defect|, Hausdorff distance to the input in
// % of the bounding-box diagonal), and the exponent p of s/it ~ V^p over the three bunnies.
//
// Run it from the repository root, so that ../shared (meshes, reference figures) is found:
//   build/benchmark/Developable_approximation/developable_approximation_speed --quick
// Without ../shared only blade.off is measured, against the reference's 53 s (built in here).
// --help lists the options.
#include "benchmark_support.h"

#include <CGAL/Polygon_mesh_processing/detect_features.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polygon_mesh_processing/remesh.h>
#include <CGAL/Subdivision_method_3/subdivision_methods_3.h>
#include <CGAL/tags.h>
#include <CGAL/version.h>

#include <boost/program_options.hpp>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/task_arena.h>
#endif

#include <cstdlib>
#include <iostream>
#include <limits>
#include <sstream>
#include <thread>
#include <type_traits>

using namespace benchmark_support;

namespace {

const double none = std::numeric_limits<double>::quiet_NaN(); // printed as "-"
const std::size_t first = 20;                                   // the reference's "first20" basis

// --- The reference's figures (../shared/reference/timings.csv) -----------------------------------

struct Reference
{
  std::string mesh, build, basis; // build: "serial" or "openmp2"; basis: "full100" or "first20"
  std::size_t vertices = 0;
  double omega = 0, total = 0, peak_rss_mb = 0; // total: seconds per iteration
};

// '#' lines are comments; the first other line names the columns.
std::vector<Reference> read_reference(const std::string& file)
{
  std::vector<Reference> rows;
  std::ifstream in(file);
  std::vector<std::string> header;
  std::string line;
  while(std::getline(in, line))
  {
    if(!line.empty() && line.back() == '\r')
      line.pop_back();
    if(line.empty() || line[0] == '#')
      continue;
    std::vector<std::string> fields;
    std::stringstream s(line);
    for(std::string f; std::getline(s, f, ',');)
      fields.push_back(f);
    if(header.empty())
    {
      header = fields;
      continue;
    }
    auto text = [&](const char* column) {
      const std::size_t i = std::size_t(std::find(header.begin(), header.end(), column) - header.begin());
      return i < fields.size() ? fields[i] : std::string();
    };
    auto number = [&](const char* column) { return std::atof(text(column).c_str()); };
    rows.push_back({ text("mesh"), text("build"), text("basis"), std::size_t(number("vertices")),
                     number("omega_min_deg"), number("total_s"), number("peak_rss_mb") });
  }
  return rows;
}

// The reference figure for this run and basis, or null. On the first-20 basis another omega_min
// also matches if the first 20 cone angles are the same (both at most 25 * 0.95^19 = 9.4 degrees).
const Reference* find_reference(const std::vector<Reference>& rows, const std::string& mesh, std::size_t vertices,
                                double omega, const char* build, const std::string& basis)
{
  auto last_angle = [](double omega_min) {
    impl::Settings s;
    s.minimum_cone_angle = omega_min;
    return s.cone_angle(first - 1);
  };
  for(const Reference& r : rows)
    if(r.mesh == mesh && r.vertices == vertices && r.build == build && r.basis == basis && r.total > 0 &&
       (r.omega == omega || (basis == "first20" && last_angle(r.omega) == last_angle(omega))))
      return &r;
  return nullptr;
}

// --- Measuring ---------------------------------------------------------------------------------

struct Measured
{
  std::string mesh;
  std::size_t vertices = 0;
  double omega = 0;
  bool parallel = true;
  Run run;
  double peak_rss_mb = 0;
  PMP::Angle_defect_statistics defects;
  double hausdorff = none;
  double parallel_total = none; // sequential runs: the parallel run's s/it, and whether the
  std::string identical;        // output points are the same ("yes" / "NO")
};

template <typename ConcurrencyTag>
bool measure(const std::string& name, const Mesh& input, double omega, std::size_t iterations,
             double radius_edges, bool hausdorff, Peak_rss_meter& meter, Mesh& output, Measured& m)
{
  impl::Settings settings;
  settings.minimum_cone_angle = omega;
  settings.convergence_threshold = 0;
  settings.number_of_iterations = (long long)iterations;
  if(radius_edges > 0)
  {
    settings.relative_radius_given = true;
    settings.neighborhood_radius_in_edge_lengths = radius_edges;
  }
  output = input;
  meter.reset();
  m.run = run<ConcurrencyTag>(output, settings);
  m.peak_rss_mb = meter.mb();
  m.mesh = name;
  m.vertices = num_vertices(input);
  m.omega = omega;
  m.parallel = !std::is_same<ConcurrencyTag, CGAL::Sequential_tag>::value;
  if(!m.run.result)
  {
    std::printf("  %s at omega_min %g FAILED: %s\n", name.c_str(), omega, m.run.result.message.c_str());
    return false;
  }
  m.defects = defects(output);
  if(hausdorff)
    m.hausdorff = hausdorff_percent(input, output);
  std::printf("  %-16s omega_min %-4g %-10s %3zu it: %.4g s/it, setup %.3f s, peak RSS %.0f MB\n", name.c_str(),
              omega, m.parallel ? "parallel" : "sequential", m.run.iterations.size(), m.run.average().total,
              m.run.setup_seconds(), m.peak_rss_mb);
  std::fflush(stdout);
  return true;
}

// CGAL's fandisk.off (6,475 vertices) remeshed isotropically at 0.41 of its mean edge length, its
// sharp edges (dihedral angle above 60 degrees) kept as constraints: a CAD part at the density
// a user meshes it for analysis, with large flat regions.
void remesh_to_about_43k_vertices(Mesh& mesh)
{
  double length = 0;
  for(Mesh::Edge_index e : edges(mesh))
    length += PMP::edge_length(halfedge(e, mesh), mesh);
  length /= double(num_edges(mesh));
  auto sharp = get(CGAL::edge_is_feature, mesh);
  PMP::detect_sharp_edges(mesh, 60, sharp);
  PMP::isotropic_remeshing(faces(mesh), 0.41 * length, mesh,
                           CGAL::parameters::number_of_iterations(3).edge_is_constrained_map(sharp));
  mesh.collect_garbage();
}

// --- Printing ----------------------------------------------------------------------------------

void cell(double x, const char* spec = "%.4g", int width = 9)
{
  char text[32] = "-";
  if(!std::isnan(x))
    std::snprintf(text, sizeof text, spec, x);
  std::printf(" %*s", width, text);
}

double total_of(const Reference* r) { return r ? r->total : none; }

// One line of the time table: `a` averages all the run's iterations or its first 20.
void print_times(const Measured& m, const Iteration_average& a, const std::vector<Reference>& reference,
                 double& smallest_ratio)
{
  const bool all = a.iterations == m.run.iterations.size();
  const std::string basis = a.iterations == 100 ? "full100" : a.iterations == first ? "first20" : "";
  const double openmp = total_of(find_reference(reference, m.mesh, m.vertices, m.omega, "openmp2", basis));
  const double serial = total_of(find_reference(reference, m.mesh, m.vertices, m.omega, "serial", basis));
  const std::string its = (all ? "" : "1-") + std::to_string(a.iterations);
  std::printf("%-16s %7zu %5g %-4s %5s", m.mesh.c_str(), m.vertices, m.omega, m.parallel ? "par" : "seq", its.c_str());
  for(double x : { a.neighborhood, a.normal_fit, a.global, a.total })
    cell(x);
  cell(all ? m.run.setup_seconds() : none, "%.3f", 8);
  cell(a.mean_neighborhood, "%.0f", 6);
  cell(openmp);
  cell(openmp / a.total, "%.1fx", 6);
  cell(serial);
  cell(serial / a.total, "%.1fx", 6);
  std::printf("\n");
  if(m.parallel)
    smallest_ratio = std::fmin(smallest_ratio, std::fmin(openmp / a.total, serial / a.total));
}

// Least squares for log t = log c + p log V; returns p and sets c.
double power_law(const std::vector<std::pair<double, double>>& points, double& c)
{
  double mx = 0, my = 0, sxy = 0, sxx = 0;
  for(const auto& [v, t] : points)
  {
    mx += std::log(v) / double(points.size());
    my += std::log(t) / double(points.size());
  }
  for(const auto& [v, t] : points)
  {
    sxy += (std::log(v) - mx) * (std::log(t) - my);
    sxx += (std::log(v) - mx) * (std::log(v) - mx);
  }
  c = std::exp(my - sxy / sxx * mx);
  return sxy / sxx;
}

void print_machine()
{
  std::string cpu = "unknown CPU", line;
  std::ifstream in("/proc/cpuinfo");
  while(std::getline(in, line))
    if(line.rfind("model name", 0) == 0 && line.find(':') != std::string::npos)
    {
      cpu = line.substr(line.find(':') + 2);
      break;
    }
  std::printf("machine: %s, %u hardware threads; ", cpu.c_str(), std::thread::hardware_concurrency());
#ifdef CGAL_LINKED_WITH_TBB
  std::printf("TBB, max concurrency %d; ", tbb::this_task_arena::max_concurrency());
#else
  std::printf("no TBB (the parallel runs are sequential); ");
#endif
  std::printf("CGAL %s\n", CGAL_VERSION_STR);
}

} // namespace

int main(int argc, char* argv[])
{
  namespace po = boost::program_options;
  std::string meshes = shared_mesh_directory();
  std::string reference_file =
    first_existing_path({ "../shared/reference/timings.csv", "../../shared/reference/timings.csv" });
  double radius_edges = 0;
  std::string only;
  po::options_description options("Options");
  options.add_options()
    ("help,h", "print this help and exit")
    ("quick", "smoke run: the first mesh only (bunny_small, or blade.off without the shared meshes), 20 iterations")
    ("sequential", "also run the 100-iteration runs sequentially and check that their points are identical")
    ("meshes", po::value(&meshes),
     "folder of bunny_small.off, bunny.off, bunny_high.off (default ../shared/data/meshes)")
    ("reference", po::value(&reference_file), "the reference's timings.csv (default ../shared/reference/timings.csv)")
    ("radius-edges", po::value(&radius_edges), "use neighborhood_radius_in_edge_lengths(K) instead of r = 0.1")
    ("huge", "also bunny_high Loop-subdivided twice (1.83M faces, 20 iterations, radius 11 edge lengths)")
    ("only", po::value(&only), "run only the meshes of this comma-separated list of names (bunny_small, bunny, "
                               "bunny_high, blade, bunny_high_loop1, fandisk_remeshed, bunny_high_loop2)");
  po::variables_map vm;
  try
  {
    po::store(po::parse_command_line(argc, argv, options), vm);
    po::notify(vm);
  }
  catch(const std::exception& e)
  {
    std::cerr << "developable_approximation_speed: " << e.what() << "\nTry --help.\n";
    return 2;
  }
  if(vm.count("help"))
  {
    std::cout << "Usage: developable_approximation_speed [options]\n"
                 "Times developable_approximation() per iteration against the reference implementation.\n\n"
              << options;
    return 0;
  }
  for(const char* option : { "meshes", "reference" })
    if(vm.count(option) && !std::filesystem::exists(vm[option].as<std::string>()))
    {
      std::cerr << "developable_approximation_speed: --" << option << ": no " << vm[option].as<std::string>() << "\n";
      return 2;
    }
  const bool quick = vm.count("quick") > 0, sequential = vm.count("sequential") > 0, huge = vm.count("huge") > 0;

  print_machine();
  std::vector<Reference> reference;
  if(!reference_file.empty())
    reference = read_reference(reference_file);
  std::printf("reference figures: %s (%zu rows)\n", reference_file.empty() ? "none" : reference_file.c_str(),
              reference.size());
  reference.push_back({ "blade", "serial", "full100", 8231, 2.5, 0.53, 0 }); // 53 s for 100 iterations
  std::printf("meshes: %s\n", meshes.empty() ? "none (no ../shared/data/meshes): blade.off only" : meshes.c_str());
  if(radius_edges > 0)
    std::printf("radius: %g mean edge lengths, not r = 0.1: the ratios compare different work\n", radius_edges);

  struct Job
  {
    std::string name, file;
    bool large;        // 20 iterations instead of 100
    int subdivisions;  // Loop subdivisions of the file's mesh
    bool remesh;       // isotropic remeshing to about 43k vertices
    double radius_edges; // > 0: neighborhood_radius_in_edge_lengths, whatever --radius-edges says
    bool single() const { return subdivisions > 0 || remesh; } // omega_min 2.5 only
  };
  std::vector<Job> jobs;
  if(!meshes.empty())
    for(const char* name : { "bunny_small", "bunny", "bunny_high" })
      jobs.push_back({ name, meshes + "/" + name + ".off", name == std::string("bunny_high"), 0, false, 0 });
  jobs.push_back({ "blade", CGAL::data_file_path("meshes/blade.off"), false, 0, false, 0 });
  if(!meshes.empty())
    jobs.push_back({ "bunny_high_loop1", meshes + "/bunny_high.off", true, 1, false, 0 });
  jobs.push_back({ "fandisk_remeshed", CGAL::data_file_path("meshes/fandisk.off"), false, 0, true, 0 });
  if(huge && !meshes.empty())
    jobs.push_back({ "bunny_high_loop2", meshes + "/bunny_high.off", true, 2, false, 11 });
  if(quick)
    jobs.resize(1);
  if(!only.empty())
  {
    const std::string names = "," + only + ",";
    jobs.erase(std::remove_if(jobs.begin(), jobs.end(),
                              [&](const Job& j) { return names.find("," + j.name + ",") == std::string::npos; }),
               jobs.end());
  }

  Peak_rss_meter meter;
  meter.reset();
  std::printf("peak RSS: %s\n\n", meter.since_reset() ? "of each run (input included)" : "of the process so far");
  std::vector<Measured> runs;
  for(const Job& job : jobs)
  {
    Mesh input;
    if(!read(job.file, input))
      continue; // each mesh is loaded just before its runs, so that their peak RSS holds no other
    if(job.subdivisions > 0)
      CGAL::Subdivision_method_3::Loop_subdivision(input, CGAL::parameters::number_of_iterations(job.subdivisions));
    if(job.remesh)
      remesh_to_about_43k_vertices(input);
    const std::size_t iterations = quick || job.large ? first : 100;
    const double job_radius_edges = job.radius_edges > 0 ? job.radius_edges : radius_edges;
    for(double omega : job.single() ? std::vector<double>{ 2.5 } : std::vector<double>{ 2.5, 5, 10 })
    {
      Mesh output, sequential_output;
      Measured p, s;
      if(!measure<CGAL::Parallel_if_available_tag>(job.name, input, omega, iterations, job_radius_edges,
                                                   job.subdivisions == 0, meter, output, p))
        continue;
      runs.push_back(p);
      // blade.off also on one core at omega_min 2.5, as the reference's 53 s were measured.
      const bool also_sequential = !job.large && (sequential || (job.name == "blade" && omega == 2.5));
      if(!also_sequential || !measure<CGAL::Sequential_tag>(job.name, input, omega, iterations, job_radius_edges,
                                                            false, meter, sequential_output, s))
        continue;
      s.parallel_total = p.run.average().total;
      s.identical = same_points(output, sequential_output) ? "yes" : "NO";
      runs.push_back(s);
    }
  }

  std::printf("\n## Seconds per iteration; ratio = reference / ours on the same basis (ref: OpenMP-2, serial)\n\n");
  std::printf("%-16s %7s %5s %-4s %5s %9s %9s %9s %9s %8s %6s %9s %6s %9s %6s\n", "mesh", "V", "omega", "run",
              "its", "nbhd", "fit", "global", "total", "setup s", "N_f", "ref omp2", "ratio", "ref ser", "ratio");
  double smallest_ratio = none;
  for(const Measured& m : runs)
  {
    print_times(m, m.run.average(), reference, smallest_ratio);
    if(m.parallel && m.run.iterations.size() > first)
      print_times(m, m.run.average_of_first(first), reference, smallest_ratio);
  }
  if(!std::isnan(smallest_ratio))
    std::printf("smallest ratio of the parallel runs: %.1fx (the goal is 10x)\n", smallest_ratio);

  std::printf("\n## Memory and result\n\n%-16s %5s %-4s %4s %8s %8s %9s %9s %10s %9s %9s\n", "mesh", "omega", "run",
              "its", "RSS MB", "ref MB", "med |K|", "mean |K|", "Hausdorff%", "seq/par", "identical");
  for(const Measured& m : runs)
  {
    const std::string basis = m.run.iterations.size() == 100 ? "full100" : "first20";
    const Reference* r = find_reference(reference, m.mesh, m.vertices, m.omega, "openmp2", basis);
    std::printf("%-16s %5g %-4s %4zu", m.mesh.c_str(), m.omega, m.parallel ? "par" : "seq", m.run.iterations.size());
    cell(m.peak_rss_mb, "%.0f", 8);
    cell(r && m.parallel ? r->peak_rss_mb : none, "%.0f", 8);
    cell(m.defects.median, "%.2e");
    cell(m.defects.mean, "%.2e");
    cell(m.hausdorff, "%.3f", 10);
    cell(m.run.average().total / m.parallel_total, "%.2f");
    std::printf(" %9s\n", m.identical.c_str());
  }

  // Growth: the first 20 iterations of the bunnies at omega_min 2.5 (the same cone angles for all),
  // at the fixed radius r = 0.1: the three bunnies of the reference, then with the 228k mesh.
  std::vector<std::pair<double, double>> ours, theirs;
  for(const Measured& m : runs)
    if(m.parallel && m.omega == 2.5 && m.run.iterations.size() >= first && radius_edges == 0 &&
       (m.mesh == "bunny_small" || m.mesh == "bunny" || m.mesh == "bunny_high" || m.mesh == "bunny_high_loop1"))
    {
      ours.emplace_back(double(m.vertices), m.run.average_of_first(first).total);
      if(const Reference* r = find_reference(reference, m.mesh, m.vertices, m.omega, "openmp2", "first20"))
        theirs.emplace_back(double(m.vertices), r->total);
    }
  if(ours.size() >= 3)
  {
    double c = 0;
    std::printf("\n## Growth with mesh size (omega_min 2.5, first %zu iterations, parallel, r = 0.1)\n\n", first);
    for(const auto& [v, t] : ours)
      std::printf("  %6.0f vertices: %.4g s/it\n", v, t);
    const std::vector<std::pair<double, double>> three(ours.begin(), ours.begin() + 3);
    std::printf("  fit over the three bunnies: s/it ~ V^%.2f", power_law(three, c));
    if(theirs.size() == 3)
      std::printf(" (the reference, OpenMP-2: V^%.2f)", power_law(theirs, c));
    if(ours.size() == 4)
      std::printf("; over the four meshes: V^%.2f", power_law(ours, c));
    std::printf("\n");
  }
  return 0;
}
