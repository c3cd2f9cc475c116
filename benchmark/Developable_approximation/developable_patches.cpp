// The pieces of a mesh: segment_developable_patches() and unfold_developable_patches() on each
// mesh after developable_approximation() at its defaults, and on the input mesh itself, at the same
// strain bound. Per mesh and per case: pieces, pieces of fewer than 10 faces, seam length relative
// to the square root of the area, largest and RMS edge strain, share of the area within the bound,
// flipped faces and non-simple outlines (both must be 0), the time of the cut and of the unfolding;
// then the ratio of the input's pieces to the approximation's, and the cut + unfold time in
// iterations of the flow (its time per iteration on the same mesh, in the same run).
// Then the few large pieces of merge_developable_patches() on the cut of the approximation, with
// the flow's own largest deviation as the bound d and the input as reference: pieces, pieces under
// 1 % of the area, slivers (perimeter^2 / (4 pi area) over 8), the largest inner angle defect, the
// Hausdorff distance to the input (the flow's, then the merged pieces'), every piece within the
// strain bound as unfold_developable_patches() measures it, and the time of cut + merge against
// the flow's. With --pareto, the merged pieces for the bounds d = 1/4, 1/2, 1 and 2 times the
// flow's largest deviation.
// Usage: developable_patches [--max-strain E] [--pareto] [MESH ...]
//   Meshes default to bunny, fandisk and drill of ../shared/data (when there) and CGAL's elephant
//   and bull.
#include "benchmark_support.h"

#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polygon_mesh_processing/merge_developable_patches.h>
#include <CGAL/Polygon_mesh_processing/surface_deviation.h>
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

struct Merged_figures
{
  PMP::Developable_merging_result merged;
  PMP::Developable_patches_result flat; // the unfolding of the merged pieces
  std::size_t small = 0, slivers = 0;
  double seconds = 0, hausdorff_percent = 0;
};

// Cuts `mesh` (the approximation of `input`), merges its pieces within `d` of the input.
Merged_figures merge_pieces(Mesh mesh, const Mesh& input, double d, double bound)
{
  Merged_figures f;
  auto patch = mesh.add_property_map<Mesh::Face_index, std::size_t>("f:patch").first;
  auto seam = mesh.add_property_map<Mesh::Edge_index, bool>("e:seam").first;
  const auto start = std::chrono::steady_clock::now();
  PMP::segment_developable_patches(mesh, patch, seam, PMP::parameters::maximum_edge_strain(bound));
  f.merged = PMP::merge_developable_patches(
    mesh, patch, seam,
    PMP::parameters::maximum_edge_strain(bound).maximum_deviation(d).reference_point_map(input.points()));
  f.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  auto uv = mesh.add_property_map<Mesh::Halfedge_index, K::Point_2>("h:uv").first;
  f.flat = PMP::unfold_developable_patches(mesh, patch, uv, PMP::parameters::maximum_edge_strain(bound).edge_is_constrained_map(seam));
  double total = 0;
  for(const auto& r : f.flat.patches)
    total += r.area;
  for(const auto& r : f.flat.patches)
  {
    f.small += r.area < 0.01 * total;
    f.slivers += r.outline_length * r.outline_length > 8 * 4 * CGAL_PI * r.area;
  }
  f.hausdorff_percent = PMP::surface_deviation(mesh, input).hausdorff_percent();
  return f;
}

void print_merged(const char* what, const Merged_figures& f, double flow_seconds)
{
  std::printf("  %-13s %7zu %7zu %8zu %10.2e %9.3f%% %8s %8.2f %8.1fx\n", what, f.merged.patches.number_of_patches, f.small,
              f.slivers, f.merged.refinement.max_inner_angle_defect, f.hausdorff_percent,
              f.flat.all_within_strain_bound() ? "all" : "NOT ALL", f.seconds, f.seconds / flow_seconds);
}

} // namespace

int main(int argc, char* argv[])
{
  double bound = 0.005;
  bool pareto = false;
  std::vector<char*> files_argv{ argv[0] };
  for(int i = 1; i < argc; ++i)
  {
    if(std::strcmp(argv[i], "--max-strain") == 0 && i + 1 < argc)
      bound = std::atof(argv[++i]);
    else if(std::strcmp(argv[i], "--pareto") == 0)
      pareto = true;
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
    const double d = result.max_deviation_in_mesh_units();
    std::printf("  merged within d = the flow's largest deviation %.4g; the flow's Hausdorff distance %.3f%%\n", d,
                PMP::surface_deviation(approximated, input).hausdorff_percent());
    std::printf("  %-13s %7s %7s %8s %10s %10s %8s %8s %9s\n", "", "pieces", "<1% A", "slivers", "inner |K|", "Hausdorff",
                "within", "s", "/ flow");
    const Merged_figures merged = merge_pieces(approximated, input, d, bound);
    print_merged("merged", merged, flow_seconds);
    std::printf("  input / merged pieces: %.1fx; approximated / merged: %.1fx\n",
                double(before.flat.number_of_patches) / double((std::max)(std::size_t(1), merged.merged.patches.number_of_patches)),
                double(after.flat.number_of_patches) / double((std::max)(std::size_t(1), merged.merged.patches.number_of_patches)));
    if(pareto)
      for(double factor : { 0.25, 0.5, 2. })
      {
        char label[32];
        std::snprintf(label, sizeof label, "d x %.2g", factor);
        print_merged(label, merge_pieces(approximated, input, factor * d, bound), flow_seconds);
      }
  }
  return 0;
}
