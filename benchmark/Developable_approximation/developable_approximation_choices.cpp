// Measures the choices the paper leaves open (see gauss_image_thinning.h and poisson_stitching.h):
// which faces the neighbourhood search steps to (shared vertex / shared edge), whether the normal
// fit weights faces by area, and what the data term pulls toward (previous iterate / input). Each
// variant changes one choice from the defaults. For each mesh and variant, a full run of 100
// iterations (threshold 0) with the paper's other defaults: seconds per iteration, mean
// neighbourhood, |angle defect| statistics, Hausdorff distance to the input.
// Usage: developable_approximation_choices [MESH ...]
#include "benchmark_support.h"

#include <utility>

using namespace benchmark_support;

int main(int argc, char* argv[])
{
  struct Variant
  {
    const char* name;
    void (*apply)(impl::Settings&);
  };
  const Variant variants[] = {
    { "defaults (shared vertex, eq. 2, previous)", [](impl::Settings&) {} },
    { "search across shared edges", [](impl::Settings& s) { s.adjacency = impl::Face_adjacency::SHARED_EDGE; } },
    { "area-weighted fit", [](impl::Settings& s) { s.area_weighted_fit = true; } },
    { "data term toward the input", [](impl::Settings& s) { std::swap(s.position_weight, s.input_position_weight); } },
  };
  const std::vector<std::string> files =
    input_meshes(argc, argv, { "bunny_small.off", "fandisk.off", "cylinder.off", "cone.off", "coffee.off" });
  for(const std::string& file : files)
  {
    Mesh input;
    if(!read(file, input))
      return 1;
    const PMP::Angle_defect_statistics in = defects(input);
    std::printf("\n%s: %zu vertices; input |K| median %.2e mean %.2e 90%% %.2e\n",
                std::filesystem::path(file).filename().c_str(), std::size_t(num_vertices(input)), in.median, in.mean,
                in.percentile_90);
    for(const Variant& variant : variants)
    {
      impl::Settings s;
      s.convergence_threshold = 0;
      variant.apply(s);
      Mesh output = input;
      const Run r = run<CGAL::Parallel_if_available_tag>(output, s);
      const PMP::Angle_defect_statistics out = defects(output);
      std::printf("  %-42s %.4f s/it  N_f %5.0f  |K| median %.2e mean %.2e 90%% %.2e  Hausdorff %.3f %%\n",
                  variant.name, r.per_iteration(), r.mean_neighborhood, out.median, out.mean,
                  out.percentile_90, hausdorff_percent(input, output));
    }
  }
  return 0;
}
