// Times developable_approximation() and measures its result, per mesh:
//  - the default parameters (convergence threshold 1e-3) and a full 100-iteration run
//    (threshold 0, as the authors' code runs), in parallel;
//  - the same full run sequentially, for the parallel speed-up measured in this run;
//  - set-up time (checks, indexing, factorisation), seconds per iteration split into the local
//    step (neighbourhoods + normal fit) and the global step, the mean neighbourhood size,
//    |angle defect| statistics over interior vertices, and the symmetric Hausdorff distance
//    between input and output in percent of the bounding-box diagonal.
// Usage: developable_approximation_benchmark [MESH ...]   (default: ../shared/data/meshes
// bunny_small, fandisk, bunny when present, else CGAL's fandisk).
#include "benchmark_support.h"

#include <CGAL/tags.h>

using namespace benchmark_support;

namespace {

void print_run(const char* label, const Mesh& input, const Mesh& output, const Run& r)
{
  const PMP::Angle_defect_statistics out = defects(output);
  std::printf("  %-22s %4zu it %-13s setup %.3f s  %.4f s/it (local %.4f, global %.4f)  total %.2f s  "
              "N_f %.0f  |K| median %.2e mean %.2e  Hausdorff %.3f %%\n",
              label, r.result.number_of_iterations, r.result.converged ? "(converged)" : "(limit)",
              r.setup_seconds(), r.per_iteration(),
              r.result.number_of_iterations ? r.local_seconds / double(r.result.number_of_iterations) : 0.,
              r.result.number_of_iterations ? r.global_seconds / double(r.result.number_of_iterations) : 0.,
              r.total_seconds, r.mean_neighborhood, out.median, out.mean, hausdorff_percent(input, output));
}

} // namespace

int main(int argc, char* argv[])
{
  const std::vector<std::string> files =
    input_meshes(argc, argv, { "bunny_small.off", "fandisk.off", "bunny.off" });
  std::printf("developable_approximation benchmark; %s\n",
#ifdef CGAL_LINKED_WITH_TBB
              "TBB enabled"
#else
              "no TBB"
#endif
  );
  for(const std::string& file : files)
  {
    Mesh input;
    if(!read(file, input))
      return 1;
    const PMP::Angle_defect_statistics in = defects(input);
    std::printf("\n%s: %zu vertices, %zu faces; input |K| median %.2e mean %.2e max %.2e\n",
                std::filesystem::path(file).filename().c_str(), std::size_t(num_vertices(input)),
                std::size_t(num_faces(input)), in.median, in.mean, in.max);

    impl::Settings defaults;
    Mesh m1 = input;
    const Run r1 = run<CGAL::Parallel_if_available_tag>(m1, defaults);
    print_run("defaults, parallel", input, m1, r1);

    impl::Settings full = defaults;
    full.convergence_threshold = 0;
    Mesh m2 = input;
    const Run r2 = run<CGAL::Parallel_if_available_tag>(m2, full);
    print_run("100 it, parallel", input, m2, r2);

    Mesh m3 = input;
    const Run r3 = run<CGAL::Sequential_tag>(m3, full);
    print_run("100 it, sequential", input, m3, r3);

    bool same = true;
    for(auto v : vertices(m2))
      same = same && m2.point(v) == m3.point(v);
    std::printf("  parallel / sequential time per iteration: %.2f; identical points: %s; peak RSS so far %.0f MB\n",
                r2.per_iteration() / r3.per_iteration(), same ? "yes" : "NO", peak_rss_mb());
  }
  return 0;
}
