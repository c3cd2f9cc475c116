// Measures the choices the paper leaves open (see gauss_image_thinning.h): which faces the
// neighbourhood search steps to (shared edge / shared vertex) and whether the normal fit weights
// faces by area. For each mesh and choice, a full run of 100 iterations (threshold 0) with the
// paper's other defaults: seconds per iteration, mean neighbourhood, |angle defect| statistics,
// Hausdorff distance to the input.
// Usage: developable_approximation_choices [MESH ...]
#include "benchmark_support.h"

using namespace benchmark_support;

int main(int argc, char* argv[])
{
  const std::vector<std::string> files =
    input_meshes(argc, argv, { "bunny_small.off", "fandisk.off", "cylinder.off", "cone.off", "coffee.off" });
  for(const std::string& file : files)
  {
    Mesh input;
    if(!read(file, input))
      return 1;
    const impl::Angle_defect_statistics in = defects(input);
    std::printf("\n%s: %zu vertices; input |K| median %.2e mean %.2e\n",
                std::filesystem::path(file).filename().c_str(), num_vertices(input), in.median, in.mean);
    for(impl::Face_adjacency adjacency : { impl::Face_adjacency::SHARED_EDGE, impl::Face_adjacency::SHARED_VERTEX })
      for(bool area : { false, true })
      {
        impl::Settings s;
        s.convergence_threshold = 0;
        s.adjacency = adjacency;
        s.area_weighted_fit = area;
        Mesh output = input;
        const Run r = run<CGAL::Parallel_if_available_tag>(output, s);
        const impl::Angle_defect_statistics out = defects(output);
        std::printf("  %-13s %-14s %.4f s/it  N_f %5.0f  |K| median %.2e mean %.2e 90%% %.2e  Hausdorff %.3f %%\n",
                    adjacency == impl::Face_adjacency::SHARED_EDGE ? "shared edge" : "shared vertex",
                    area ? "area-weighted" : "eq. 2 weights", r.per_iteration(), r.mean_neighborhood,
                    out.median, out.mean, out.percentile_90, hausdorff_percent(input, output));
      }
  }
  return 0;
}
