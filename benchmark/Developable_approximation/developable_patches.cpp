// The pieces of a mesh: segment_developable_patches() and unfold_developable_patches() on each
// mesh after developable_approximation() at its defaults, and on the input mesh itself, at the same
// strain bound. Per mesh and per case: pieces, pieces of fewer than 10 faces, seam length relative
// to the square root of the area, largest and RMS edge strain, share of the area within the bound,
// flipped faces and non-simple outlines (both must be 0), the time of the cut and of the unfolding;
// then the ratio of the input's pieces to the approximation's, and the cut + unfold time in
// iterations of the flow (its time per iteration on the same mesh, in the same run).
// Usage: developable_patches [--max-strain E] [MESH ...]
//   Meshes default to bunny, fandisk and drill of ../shared/data (when there) and CGAL's elephant
//   and bull.
#include "benchmark_support.h"

#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polygon_mesh_processing/segment_developable_patches.h>
#include <CGAL/Polygon_mesh_processing/unfold_developable_patches.h>

#include <cstdlib>
#include <cstring>

using namespace benchmark_support;

namespace {

struct Pieces_figures
{
  PMP::Developable_patches_result cut, flat;
  std::size_t small = 0, flipped = 0, not_simple = 0;
  double cut_seconds = 0, unfold_seconds = 0, seam_per_sqrt_area = 0;
};

Pieces_figures cut_into_pieces(Mesh mesh, double bound)
{
  Pieces_figures f;
  auto patch = mesh.add_property_map<Mesh::Face_index, std::size_t>("f:patch").first;
  auto seam = mesh.add_property_map<Mesh::Edge_index, bool>("e:seam").first;
  auto uv = mesh.add_property_map<Mesh::Halfedge_index, K::Point_2>("h:uv").first;
  const auto start = std::chrono::steady_clock::now();
  f.cut = PMP::segment_developable_patches(mesh, patch, seam, PMP::parameters::maximum_edge_strain(bound));
  const auto cut = std::chrono::steady_clock::now();
  f.flat = PMP::unfold_developable_patches(mesh, patch, uv, PMP::parameters::maximum_edge_strain(bound).edge_is_constrained_map(seam));
  const auto end = std::chrono::steady_clock::now();
  f.cut_seconds = std::chrono::duration<double>(cut - start).count();
  f.unfold_seconds = std::chrono::duration<double>(end - cut).count();
  for(const auto& r : f.flat.patches)
  {
    f.small += r.number_of_faces < 10;
    f.flipped += r.number_of_flipped_faces;
    f.not_simple += !r.outline_is_simple;
  }
  f.seam_per_sqrt_area = f.flat.seam_length / std::sqrt(PMP::area(mesh));
  return f;
}

void print_row(const char* what, const Pieces_figures& f)
{
  std::printf("  %-13s %7zu %7zu %9.1f %9.3f%% %9.4f%% %7.1f%% %6zu %6zu %8.2f %8.2f\n", what, f.flat.number_of_patches, f.small,
              f.seam_per_sqrt_area, 100 * f.flat.max_edge_strain, 100 * f.flat.rms_edge_strain,
              100 * f.flat.area_share_within_strain_bound, f.flipped, f.not_simple, f.cut_seconds, f.unfold_seconds);
}

} // namespace

int main(int argc, char* argv[])
{
  double bound = 0.005;
  std::vector<char*> files_argv{ argv[0] };
  for(int i = 1; i < argc; ++i)
  {
    if(std::strcmp(argv[i], "--max-strain") == 0 && i + 1 < argc)
      bound = std::atof(argv[++i]);
    else
      files_argv.push_back(argv[i]);
  }
  std::vector<std::string> files = input_meshes(int(files_argv.size()), files_argv.data(), { "bunny.off", "fandisk.off", "drill.off" });
  if(files_argv.size() == 1)
    for(const char* name : { "meshes/elephant.off", "meshes/bull.off" })
      files.push_back(CGAL::data_file_path(name));

  std::printf("Pieces at a strain bound of %.3g %% (every piece must be within it: flips and non-simple outlines 0)\n", 100 * bound);
  std::printf("  %-13s %7s %7s %9s %10s %10s %8s %6s %6s %8s %8s\n", "", "pieces", "<10 f", "seam/vA", "max", "rms",
              "within", "flips", "!simple", "cut s", "unfold s");
  for(const std::string& file : files)
  {
    Mesh input;
    if(!read(file, input))
      continue;
    Mesh approximated = input;
    const auto start = std::chrono::steady_clock::now();
    const auto result = PMP::developable_approximation(approximated);
    const double flow_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const double per_iteration = flow_seconds / double((std::max)(std::size_t(1), result.number_of_iterations));
    std::printf("%s: %zu faces; flow %zu iterations, %.3f s per iteration\n", std::filesystem::path(file).stem().c_str(),
                std::size_t(num_faces(input)), result.number_of_iterations, per_iteration);
    const Pieces_figures after = cut_into_pieces(approximated, bound);
    print_row("approximated", after);
    const Pieces_figures before = cut_into_pieces(input, bound);
    print_row("input", before);
    std::printf("  input / approximated pieces: %.1fx; cut + unfold of the approximation = %.1f iterations of the flow\n",
                double(before.flat.number_of_patches) / double((std::max)(std::size_t(1), after.flat.number_of_patches)),
                (after.cut_seconds + after.unfold_seconds) / per_iteration);
  }
  return 0;
}
