// developable_approximation: the command-line program of the package.
//
//   developable_approximation [options] [INPUT [OUTPUT]]
//
// Reads any mesh format CGAL::IO::read_polygon_mesh() reads (OFF, OBJ, PLY, STL, ...), makes it
// piecewise developable with CGAL::Polygon_mesh_processing::developable_approximation(), and
// writes it with CGAL::IO::write_polygon_mesh(). Run with --help for the options.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Polygon_mesh_processing/developable_approximation.h>
#include <CGAL/Polygon_mesh_processing/internal/Developable_approximation/angle_defects.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <boost/program_options.hpp>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/global_control.h>
#endif

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <string>
#include <system_error>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
namespace PMP = CGAL::Polygon_mesh_processing;
namespace po = boost::program_options;
namespace impl = PMP::internal::Developable_approximation;

namespace {

// Every failure is one line on stderr, naming the problem, and exit code 1.
int fail(const std::string& what)
{
  std::cerr << "developable_approximation: " << what << "\n";
  return 1;
}

void print_defects(const char* label, const Mesh& mesh)
{
  const impl::Angle_defect_statistics s =
    impl::Angle_defect_statistics::of(impl::interior_angle_defects(mesh));
  std::fprintf(stderr, "  %s |angle defect| over %zu interior vertices: mean %.3g, median %.3g, "
               "90%% %.3g, max %.3g, total %.4g rad\n",
               label, s.count, s.mean, s.median, s.percentile_90, s.max, s.sum);
}

} // namespace

int main(int argc, char* argv[])
{
  impl::Settings defaults;
  long long iterations = defaults.number_of_iterations;
  double min_angle = defaults.minimum_cone_angle, start_angle = defaults.initial_cone_angle,
         decay = defaults.cone_angle_decay, radius = defaults.neighborhood_radius,
         sigma = defaults.weight_falloff, lambda_pos = defaults.position_weight,
         lambda_fair = defaults.fairing_weight, threshold = defaults.convergence_threshold;
  double radius_in_edges = 0;
  int threads = 0;
  std::string input, output;

  po::options_description options("Options");
  options.add_options()
    ("help,h", "print this help and exit")
    ("iterations,n", po::value(&iterations)->default_value(iterations), "maximum number of iterations")
    ("min-angle", po::value(&min_angle)->default_value(min_angle), "minimum cone angle omega_min, degrees")
    ("start-angle", po::value(&start_angle)->default_value(start_angle), "initial cone angle omega_start, degrees")
    ("decay", po::value(&decay)->default_value(decay), "cone angle decay factor per iteration")
    ("radius,r", po::value(&radius)->default_value(radius), "neighbourhood radius r (mesh scaled to a unit-diameter sphere)")
    ("radius-edges", po::value(&radius_in_edges), "neighbourhood radius in mean edge lengths of the input, instead of --radius (faster on dense meshes)")
    ("sigma", po::value(&sigma)->default_value(sigma), "weight falloff sigma")
    ("lambda-pos", po::value(&lambda_pos)->default_value(lambda_pos), "position weight lambda_pos")
    ("lambda-fair", po::value(&lambda_fair)->default_value(lambda_fair), "fairing weight lambda_fair")
    ("threshold", po::value(&threshold)->default_value(threshold), "stop when the max vertex displacement (normalised) is below this; 0: never")
    ("threads", po::value(&threads)->default_value(threads), "number of threads; 0: all")
    ("quiet,q", "no progress line per iteration");
  po::options_description hidden;
  hidden.add_options()("input", po::value(&input))("output", po::value(&output));
  po::options_description all;
  all.add(options).add(hidden);
  po::positional_options_description positional;
  positional.add("input", 1).add("output", 1);

  po::variables_map vm;
  try
  {
    po::store(po::command_line_parser(argc, argv).options(all).positional(positional).run(), vm);
    po::notify(vm);
  }
  catch(const std::exception& e)
  {
    std::cerr << "developable_approximation: " << e.what() << " (try --help)\n";
    return 2;
  }
  if(vm.count("help"))
  {
    std::cout << "Usage: developable_approximation [options] [INPUT [OUTPUT]]\n\n"
                 "Deforms a triangle mesh into a nearby piecewise developable surface by Gauss image\n"
                 "thinning (Binninger et al., SGP 2021). Reads and writes OFF, OBJ, PLY, STL.\n"
                 "Without INPUT, runs on " DEVELOPABLE_DEFAULT_MESH ".\n"
                 "Without OUTPUT, writes INPUT's name with _developable added, in the current folder\n"
                 "(" DEVELOPABLE_DEFAULT_OUTPUT " for the default input).\n\n"
              << options << "\n";
    return 0;
  }
  if(threads < 0)
    return fail("--threads must be >= 0");
  if(input.empty())
  {
    input = DEVELOPABLE_DEFAULT_MESH;
    if(output.empty())
      output = DEVELOPABLE_DEFAULT_OUTPUT;
    std::cerr << "No input given: using the default mesh " << input << "\n";
  }
  if(output.empty())
  {
    const std::filesystem::path in(input);
    output = (in.stem().string() + "_developable") + (in.has_extension() ? in.extension().string() : ".off");
  }
  const bool quiet = vm.count("quiet") > 0;

#ifdef CGAL_LINKED_WITH_TBB
  std::unique_ptr<tbb::global_control> thread_limit;
  if(threads > 0)
    thread_limit.reset(new tbb::global_control(tbb::global_control::max_allowed_parallelism, threads));
#endif

  Mesh mesh;
  std::error_code error;
  if(!std::filesystem::exists(input, error))
    return fail(input + ": no such file");
  if(std::filesystem::is_directory(input, error))
    return fail(input + ": is a directory, not a mesh file");
  if(!std::ifstream(input))
    return fail(input + ": cannot be opened for reading (permissions?)");
  if(std::filesystem::is_directory(output, error))
    return fail(output + ": the output is a directory; give a file name");
  if(!CGAL::IO::read_polygon_mesh(input, mesh) || is_empty(mesh))
    return fail("cannot read a polygon mesh from " + input +
                " (not a mesh in a format known by its extension: OFF, OBJ, PLY, STL, ...; or not a "
                "valid polygon mesh)");
  std::cerr << "Read " << input << ": " << num_vertices(mesh) << " vertices, " << num_faces(mesh) << " faces\n";
  const Mesh original = mesh;

  auto progress = [quiet, iterations](const PMP::Developable_approximation_iteration& it) {
    if(!quiet)
      std::fprintf(stderr, "iteration %zu/%lld  cone %.2f deg  max displacement %.3e  "
                   "neighbourhood %.0f faces  local %.3f s  global %.3f s\n",
                   it.iteration, iterations, it.cone_angle, it.max_displacement,
                   it.mean_neighborhood_size, it.local_step_seconds, it.global_step_seconds);
    return true;
  };

  const auto start = std::chrono::steady_clock::now();
  const auto parameters = CGAL::parameters::minimum_cone_angle(min_angle)
                            .initial_cone_angle(start_angle)
                            .cone_angle_decay(decay)
                            .weight_falloff(sigma)
                            .position_weight(lambda_pos)
                            .fairing_weight(lambda_fair)
                            .convergence_threshold(threshold)
                            .number_of_iterations(iterations)
                            .visitor(progress);
  const PMP::Developable_approximation_result result =
    vm.count("radius-edges")
      ? PMP::developable_approximation(mesh, parameters.neighborhood_radius_in_edge_lengths(radius_in_edges))
      : PMP::developable_approximation(mesh, parameters.neighborhood_radius(radius));
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  if(!result)
    return fail(input + ": " + PMP::to_string(result.status) + ": " + result.message);

  std::fprintf(stderr, "Done: %zu iterations in %.2f s (%.4f s per iteration), %s, last max displacement %.3e\n",
               result.number_of_iterations, seconds,
               result.number_of_iterations ? seconds / double(result.number_of_iterations) : 0.,
               result.converged ? "converged" : "not converged (iteration limit)", result.max_displacement);
  print_defects("input ", original);
  print_defects("output", mesh);

  // Written beside the output under a temporary name (same extension: it selects the format),
  // then renamed, so a failed or interrupted write never leaves a partial output file.
  const std::filesystem::path target(output);
  const std::filesystem::path temporary =
    target.parent_path() / ("." + target.stem().string() + ".partial-" +
                            std::to_string(std::chrono::steady_clock::now().time_since_epoch().count()) +
                            target.extension().string());
  if(!CGAL::IO::write_polygon_mesh(temporary.string(), mesh, CGAL::parameters::stream_precision(17)))
  {
    std::filesystem::remove(temporary, error);
    return fail("cannot write " + output + " (unknown extension, or the folder is missing or not writable)");
  }
  std::filesystem::rename(temporary, target, error);
  if(error)
  {
    std::filesystem::remove(temporary, error);
    return fail("cannot write " + output + " (renaming the written file failed)");
  }
  std::cerr << "Wrote " << std::filesystem::absolute(output).string() << "\n";
  return 0;
}
