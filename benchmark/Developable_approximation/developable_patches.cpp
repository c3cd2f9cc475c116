// The pieces of a mesh: segment_developable_patches() and unfold_developable_patches() on each
// mesh after developable_approximation() at its defaults, and on the input mesh itself, at the same
// strain bound. Per mesh and per case: pieces, pieces of fewer than 10 faces, seam length relative
// to the square root of the area, largest and RMS edge strain, share of the area within the bound,
// flipped faces and non-simple outlines (both must be 0), the time of the cut and of the unfolding;
// then the ratio of the input's pieces to the approximation's, and the cut + unfold time in
// iterations of the flow (its time per iteration on the same mesh, in the same run).
// Then the few large pieces of merge_developable_patches() on the cut of the approximation, with
// the flow's own largest deviation as the bound d and the input as reference: pieces, pieces under
// 1 % of the area, slivers (perimeter^2 / (4 pi area) over 8), pieces with a seam inside them (a
// ring opened along a line, a slit round a cone), the largest inner angle defect, the
// Hausdorff distance to the input (the flow's, then the merged pieces'), every piece within the
// strain bound as unfold_developable_patches() measures it, and the time of cut + merge against
// the flow's. With --pareto, the merged pieces for the bounds d = 1/4, 1/2, 1 and 2 times the
// flow's largest deviation. The merged rows also give the fold edges (inside a piece, sharper than
// 30 degrees) and how the flat outlines read: the share of their vertices that turn by more than
// 10 degrees, of those that turn against the outline (reflex) by more than 10 degrees, and the
// median over the pieces of the total turning of the outline, in full turns (1 for a convex
// piece). With --quality, the flow runs with the quality preset (and its bound of 1.2 % of the
// diagonal) instead of its defaults. With --sharp A, the cut and the merging take the sharp edges
// above A degrees as seams (folds allowed, then not): the pieces against the part's faces
// (sharp_edges_segmentation()), and the sharp edges neither seam nor fold (must be 0).
// Usage: developable_patches [--max-strain E] [--pareto] [--quality] [--sharp A] [MESH ...]
//   Meshes default to bunny, fandisk, drill and bunny_high of ../shared/data (when there) and
//   CGAL's elephant, bull and cow.
#include "benchmark_support.h"

#include <CGAL/Polygon_mesh_processing/detect_features.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polygon_mesh_processing/merge_developable_patches.h>
#include <CGAL/Polygon_mesh_processing/surface_deviation.h>
#include <CGAL/Polygon_mesh_processing/segment_developable_patches.h>
#include <CGAL/Polygon_mesh_processing/unfold_developable_patches.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <map>
#include <set>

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

// How the flat outlines read, from the pieces' corner points alone: each outline loop walked
// along the border halfedges of its piece (counterclockwise, as the flat faces are), and the turn
// at each of its vertices.
struct Outline_figures
{
  std::size_t vertices = 0, turning = 0, reflex = 0; // turning, reflex: by more than 10 degrees
  double median_turns = 0;                           // full turns, median over the pieces
};

template <typename PatchMap, typename SeamMap, typename UVMap>
Outline_figures outline_figures(const Mesh& m, const PatchMap& patch, const SeamMap& seam, const UVMap& uv)
{
  typedef Mesh::Halfedge_index Halfedge;
  const auto on_outline = [&](Halfedge h) {
    const Halfedge o = m.opposite(h);
    return m.is_border(o) || patch[m.face(o)] != patch[m.face(h)] || seam[m.edge(h)];
  };
  Outline_figures f;
  std::vector<char> seen(m.number_of_halfedges(), 0);
  std::map<std::size_t, double> turns; // per piece
  for(Halfedge h : halfedges(m))
  {
    if(m.is_border(h) || seen[h] || !on_outline(h))
      continue;
    std::vector<K::Point_2> loop;
    for(Halfedge g = h;;)
    {
      seen[g] = 1;
      loop.push_back(uv[g]); // the flat point of target(g) in the piece
      Halfedge n = m.next(g);
      while(!on_outline(n))
        n = m.next(m.opposite(n));
      if(n == h)
        break;
      g = n;
    }
    double total = 0;
    for(std::size_t i = 0; i < loop.size(); ++i)
    {
      const K::Vector_2 in = loop[i] - loop[(i + loop.size() - 1) % loop.size()];
      const K::Vector_2 out = loop[(i + 1) % loop.size()] - loop[i];
      if(in == CGAL::NULL_VECTOR || out == CGAL::NULL_VECTOR)
        continue;
      const double turn = std::atan2(in.x() * out.y() - in.y() * out.x(), in * out) * 180 / CGAL_PI;
      ++f.vertices;
      f.turning += std::abs(turn) > 10;
      f.reflex += turn < -10;
      total += std::abs(turn);
    }
    turns[patch[m.face(h)]] += total / 360;
  }
  std::vector<double> per_piece;
  for(const auto& t : turns)
    per_piece.push_back(t.second);
  if(!per_piece.empty())
  {
    std::nth_element(per_piece.begin(), per_piece.begin() + per_piece.size() / 2, per_piece.end());
    f.median_turns = per_piece[per_piece.size() / 2];
  }
  return f;
}

struct Merged_figures
{
  PMP::Developable_merging_result merged;
  PMP::Developable_patches_result flat; // the unfolding of the merged pieces
  Outline_figures outlines;
  std::size_t small = 0, slivers = 0;
  std::size_t pieces_cut_inside = 0; // a seam between two of its own faces: a ring opened, a slit round a cone
  std::size_t sharp_edges = 0, sharp_edges_cut_nor_folded = 0; // with sharp-edge seams
  double seconds = 0, hausdorff_percent = 0;
};

// Cuts `mesh` (the approximation of `input`), merges its pieces within `d` of the input; with
// `sharp` > 0, along the sharp edges above `sharp` degrees, folds allowed or not.
Merged_figures merge_pieces(Mesh mesh, const Mesh& input, double d, double bound, double sharp = 0, bool folds = true)
{
  Merged_figures f;
  auto patch = mesh.add_property_map<Mesh::Face_index, std::size_t>("f:patch").first;
  auto seam = mesh.add_property_map<Mesh::Edge_index, bool>("e:seam").first;
  auto fold = mesh.add_property_map<Mesh::Edge_index, double>("e:fold").first;
  const auto start = std::chrono::steady_clock::now();
  const auto np = PMP::parameters::maximum_edge_strain(bound).allow_folds(folds).edge_fold_angle_map(fold);
  if(sharp > 0)
  {
    PMP::segment_developable_patches(mesh, patch, seam, np.sharp_edge_angle(sharp));
    f.merged = PMP::merge_developable_patches(
      mesh, patch, seam, np.maximum_deviation(d).reference_point_map(input.points()).sharp_edge_angle(sharp));
  }
  else
  {
    PMP::segment_developable_patches(mesh, patch, seam, np);
    f.merged = PMP::merge_developable_patches(mesh, patch, seam, np.maximum_deviation(d).reference_point_map(input.points()));
  }
  f.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if(sharp > 0)
  {
    auto is_sharp = mesh.add_property_map<Mesh::Edge_index, bool>("e:sharp", false).first;
    PMP::detect_sharp_edges(mesh, sharp, is_sharp);
    for(Mesh::Edge_index e : edges(mesh))
      if(is_sharp[e] && !is_border(e, mesh)) // a border is no seam and no fold
      {
        ++f.sharp_edges;
        f.sharp_edges_cut_nor_folded += !seam[e] && fold[e] == 0;
      }
  }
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
  std::set<std::size_t> cut_inside;
  for(Mesh::Edge_index e : edges(mesh))
    if(seam[e] && !is_border(e, mesh) &&
       patch[face(halfedge(e, mesh), mesh)] == patch[face(opposite(halfedge(e, mesh), mesh), mesh)])
      cut_inside.insert(patch[face(halfedge(e, mesh), mesh)]);
  f.pieces_cut_inside = cut_inside.size();
  f.outlines = outline_figures(mesh, patch, seam, uv);
  f.hausdorff_percent = PMP::surface_deviation(mesh, input).hausdorff_percent();
  return f;
}

void print_merged_header()
{
  std::printf("  %-13s %7s %7s %8s %7s %10s %10s %8s %7s %8s %8s %7s %8s %9s\n", "", "pieces", "<1% A", "slivers", "cut in",
              "inner |K|", "Hausdorff", "within", "folds", "turn>10", "refl>10", "turns", "s", "/ flow");
}

void print_merged(const char* what, const Merged_figures& f, double flow_seconds)
{
  const double vertices = double((std::max)(std::size_t(1), f.outlines.vertices));
  std::printf("  %-13s %7zu %7zu %8zu %7zu %10.2e %9.3f%% %8s %7zu %7.1f%% %7.1f%% %7.2f %8.2f %8.1fx\n", what,
              f.merged.patches.number_of_patches, f.small, f.slivers, f.pieces_cut_inside,
              f.merged.refinement.max_inner_angle_defect,
              f.hausdorff_percent, f.flat.all_within_strain_bound() ? "all" : "NOT ALL",
              f.merged.patches.number_of_fold_edges, 100 * double(f.outlines.turning) / vertices,
              100 * double(f.outlines.reflex) / vertices, f.outlines.median_turns, f.seconds, f.seconds / flow_seconds);
}

} // namespace

int main(int argc, char* argv[])
{
  double bound = 0.005;
  bool pareto = false, quality = false;
  double sharp = 0;
  std::vector<char*> files_argv{ argv[0] };
  for(int i = 1; i < argc; ++i)
  {
    if(std::strcmp(argv[i], "--max-strain") == 0 && i + 1 < argc)
      bound = std::atof(argv[++i]);
    else if(std::strcmp(argv[i], "--pareto") == 0)
      pareto = true;
    else if(std::strcmp(argv[i], "--quality") == 0)
      quality = true;
    else if(std::strcmp(argv[i], "--sharp") == 0 && i + 1 < argc)
      sharp = std::atof(argv[++i]);
    else
      files_argv.push_back(argv[i]);
  }
  std::vector<std::string> files = input_meshes(int(files_argv.size()), files_argv.data(), { "bunny.off", "fandisk.off", "drill.off", "bunny_high.off" });
  if(files_argv.size() == 1)
    for(const char* name : { "meshes/elephant.off", "meshes/bull.off", "meshes/cow.off" })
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
    const auto result =
      quality ? PMP::developable_approximation(approximated, CGAL::parameters::developable_approximation_quality_parameters(
                                                               0.012 * bbox_diagonal(input)))
              : PMP::developable_approximation(approximated);
    const double flow_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const double per_iteration = flow_seconds / double((std::max)(std::size_t(1), result.number_of_iterations));
    std::printf("%s: %zu faces; flow (%s) %zu iterations, %.3f s per iteration\n", std::filesystem::path(file).stem().c_str(),
                std::size_t(num_faces(input)), quality ? "quality preset" : "defaults", result.number_of_iterations,
                per_iteration);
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
    print_merged_header();
    const Merged_figures merged = merge_pieces(approximated, input, d, bound);
    print_merged("merged", merged, flow_seconds);
    std::printf("  input / merged pieces: %.1fx; approximated / merged: %.1fx\n",
                double(before.flat.number_of_patches) / double((std::max)(std::size_t(1), merged.merged.patches.number_of_patches)),
                double(after.flat.number_of_patches) / double((std::max)(std::size_t(1), merged.merged.patches.number_of_patches)));
    if(sharp > 0)
    {
      auto part_face = input.add_property_map<Mesh::Face_index, std::size_t>("f:part").first;
      auto is_sharp = input.add_property_map<Mesh::Edge_index, bool>("e:sharp", false).first;
      const std::size_t part_faces = PMP::sharp_edges_segmentation(input, sharp, is_sharp, part_face);
      for(int folds = 1; folds >= 0; --folds)
      {
        const Merged_figures f = merge_pieces(approximated, input, d, bound, sharp, folds != 0);
        print_merged(folds ? "sharp, folds" : "sharp, none", f, flow_seconds);
        std::printf("    the part's faces at %.3g deg: %zu; pieces %zu; sharp edges %zu, neither seam nor fold %zu\n",
                    sharp, part_faces, f.merged.patches.number_of_patches, f.sharp_edges, f.sharp_edges_cut_nor_folded);
      }
    }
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
