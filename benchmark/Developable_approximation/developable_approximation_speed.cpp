// Speed against the authors' reference implementation: is developable_approximation() at least
// 10x faster per iteration, at the paper's defaults, and how does its time grow with mesh size?
//
// For each mesh and each omega_min (default 2.5, 5, 10 degrees), one parallel run with the paper's
// defaults and no convergence test (convergence_threshold 0, as the reference, which has none):
//  - seconds per iteration: neighbourhood collection, normal fit, global step, total; set-up (the
//    call's wall time minus its iterations: checks, indexing, assembly, factorisation, write-back);
//    mean neighbourhood size |N_f|; peak resident memory of the run (the input mesh included);
//  - the reference's figures (shared/reference/timings.csv, OpenMP 2 threads and serial, on the
//    same basis: a 100-iteration average or the first 20 iterations) and the ratio reference / ours;
//  - the result: median and mean |angle defect| over interior vertices, and the symmetric
//    Hausdorff distance to the input in % of the bounding-box diagonal.
// Meshes: bunny_small (2,994 v) and bunny (14,290 v), 100 iterations; bunny_high (57,154 v),
// 20 iterations (the reference has first-20 figures only there); CGAL's blade.off (8,231 v; the
// reference took 53 s for 100 iterations on one core), also sequentially; bunny_high
// Loop-subdivided once more (~228k v), 20 iterations. The exponent p of seconds per iteration
// ~ c V^p is fitted over the three bunnies' first-20 averages (same cone-angle schedule for all)
// and compared with the subdivided mesh. Without the shared meshes, generated bumpy spheres stand in.
//
// Run from the repository (or its build folder), so that ../shared (or ../../shared) is found:
//   cmake --build build --target developable_approximation_speed
//   build/benchmark/Developable_approximation/developable_approximation_speed --quick
// --help lists the options (mesh folder, omega list, iteration counts, --sequential, ...).
#include "benchmark_support.h"

#include <CGAL/Subdivision_method_3/subdivision_methods_3.h>
#include <CGAL/boost/graph/generators.h>
#include <CGAL/tags.h>
#include <CGAL/version.h>

#include <boost/program_options.hpp>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/task_arena.h>
#endif

#include <cctype>
#include <iostream>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <thread>
#include <type_traits>

using namespace benchmark_support;
namespace po = boost::program_options;

namespace {

const double not_measured = std::numeric_limits<double>::quiet_NaN();
const std::size_t first_iterations = 20; // the reference's "first20" basis

// --- Options -------------------------------------------------------------------------------

struct Options
{
  std::string mesh_directory; // empty: generated meshes
  std::string reference_file; // empty: no reference figures
  std::vector<double> omegas{ 2.5, 5, 10 };
  std::vector<std::string> only; // empty: every mesh
  std::size_t iterations = 100;
  std::size_t large_iterations = first_iterations;
  bool skip_200k = false;
  bool sequential = false;
  bool quick = false;
  bool hausdorff = true;
  bool hausdorff_200k = false;
  double radius_in_edge_lengths = 0; // > 0: neighborhood_radius_in_edge_lengths instead of r = 0.1
};

// The comma-separated fields of `text`, empty ones included ("a,,b," has four).
std::vector<std::string> split_at_commas(std::string text)
{
  if(!text.empty() && text.back() == '\r')
    text.pop_back();
  std::vector<std::string> fields;
  std::stringstream in(text);
  std::string field;
  while(std::getline(in, field, ','))
    fields.push_back(field);
  if(!text.empty() && text.back() == ',')
    fields.emplace_back();
  return fields;
}

std::vector<double> parse_omega_list(const std::string& text)
{
  std::vector<double> omegas;
  for(const std::string& item : split_at_commas(text))
  {
    std::size_t used = 0;
    double omega = 0;
    try { omega = std::stod(item, &used); }
    catch(const std::exception&) { used = 0; }
    if(used == 0 || used != item.size() || !(omega > 0 && omega <= 180))
      throw std::invalid_argument("--omega: '" + item + "' is not an angle in (0, 180] degrees");
    omegas.push_back(omega);
  }
  if(omegas.empty())
    throw std::invalid_argument("--omega: empty list");
  return omegas;
}

std::size_t positive_count(long long n, const char* option)
{
  if(n < 1)
    throw std::invalid_argument(std::string(option) + " must be at least 1");
  return std::size_t(n);
}

// Returns -1 to go on, else the exit code.
int parse_options(int argc, char* argv[], Options& o)
{
  std::string omegas = "2.5,5,10", only;
  long long iterations = 100, large_iterations = 20;
  po::options_description options("Options");
  options.add_options()
    ("help,h", "print this help and exit")
    ("meshes", po::value(&o.mesh_directory), "folder with bunny_small.off, bunny.off, bunny_high.off "
     "(default: ../shared/data/meshes or ../../shared/data/meshes; if neither exists, --generated)")
    ("generated", "use generated bumpy spheres (2,562, 10,242, 40,962 vertices) instead of the bunnies")
    ("reference", po::value(&o.reference_file), "the reference's timings.csv (default: "
     "../shared/reference/timings.csv or ../../shared/reference/timings.csv)")
    ("omega", po::value(&omegas)->default_value(omegas), "omega_min values, degrees, comma-separated")
    ("iterations", po::value(&iterations)->default_value(iterations), "iterations of the full runs")
    ("large-iterations", po::value(&large_iterations)->default_value(large_iterations),
     "iterations on bunny_high and the ~228k-vertex mesh")
    ("only", po::value(&only), "run only these meshes, comma-separated names as printed "
     "(bunny_small, bunny, bunny_high, blade, bunny_high_loop1)")
    ("skip-200k", "do not run the Loop-subdivided bunny_high")
    ("sequential", "also run the full runs sequentially (speed-up, identical points)")
    ("no-hausdorff", "do not compute Hausdorff distances")
    ("hausdorff-200k", "compute the Hausdorff distance on the ~228k-vertex mesh too (slow)")
    ("radius-edges", po::value(&o.radius_in_edge_lengths), "use neighborhood_radius_in_edge_lengths(K) instead of "
     "the default radius 0.1 (ratios then compare different work)")
    ("quick", "smoke run: bunny_small only, 5 iterations");
  po::variables_map vm;
  try
  {
    po::store(po::parse_command_line(argc, argv, options), vm);
    po::notify(vm);
    o.omegas = parse_omega_list(omegas);
    o.only = split_at_commas(only);
    o.iterations = positive_count(iterations, "--iterations");
    o.large_iterations = positive_count(large_iterations, "--large-iterations");
  }
  catch(const std::exception& e)
  {
    std::cerr << "developable_approximation_speed: " << e.what() << "\nTry --help.\n";
    return 2;
  }
  if(vm.count("help"))
  {
    std::cout << "Usage: developable_approximation_speed [options]\n\n"
                 "Times developable_approximation() per iteration against the reference\n"
                 "implementation's figures (see the comment at the top of the source).\n\n"
              << options << "\n";
    return 0;
  }
  o.skip_200k = vm.count("skip-200k") > 0;
  o.sequential = vm.count("sequential") > 0;
  o.hausdorff = vm.count("no-hausdorff") == 0;
  o.hausdorff_200k = o.hausdorff && vm.count("hausdorff-200k") > 0;
  o.quick = vm.count("quick") > 0;
  if(o.quick)
    o.iterations = o.large_iterations = 5;
  if(vm.count("generated"))
    o.mesh_directory.clear();
  else if(!vm.count("meshes"))
    o.mesh_directory = shared_mesh_directory();
  else if(!std::filesystem::is_directory(o.mesh_directory))
  {
    std::cerr << "developable_approximation_speed: no folder " << o.mesh_directory << "\n";
    return 2;
  }
  if(vm.count("reference") && !std::filesystem::exists(o.reference_file))
  {
    std::cerr << "developable_approximation_speed: no file " << o.reference_file << "\n";
    return 2;
  }
  if(!vm.count("reference"))
    o.reference_file = first_existing_path({ "../shared/reference/timings.csv", "../../shared/reference/timings.csv",
                                             "/work/shared/reference/timings.csv" });
  return -1;
}

bool selected(const Options& o, const std::string& mesh)
{
  return o.only.empty() || std::find(o.only.begin(), o.only.end(), mesh) != o.only.end();
}

// --- The reference's figures -----------------------------------------------------------------

struct Reference_row
{
  std::string mesh;
  std::size_t vertices = 0;
  double omega = not_measured; // not given: any
  bool parallel = false;       // OpenMP with 2 threads, else serial
  std::string basis;           // "full100" or "first20"
  double total = not_measured; // seconds per iteration
  double peak_rss_mb = not_measured;
};

// Not in timings.csv: the reference's 53 s for 100 iterations of blade.off on one core, at the
// paper's defaults.
Reference_row blade_reference()
{
  Reference_row r;
  r.mesh = "blade";
  r.vertices = 8231;
  r.omega = 2.5;
  r.basis = "full100";
  r.total = 0.53;
  return r;
}

std::string lower(std::string s)
{
  for(char& c : s)
    c = char(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

double number_or_nan(const std::string& s)
{
  try { return s.empty() ? not_measured : std::stod(s); }
  catch(const std::exception&) { return not_measured; }
}

// Reads the rows of the reference's builds we compare with (serial, OpenMP 2 threads); the
// columns are found by their names in the header line; '#' lines are comments.
std::vector<Reference_row> read_reference(const std::string& file)
{
  std::vector<Reference_row> rows;
  std::ifstream in(file);
  std::vector<std::string> columns;
  std::string line;
  while(std::getline(in, line))
  {
    if(line.empty() || line[0] == '#')
      continue;
    const std::vector<std::string> fields = split_at_commas(line);
    if(columns.empty())
    {
      columns = fields;
      continue;
    }
    auto field = [&](const char* name) {
      for(std::size_t i = 0; i < columns.size() && i < fields.size(); ++i)
        if(columns[i] == name)
          return fields[i];
      return std::string();
    };
    const std::string build = lower(field("build"));
    Reference_row r;
    if(build.find("openmp") != std::string::npos && build.find('2') != std::string::npos)
      r.parallel = true;
    else if(build.find("serial") == std::string::npos)
      continue;
    r.mesh = field("mesh");
    r.vertices = std::size_t(std::max(0., number_or_nan(field("vertices"))));
    r.omega = number_or_nan(field("omega_min_deg"));
    r.basis = field("basis");
    r.total = number_or_nan(field("total_s"));
    r.peak_rss_mb = number_or_nan(field("peak_rss_mb"));
    rows.push_back(r);
  }
  return rows;
}

// Whether runs at omega_min a and b use the same cone angles in their first n iterations.
bool same_schedule(double a, double b, std::size_t n)
{
  impl::Settings sa, sb;
  sa.minimum_cone_angle = a;
  sb.minimum_cone_angle = b;
  for(std::size_t k = 0; k < n; ++k)
    if(sa.cone_angle(k) != sb.cone_angle(k))
      return false;
  return true;
}

const char* basis_of(std::size_t iterations)
{
  return iterations == 100 ? "full100" : iterations == first_iterations ? "first20" : "";
}

// The reference row for this mesh, ω_min, build and basis, or null. A row without ω_min matches
// any; on the first-20 basis a row at another ω_min also matches if its first 20 cone angles are
// the same (ω_min at most 25 * 0.95^19 = 9.4 degrees): the work done is then the same.
const Reference_row* find_reference(const std::vector<Reference_row>& rows, const std::string& mesh,
                                    std::size_t vertices, double omega, bool parallel, const std::string& basis)
{
  const Reference_row* found = nullptr;
  for(const Reference_row& r : rows)
  {
    if(r.mesh != mesh || (r.vertices && r.vertices != vertices) || r.parallel != parallel || r.basis != basis ||
       basis.empty() || std::isnan(r.total))
      continue;
    if(r.omega == omega || std::isnan(r.omega))
      return &r;
    if(!found && basis == "first20" && same_schedule(r.omega, omega, first_iterations))
      found = &r;
  }
  return found;
}

// --- Machine ---------------------------------------------------------------------------------

std::string cpu_model()
{
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while(std::getline(in, line))
    if(line.rfind("model name", 0) == 0 && line.find(':') != std::string::npos)
      return line.substr(line.find(':') + 2);
  return "unknown CPU";
}

void print_machine()
{
  std::printf("machine: %s; %u hardware threads; ", cpu_model().c_str(), std::thread::hardware_concurrency());
#ifdef CGAL_LINKED_WITH_TBB
  std::printf("TBB, max concurrency %d; ", tbb::this_task_arena::max_concurrency());
#else
  std::printf("no TBB (the parallel runs are sequential); ");
#endif
  std::printf("CGAL %s\n", CGAL_VERSION_STR);
}

// --- Meshes ----------------------------------------------------------------------------------

struct Named_mesh
{
  std::string name; // as in the reference table: the file name without extension
  Mesh mesh;
};

// A smooth, bumpy, closed surface: an icosahedron Loop-subdivided `levels` times, its vertices
// pushed radially onto r = 1 + 0.15 sin(3x + 1) sin(4y + 2) sin(5z + 3) of the unit sphere.
Mesh bumpy_sphere(int levels)
{
  Mesh m;
  CGAL::make_icosahedron(m, K::Point_3(0, 0, 0), 1.);
  CGAL::Subdivision_method_3::Loop_subdivision(m, CGAL::parameters::number_of_iterations(levels));
  for(auto v : vertices(m))
  {
    const K::Vector_3 u = m.point(v) - CGAL::ORIGIN;
    const K::Vector_3 unit = u / std::sqrt(u.squared_length());
    const double r = 1 + 0.15 * std::sin(3 * unit.x() + 1) * std::sin(4 * unit.y() + 2) * std::sin(5 * unit.z() + 3);
    m.point(v) = CGAL::ORIGIN + r * unit;
  }
  return m;
}

// The three sizes of the scaling fit, smallest first: the bunnies of `directory`, or (no
// directory) bumpy spheres of 2,562, 10,242 and 40,962 vertices (4, 5, 6 subdivision levels).
const std::size_t series_size = 3;

std::string series_name(const std::string& directory, std::size_t i)
{
  const char* bunnies[series_size] = { "bunny_small", "bunny", "bunny_high" };
  return directory.empty() ? "generated_sphere_L" + std::to_string(4 + i) : bunnies[i];
}

// Loaded one at a time, just before its runs, so that a run's peak memory holds no other mesh.
bool load_series_mesh(const std::string& directory, std::size_t i, Named_mesh& m)
{
  m.name = series_name(directory, i);
  if(directory.empty())
  {
    m.mesh = bumpy_sphere(4 + int(i));
    return true;
  }
  return read(directory + "/" + m.name + ".off", m.mesh);
}

void loop_subdivide(Named_mesh& m)
{
  m.name += "_loop1";
  CGAL::Subdivision_method_3::Loop_subdivision(m.mesh, CGAL::parameters::number_of_iterations(1));
}

// --- Measuring -------------------------------------------------------------------------------

struct Measurement
{
  std::string mesh;
  std::size_t vertices = 0;
  std::size_t faces = 0;
  double omega = 0;
  bool parallel = true;
  Run run;
  double peak_rss_mb = 0;
  bool peak_rss_of_run = true; // false: the process's peak (the kernel refused the reset)
  impl::Angle_defect_statistics defects;
  double hausdorff = not_measured;
  int same_as_parallel = -1; // sequential runs: 1 if every output point equals the parallel run's
  bool ok() const { return bool(run.result); }
};

class Speed_benchmark
{
public:
  explicit Speed_benchmark(double radius_in_edge_lengths = 0) : m_radius_in_edge_lengths(radius_in_edge_lengths) {}

  // Runs `m` at each of `omegas` in parallel, and sequentially at those of `sequential_omegas`.
  void run_mesh(const Named_mesh& m, std::size_t iterations, const std::vector<double>& omegas,
                const std::vector<double>& sequential_omegas, bool hausdorff)
  {
    for(double omega : omegas)
    {
      Mesh parallel_output;
      m_parallel.push_back(measure<CGAL::Parallel_if_available_tag>(m, omega, iterations, hausdorff, parallel_output));
      if(std::find(sequential_omegas.begin(), sequential_omegas.end(), omega) == sequential_omegas.end())
        continue;
      Mesh sequential_output;
      m_sequential.push_back(measure<CGAL::Sequential_tag>(m, omega, iterations, false, sequential_output));
      m_sequential.back().same_as_parallel = same_points(parallel_output, sequential_output);
      std::printf("    identical points to the parallel run: %s\n", m_sequential.back().same_as_parallel ? "yes" : "NO");
    }
  }
  const std::vector<Measurement>& parallel() const { return m_parallel; }
  const std::vector<Measurement>& sequential() const { return m_sequential; }

private:
  template <typename ConcurrencyTag>
  Measurement measure(const Named_mesh& m, double omega, std::size_t iterations, bool hausdorff, Mesh& output)
  {
    Measurement r;
    r.mesh = m.name;
    r.vertices = num_vertices(m.mesh);
    r.faces = num_faces(m.mesh);
    r.omega = omega;
    r.parallel = !std::is_same<ConcurrencyTag, CGAL::Sequential_tag>::value;
    impl::Settings settings;
    settings.minimum_cone_angle = omega;
    settings.convergence_threshold = 0;
    settings.number_of_iterations = (long long)iterations;
    if(m_radius_in_edge_lengths > 0)
    {
      settings.relative_radius_given = true;
      settings.neighborhood_radius_in_edge_lengths = m_radius_in_edge_lengths;
    }
    output = m.mesh;
    m_meter.reset();
    r.run = run<ConcurrencyTag>(output, settings);
    r.peak_rss_mb = m_meter.mb();
    r.peak_rss_of_run = m_meter.since_reset();
    if(!r.ok())
    {
      std::printf("  %s at omega_min %g FAILED: %s\n", m.name.c_str(), omega, r.run.result.message.c_str());
      return r;
    }
    r.defects = defects(output);
    if(hausdorff)
      r.hausdorff = hausdorff_percent(m.mesh, output);
    std::printf("  %-20s omega_min %-4g %-10s %3zu it: %.4g s/it, setup %.3f s, peak RSS %.0f MB%s\n", m.name.c_str(),
                omega, r.parallel ? "parallel" : "sequential", r.run.result.number_of_iterations,
                r.run.average().total, r.run.setup_seconds(), r.peak_rss_mb, r.peak_rss_of_run ? "" : " (process)");
    std::fflush(stdout);
    return r;
  }

  double m_radius_in_edge_lengths;
  Peak_rss_meter m_meter;
  std::vector<Measurement> m_parallel;
  std::vector<Measurement> m_sequential;
};

// --- Printing --------------------------------------------------------------------------------

// A markdown table, its columns padded for the terminal.
class Table
{
public:
  explicit Table(std::vector<std::string> header) : m_rows{ std::move(header) } {}
  void add(std::vector<std::string> row) { m_rows.push_back(std::move(row)); }
  bool empty() const { return m_rows.size() == 1; }
  void print() const
  {
    std::vector<std::size_t> width(m_rows[0].size(), 3);
    for(const auto& row : m_rows)
      for(std::size_t i = 0; i < row.size() && i < width.size(); ++i)
        width[i] = (std::max)(width[i], length(row[i]));
    for(std::size_t r = 0; r < m_rows.size(); ++r)
    {
      print_row(m_rows[r], width);
      if(r == 0)
      {
        std::vector<std::string> rule;
        for(std::size_t w : width)
          rule.push_back(std::string(w, '-'));
        print_row(rule, width);
      }
    }
  }

private:
  static std::size_t length(const std::string& s) // in UTF-8 characters
  {
    std::size_t n = 0;
    for(unsigned char c : s)
      n += (c & 0xC0) != 0x80;
    return n;
  }
  static void print_row(const std::vector<std::string>& row, const std::vector<std::size_t>& width)
  {
    std::string line = "|";
    for(std::size_t i = 0; i < width.size(); ++i)
    {
      const std::string cell = i < row.size() ? row[i] : "";
      line += " " + cell + std::string(width[i] - length(cell), ' ') + " |";
    }
    std::printf("%s\n", line.c_str());
  }
  std::vector<std::vector<std::string>> m_rows;
};

std::string format(double x, const char* spec = "%.4g")
{
  if(std::isnan(x))
    return "—";
  char text[64];
  std::snprintf(text, sizeof text, spec, x);
  return text;
}

std::string angle_list(const std::vector<double>& angles)
{
  std::string text;
  for(double angle : angles)
    text += (text.empty() ? "" : ", ") + format(angle, "%g");
  return text;
}

double total_of(const Reference_row* r) { return r ? r->total : not_measured; }

double ratio(double reference, double ours) { return ours > 0 ? reference / ours : not_measured; }

std::string ratio_text(double reference, double ours) { return format(ratio(reference, ours), "%.1fx"); }

// The columns both tables share: reference totals (OpenMP 2 threads, serial) and reference / ours.
std::vector<std::string> reference_columns(const std::vector<Reference_row>& reference, const Measurement& m,
                                           const std::string& basis, double ours)
{
  const double openmp = total_of(find_reference(reference, m.mesh, m.vertices, m.omega, true, basis));
  const double serial = total_of(find_reference(reference, m.mesh, m.vertices, m.omega, false, basis));
  return { format(openmp), ratio_text(openmp, ours), format(serial), ratio_text(serial, ours) };
}

std::vector<std::string> time_columns(const Iteration_average& a)
{
  const bool split = a.neighborhood + a.normal_fit > 0; // older library versions report only the local step
  return { split ? format(a.neighborhood) : "—", split ? format(a.normal_fit) : "—", format(a.global),
           format(a.total) };
}

std::string rss_text(const Measurement& m) { return format(m.peak_rss_mb, m.peak_rss_of_run ? "%.0f" : "%.0f (process)"); }

void print_main_table(const std::vector<Measurement>& runs, const std::vector<Reference_row>& reference)
{
  std::printf("\n## Seconds per iteration (parallel), against the reference on the same basis\n\n");
  Table t({ "mesh", "vertices", "ω_min", "iterations", "neighbourhood s/it", "fit s/it", "global s/it",
            "total s/it", "setup s", "mean N_f (faces)", "peak RSS MB", "ref OpenMP-2 s/it", "ratio",
            "ref serial s/it", "ratio", "median abs defect", "mean abs defect", "Hausdorff %" });
  for(const Measurement& m : runs)
  {
    if(!m.ok())
      continue;
    const Iteration_average a = m.run.average();
    std::vector<std::string> row = { m.mesh, std::to_string(m.vertices), format(m.omega, "%g"),
                                     std::to_string(a.iterations) };
    for(std::string& cell : time_columns(a))
      row.push_back(cell);
    for(std::string cell : { format(m.run.setup_seconds(), "%.3f"), format(a.mean_neighborhood, "%.0f"), rss_text(m) })
      row.push_back(cell);
    for(std::string& cell : reference_columns(reference, m, basis_of(a.iterations), a.total))
      row.push_back(cell);
    for(std::string cell : { format(m.defects.median, "%.2e"), format(m.defects.mean, "%.2e"), format(m.hausdorff, "%.3f") })
      row.push_back(cell);
    t.add(row);
  }
  t.print();
}

bool in_series(const std::vector<std::string>& series, const std::string& name)
{
  return std::find(series.begin(), series.end(), name) != series.end();
}

void print_first_iterations_table(const std::vector<Measurement>& runs, const std::vector<std::string>& series,
                                  const std::vector<Reference_row>& reference)
{
  std::printf("\n## First %zu iterations (parallel; from the runs above), against the reference's first-20 figures\n\n",
              first_iterations);
  Table t({ "mesh", "vertices", "ω_min", "neighbourhood s/it", "fit s/it", "global s/it", "total s/it",
            "mean N_f (faces)", "ref OpenMP-2 s/it", "ratio", "ref serial s/it", "ratio", "peak RSS MB (whole run)",
            "ref OpenMP-2 peak RSS MB" });
  for(const Measurement& m : runs)
  {
    if(!m.ok() || !in_series(series, m.mesh) || m.run.iterations.size() < first_iterations)
      continue;
    const Iteration_average a = m.run.average_of_first(first_iterations);
    std::vector<std::string> row = { m.mesh, std::to_string(m.vertices), format(m.omega, "%g") };
    for(std::string& cell : time_columns(a))
      row.push_back(cell);
    row.push_back(format(a.mean_neighborhood, "%.0f"));
    for(std::string& cell : reference_columns(reference, m, "first20", a.total))
      row.push_back(cell);
    const Reference_row* r = find_reference(reference, m.mesh, m.vertices, m.omega, true, "first20");
    row.push_back(rss_text(m));
    row.push_back(format(r ? r->peak_rss_mb : not_measured, "%.0f"));
    t.add(row);
  }
  if(t.empty())
    std::printf("  (no run of the size series has %zu iterations)\n", first_iterations);
  else
    t.print();
}

void print_sequential_table(const std::vector<Measurement>& parallel, const std::vector<Measurement>& sequential)
{
  if(sequential.empty())
    return;
  std::printf("\n## Parallel against sequential (same runs)\n\n");
  Table t({ "mesh", "ω_min", "iterations", "parallel s/it", "sequential s/it", "sequential / parallel",
            "setup s (sequential)", "identical points" });
  for(const Measurement& s : sequential)
    for(const Measurement& p : parallel)
      if(p.ok() && s.ok() && p.mesh == s.mesh && p.omega == s.omega)
        t.add({ s.mesh, format(s.omega, "%g"), std::to_string(s.run.iterations.size()), format(p.run.average().total),
                format(s.run.average().total), format(ratio(s.run.average().total, p.run.average().total), "%.2f"),
                format(s.run.setup_seconds(), "%.3f"), s.same_as_parallel ? "yes" : "NO" });
  t.print();
}

void print_blade(const std::vector<Measurement>& parallel, const std::vector<Measurement>& sequential)
{
  const Reference_row reference = blade_reference();
  if(std::none_of(parallel.begin(), parallel.end(), [&](const Measurement& m) { return m.mesh == reference.mesh; }))
    return;
  std::printf("\n## blade.off: the reference took 53 s for 100 iterations on one core (%.2f s/it, ω_min 2.5)\n\n",
              reference.total);
  Table t({ "build", "ω_min", "iterations", "total s/it", "setup s", "0.53 / ours" });
  for(const auto* runs : { &parallel, &sequential })
    for(const Measurement& m : *runs)
      if(m.ok() && m.mesh == reference.mesh)
        t.add({ m.parallel ? "parallel" : "sequential (one core)", format(m.omega, "%g"),
                std::to_string(m.run.iterations.size()), format(m.run.average().total), format(m.run.setup_seconds(), "%.3f"),
                m.omega == reference.omega && m.run.iterations.size() == 100 ? ratio_text(reference.total, m.run.average().total)
                                                                             : "— (other setting)" });
  t.print();
}

// Least squares on log-log: log t = log c + p log V.
struct Power_law
{
  double c = not_measured, p = not_measured;
  double operator()(double v) const { return c * std::pow(v, p); }
};

Power_law fit_power_law(const std::vector<std::pair<double, double>>& points)
{
  Power_law law;
  if(points.size() < 2)
    return law;
  double mx = 0, my = 0;
  for(const auto& [v, t] : points)
  {
    mx += std::log(v) / double(points.size());
    my += std::log(t) / double(points.size());
  }
  double sxy = 0, sxx = 0;
  for(const auto& [v, t] : points)
  {
    sxy += (std::log(v) - mx) * (std::log(t) - my);
    sxx += (std::log(v) - mx) * (std::log(v) - mx);
  }
  law.p = sxy / sxx;
  law.c = std::exp(my - law.p * mx);
  return law;
}

const Measurement* find_run(const std::vector<Measurement>& runs, const std::string& mesh, double omega)
{
  for(const Measurement& m : runs)
    if(m.ok() && m.mesh == mesh && m.omega == omega)
      return &m;
  return nullptr;
}

void print_scaling(const std::vector<Measurement>& runs, const std::vector<std::string>& series,
                   const std::string& largest, double omega, const std::vector<Reference_row>& reference)
{
  std::size_t n = first_iterations;
  std::vector<const Measurement*> measured;
  for(const std::string& name : series)
    if(const Measurement* r = find_run(runs, name, omega))
    {
      measured.push_back(r);
      n = (std::min)(n, r->run.iterations.size());
    }
  if(measured.size() < 2)
    return;
  std::vector<std::pair<double, double>> ours, openmp;
  for(const Measurement* r : measured)
  {
    ours.emplace_back(double(r->vertices), r->run.average_of_first(n).total);
    const double ref = total_of(find_reference(reference, r->mesh, r->vertices, omega, true, "first20"));
    if(!std::isnan(ref))
      openmp.emplace_back(double(r->vertices), ref);
  }
  const Power_law law = fit_power_law(ours);
  std::printf("\n## Growth with mesh size (ω_min %g, first %zu iterations, parallel)\n\n", omega, n);
  for(const auto& [v, t] : ours)
    std::printf("  %6.0f vertices: %.4g s/it\n", v, t);
  std::printf("  fit over %zu sizes: s/it ~ %.3g * V^%.2f\n", ours.size(), law.c, law.p);
  if(n == first_iterations && openmp.size() == ours.size())
    std::printf("  reference (OpenMP 2 threads, first 20): s/it ~ V^%.2f\n", fit_power_law(openmp).p);
  if(const Measurement* big = find_run(runs, largest, omega))
    std::printf("  %s (%zu vertices, %zu faces): %.4g s/it measured (first %zu), %.4g s/it predicted by the fit "
                "(measured / predicted %.2f)\n",
                big->mesh.c_str(), big->vertices, big->faces, big->run.average_of_first(n).total, n,
                law(double(big->vertices)), big->run.average_of_first(n).total / law(double(big->vertices)));
}

// The smallest ratio reference / ours over the runs that have a reference figure on their basis.
void print_goal(const std::vector<Measurement>& runs, const std::vector<Reference_row>& reference,
                const std::vector<std::string>& series)
{
  double smallest = not_measured;
  std::string where;
  for(const Measurement& m : runs)
  {
    if(!m.ok())
      continue;
    auto consider = [&](const std::string& basis, const Iteration_average& a) {
      const double r = ratio(total_of(find_reference(reference, m.mesh, m.vertices, m.omega, true, basis)), a.total);
      if(!std::isnan(r) && !(r >= smallest))
      {
        smallest = r;
        where = m.mesh + " at ω_min " + format(m.omega, "%g") + ", " + basis;
      }
    };
    consider(basis_of(m.run.iterations.size()), m.run.average());
    if(m.run.iterations.size() >= first_iterations)
      consider("first20", m.run.average_of_first(first_iterations));
  }
  std::printf("\n## Goal: at least 10x faster per iteration than the reference (OpenMP, 2 threads)\n\n");
  if(std::isnan(smallest))
    std::printf("  no run has an OpenMP-2 reference figure on its basis (100 or 20 iterations, the reference's meshes)\n");
  else
    std::printf("  smallest ratio %.1fx (%s): %s\n", smallest, where.c_str(), smallest >= 10 ? "met" : "NOT met");
  if(series.size() == series_size)
    for(const Measurement& m : runs)
      if(m.ok() && m.mesh == series.back())
        if(const Reference_row* r = find_reference(reference, m.mesh, m.vertices, m.omega, true, "first20"))
          std::printf("  peak RSS on %s at ω_min %g: %.0f MB, reference %.0f MB (%.1fx less)\n", m.mesh.c_str(),
                      m.omega, m.peak_rss_mb, r->peak_rss_mb, r->peak_rss_mb / m.peak_rss_mb);
}

const std::vector<double> none;

// blade.off from CGAL's demo data at each ω_min, and sequentially (one core, as the reference's
// figure) at ω_min 2.5, or the first ω_min if 2.5 is not asked for; at each with --sequential.
void run_blade(const Options& o, Speed_benchmark& bench)
{
  Named_mesh blade{ blade_reference().mesh, Mesh() };
  const std::string file = std::string(DEVELOPABLE_CGAL_DATA_DIR) + "/blade.off";
  if(!std::filesystem::exists(file))
  {
    std::printf("  blade.off: not found at %s (CGAL's demo data, Debian package libcgal-demo): skipped\n",
                file.c_str());
    return;
  }
  if(!read(file, blade.mesh))
    return;
  const bool has_default = std::find(o.omegas.begin(), o.omegas.end(), blade_reference().omega) != o.omegas.end();
  const std::vector<double> one_core{ has_default ? blade_reference().omega : o.omegas.front() };
  bench.run_mesh(blade, o.iterations, o.omegas, o.sequential ? o.omegas : one_core, o.hausdorff);
}

} // namespace

int main(int argc, char* argv[])
{
  Options o;
  if(const int code = parse_options(argc, argv, o); code >= 0)
    return code;

  print_machine();
  std::vector<Reference_row> reference;
  if(!o.reference_file.empty())
    reference = read_reference(o.reference_file);
  std::printf("reference figures: %s (%zu rows)\n", o.reference_file.empty() ? "none found" : o.reference_file.c_str(),
              reference.size());
  reference.push_back(blade_reference());
  std::printf("meshes: %s\n", o.mesh_directory.empty() ? "generated bumpy spheres (--generated, or no shared meshes)"
                                                        : o.mesh_directory.c_str());
  std::printf("settings: paper defaults, convergence test off; ω_min %s; %zu iterations (%zu on the largest)%s\n\n",
              angle_list(o.omegas).c_str(), o.iterations, o.large_iterations, o.quick ? "; quick smoke run" : "");

  if(o.radius_in_edge_lengths > 0)
    std::printf("radius: %g mean edge lengths of each input (neighborhood_radius_in_edge_lengths), not the reference's "
                "r = 0.1: the ratios compare different work\n\n", o.radius_in_edge_lengths);
  Speed_benchmark bench(o.radius_in_edge_lengths);
  if(!o.quick && selected(o, "blade"))
    run_blade(o, bench);
  std::vector<std::string> series;
  for(std::size_t i = 0; i < (o.quick ? 1 : series_size); ++i)
    series.push_back(series_name(o.mesh_directory, i));
  const double scaling_omega = *std::min_element(o.omegas.begin(), o.omegas.end());
  const bool run_200k = series.size() == series_size && !o.skip_200k && selected(o, series.back() + "_loop1");
  std::string largest;
  for(std::size_t i = 0; i < series.size(); ++i)
  {
    const bool last = i + 1 == series_size;
    Named_mesh m;
    if(!(selected(o, series[i]) || (last && run_200k)) || !load_series_mesh(o.mesh_directory, i, m))
      continue;
    if(selected(o, m.name))
      bench.run_mesh(m, last ? o.large_iterations : o.iterations, o.omegas, o.sequential && !last ? o.omegas : none,
                     o.hausdorff);
    if(last && run_200k)
    {
      loop_subdivide(m);
      largest = m.name;
      bench.run_mesh(m, o.large_iterations, { scaling_omega }, none, o.hausdorff_200k);
    }
  }

  print_main_table(bench.parallel(), reference);
  print_first_iterations_table(bench.parallel(), series, reference);
  print_sequential_table(bench.parallel(), bench.sequential());
  print_blade(bench.parallel(), bench.sequential());
  print_scaling(bench.parallel(), series, largest, scaling_omega, reference);
  print_goal(bench.parallel(), reference, series);
  return 0;
}
