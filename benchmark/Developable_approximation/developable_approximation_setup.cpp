// Where the set-up of developable_approximation() spends its time: each step it takes before the
// first iteration, timed on its own, in the order of the call (input checks; the indexed copy:
// points, faces and faces across edges, normalisation, Hilbert sort, face blocks, renumbering,
// faces around vertices; the search's block graph, the first geometry, the Poisson system's
// assembly and its factorisation), then the whole call with 0 iterations, and its peak RSS. Where METIS orders the
// factorisation (CGAL_METIS_ENABLED), it also factors the same matrix with Eigen's minimum degree
// ordering, for the ratio of the two in one run.
//
//   developable_approximation_setup [--subdivide N] [--threads T] [MESH...]
// Without MESH: bunny_high from ../shared/data/meshes, then it Loop-subdivided once (228k
// vertices), or CGAL's demo elephant.off without the shared meshes. --subdivide N
// Loop-subdivides every mesh N more times first (N = 2 on bunny_high gives 915k vertices, 1.83M faces).
#include "benchmark_support.h"

#include <CGAL/Polygon_mesh_processing/internal/Developable_approximation/gauss_image_thinning.h>
#include <CGAL/Polygon_mesh_processing/internal/Developable_approximation/poisson_stitching.h>
#include <CGAL/Subdivision_method_3/subdivision_methods_3.h>

#include <boost/program_options.hpp>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/global_control.h>
#endif

#include <chrono>
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>
#include <utility>
#include <vector>

using namespace benchmark_support;

namespace {

typedef std::chrono::steady_clock Clock;
typedef impl::Default_solver Ldlt;

double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

// The default solver, with its factor() timed (ordering and factorisation): the assembly is the rest
// of Poisson_stitching::factor().
struct Timed_solver : Ldlt
{
  double factor_seconds = 0, minimum_degree_seconds = 0;
  std::size_t factor_nonzeros = 0, minimum_degree_nonzeros = 0;
  bool factor(const Matrix& a, double& d)
  {
    Clock::time_point start = Clock::now();
    const bool ok = Ldlt::factor(a, d);
    factor_seconds = seconds_since(start);
    factor_nonzeros = std::size_t(solver().matrixL().nestedExpression().nonZeros());
#ifdef CGAL_METIS_ENABLED
    // The same matrix with Eigen's own default ordering, for the ratio in one run.
    start = Clock::now();
    Eigen::SimplicialLDLT<Matrix::EigenType> minimum_degree(a.eigen_object());
    minimum_degree_seconds = seconds_since(start);
    minimum_degree_nonzeros = std::size_t(minimum_degree.matrixL().nestedExpression().nonZeros());
#endif
    return ok;
  }
};

struct Step
{
  std::string name;
  double seconds;
};

// The steps of make_indexed_mesh() and Developability_flow::set_up(), one at a time.
std::vector<Step> profile(const Mesh& input, Timed_solver& factored)
{
  std::vector<Step> steps;
  Mesh mesh = input;
  auto time = [&](const char* name, const auto& step) {
    const Clock::time_point start = Clock::now();
    step();
    steps.push_back({ name, seconds_since(start) });
  };
  const auto vpm = get(CGAL::vertex_point, mesh);
  const K gt;
  PMP::Developable_approximation_result result;
  impl::Settings settings;
  time("input checks", [&] {
    PMP::internal::Developable_common::check_mesh<PMP::internal::Developable_common::Faces_accepted::TRIANGLES>(
      mesh, vpm, gt, "mesh", result);
  });

  impl::Indexed_mesh m;
  std::vector<impl::Triangle> triangles;
  std::vector<std::array<impl::Index, 3> > user_across;
  std::vector<impl::Index> internal_face, new_vertex_index;
  time("copy of the mesh: points, faces, faces across edges (BGL)", [&] {
    std::vector<Mesh::Face_index> faces_in_order(faces(mesh).begin(), faces(mesh).end());
    PMP::internal::Developable_common::Indexed_triangle_mesh copy;
    PMP::internal::Developable_common::Mesh_descriptors<Mesh> descriptors;
    PMP::internal::Developable_common::index_triangle_mesh(mesh, vpm, gt, faces_in_order, copy, descriptors);
    impl::take_copy(copy, descriptors, CGAL::Static_boolean_property_map<Mesh::Vertex_index, false>(), m, triangles,
                    user_across);
  });
  time("normalisation", [&] { impl::normalize(triangles, m); });
  time("Hilbert sort of the faces", [&] {
    internal_face = impl::order_faces_along_hilbert_curve(triangles, m);
    m.across.assign(m.faces.size(), { impl::no_face, impl::no_face, impl::no_face });
    for(std::size_t f = 0; f < triangles.size(); ++f)
      for(int k = 0; k < 3; ++k)
        if(user_across[f][k] != impl::no_face)
          m.across[internal_face[f]][k] = internal_face[user_across[f][k]];
  });
  time("blocks of 64 faces", [&] { impl::group_into_blocks(m, impl::max_block_size); });
  time("vertex renumbering", [&] { new_vertex_index = impl::renumber_vertices(m); });
  time("faces around vertices", [&] { impl::list_faces_around_vertices(m); });
  impl::Settings resolved;
  time("settings (mean edge length)", [&] { impl::resolve_settings(settings, m, resolved, result); });
  std::unique_ptr<impl::Gauss_image_thinning> thinning;
  time("search: block graph, scratch", [&] { thinning.reset(new impl::Gauss_image_thinning(m, resolved)); });
  impl::Face_geometry geometry;
  time("first geometry", [&] { geometry.compute<CGAL::Parallel_if_available_tag>(m.points, m.faces); });
  Timed_solver solver;
  impl::Poisson_stitching<Timed_solver> stitching(m, resolved, solver);
  double factor_total = 0;
  time("Poisson system", [&] {
    const Clock::time_point start = Clock::now();
    stitching.factor();
    factor_total = seconds_since(start);
  });
  // The solver was copied into the stitching; its own copy holds the time.
  const Timed_solver& used = stitching.solver();
  steps.back() = { "Poisson system: assembly", factor_total - used.factor_seconds - used.minimum_degree_seconds };
  steps.push_back({ "Poisson system: ordering, LDLT", used.factor_seconds });
  factored = used;
  return steps;
}

} // namespace

int main(int argc, char* argv[])
{
  namespace po = boost::program_options;
  int subdivide = 0, threads = 0;
  std::vector<std::string> files;
  po::options_description options("Options");
  options.add_options()("help,h", "print this help and exit")(
    "subdivide", po::value(&subdivide), "Loop-subdivide each mesh N times first")(
    "threads", po::value(&threads), "number of threads (default: all)")(
    "mesh", po::value(&files), "input meshes (OFF, OBJ, PLY, ...)");
  po::positional_options_description positional;
  positional.add("mesh", -1);
  po::variables_map vm;
  try
  {
    po::store(po::command_line_parser(argc, argv).options(options).positional(positional).run(), vm);
    po::notify(vm);
  }
  catch(const std::exception& e)
  {
    std::cerr << "developable_approximation_setup: " << e.what() << "\n";
    return 2;
  }
  if(vm.count("help"))
  {
    std::cout << "Usage: developable_approximation_setup [--subdivide N] [--threads T] [MESH...]\n"
                 "Times each step of the set-up of developable_approximation().\n\n"
              << options;
    return 0;
  }
#ifdef CGAL_LINKED_WITH_TBB
  std::unique_ptr<tbb::global_control> limit;
  if(threads > 0)
    limit.reset(new tbb::global_control(tbb::global_control::max_allowed_parallelism, std::size_t(threads)));
#endif
  std::vector<std::pair<std::string, int>> jobs; // file, extra subdivisions
  const std::string shared = shared_mesh_directory();
  if(files.empty() && !shared.empty())
    jobs = { { shared + "/bunny_high.off", subdivide }, { shared + "/bunny_high.off", subdivide + 1 } };
  else if(files.empty())
    jobs = { { CGAL::data_file_path("meshes/elephant.off"), subdivide } };
  for(const std::string& f : files)
    jobs.emplace_back(f, subdivide);

  Peak_rss_meter meter;
  for(const auto& [file, times] : jobs)
  {
    Mesh input;
    if(!read(file, input))
      continue;
    if(times > 0)
      CGAL::Subdivision_method_3::Loop_subdivision(input, CGAL::parameters::number_of_iterations(times));
    std::printf("\n## %s%s: %zu vertices, %zu faces\n\n", file.c_str(),
                times > 0 ? (", Loop-subdivided " + std::to_string(times) + "x").c_str() : "",
                std::size_t(num_vertices(input)), std::size_t(num_faces(input)));
    Timed_solver factored;
    const std::vector<Step> steps = profile(input, factored);
    const std::size_t nonzeros = factored.factor_nonzeros;
    double total = 0;
    for(const Step& s : steps)
      total += s.seconds;
    for(const Step& s : steps)
      std::printf("  %-36s %8.3f s  %5.1f %%\n", s.name.c_str(), s.seconds, 100 * s.seconds / total);
    std::printf("  %-36s %8.3f s\n", "sum of the steps", total);
    std::printf("  factor L: %zu non-zeros (%.1f per vertex)\n", nonzeros, double(nonzeros) / double(num_vertices(input)));
#ifdef CGAL_METIS_ENABLED
    std::printf("  the same with minimum degree (Eigen's default ordering, without METIS): %.3f s, %zu non-zeros;\n"
                "    METIS: %.2fx faster, %.0f %% fewer non-zeros\n",
                factored.minimum_degree_seconds, factored.minimum_degree_nonzeros,
                factored.minimum_degree_seconds / factored.factor_seconds,
                100 * (1 - double(nonzeros) / double(factored.minimum_degree_nonzeros)));
#endif

    Mesh output = input;
    impl::Settings settings;
    settings.number_of_iterations = 0;
    meter.reset();
    const Run r = run<CGAL::Parallel_if_available_tag>(output, settings);
    std::printf("  whole call, 0 iterations: %.3f s (%s), peak RSS %.0f MB\n", r.total_seconds,
                r.result ? "ok" : r.result.message.c_str(), meter.mb());
    std::fflush(stdout);
  }
  return 0;
}
