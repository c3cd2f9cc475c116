// Cut patterns: write_cut_pattern() on the few large pieces of each mesh after
// developable_approximation() at its defaults (cut at a strain bound of 0.5 %, then merged within
// the flow's own largest deviation from the input, as the command line's --merge), the mesh scaled
// so that its largest extent is 300 mm. Three patterns per mesh: SVG with 5 mm glue tabs on A3
// sheets (papercraft), DXF with a 3 mm seam allowance on 600 x 400 mm sheets (a cutter), DXF of the
// bare outlines on 600 x 400 mm.
// Per pattern: pieces; sheets and the area lower bound (the pieces' cut area over a sheet's,
// rounded up); the utilisation of all sheets and of the full ones (every sheet but the last);
// seam marks and tabs; the fold lines drawn inside the pieces (mountain, valley); the smallest text
// (cap height, mm), the marks moved with a leader and those crowded (no room in their piece); the
// longest difference in length between the two sides of a seam (mm); how the outlines read (the
// share of their vertices turning by more than 10 degrees, of those turning so against the outline,
// and the median total turning per piece in full turns); and the times of make_cut_pattern()
// (outlines, labels, allowance or tabs, nesting) and of write_cut_pattern() of its pattern (the
// file), also in iterations of the flow. Per mesh, the assembly order of the numbers: the median
// difference of number between two pieces that share a seam, against numbering by patch id, and
// how many pieces share a seam with a piece numbered before them.
// Usage: cut_patterns [--size MM] [--out FOLDER] [MESH ...]
//   Meshes default to bunny and fandisk of ../shared/data (when there) and CGAL's elephant. The
//   patterns are written to FOLDER (default: the current folder), to be looked at.
#include "benchmark_support.h"

#include <CGAL/Polygon_mesh_processing/bbox.h>
#include <CGAL/Polygon_mesh_processing/make_cut_pattern.h>
#include <CGAL/Polygon_mesh_processing/merge_developable_patches.h>
#include <CGAL/Polygon_mesh_processing/segment_developable_patches.h>
#include <CGAL/Polygon_mesh_processing/unfold_developable_patches.h>
#include <CGAL/Polygon_mesh_processing/write_cut_pattern.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <set>
#include <utility>

using namespace benchmark_support;

// The median |number(a) - number(b)| over the pairs of pieces that share a mesh edge, and how many
// pieces but the first share one with a piece of a smaller number.
template <typename PatchMap, typename Number>
std::pair<double, std::size_t> neighbour_numbers(const Mesh& mesh, const PatchMap& patch, const Number& number)
{
  std::set<std::pair<std::size_t, std::size_t> > pairs;
  for(Mesh::Edge_index e : edges(mesh))
  {
    const Mesh::Halfedge_index h = halfedge(e, mesh);
    if(is_border_edge(h, mesh))
      continue;
    const std::size_t a = number(patch[face(h, mesh)]), b = number(patch[face(opposite(h, mesh), mesh)]);
    if(a != b)
      pairs.insert({ (std::min)(a, b), (std::max)(a, b) });
  }
  std::vector<double> gaps;
  std::set<std::size_t> joined;
  for(const auto& pair : pairs)
  {
    gaps.push_back(double(pair.second - pair.first));
    joined.insert(pair.second);
  }
  std::sort(gaps.begin(), gaps.end());
  return { gaps.empty() ? 0. : gaps[gaps.size() / 2], joined.size() };
}

int main(int argc, char* argv[])
{
  double size = 300;
  std::filesystem::path folder = ".";
  std::vector<char*> files_argv{ argv[0] };
  for(int i = 1; i < argc; ++i)
  {
    if(std::strcmp(argv[i], "--size") == 0 && i + 1 < argc)
      size = std::atof(argv[++i]);
    else if(std::strcmp(argv[i], "--out") == 0 && i + 1 < argc)
      folder = argv[++i];
    else
      files_argv.push_back(argv[i]);
  }
  std::vector<std::string> files = input_meshes(int(files_argv.size()), files_argv.data(), { "bunny.off", "fandisk.off" });
  if(files_argv.size() == 1)
    files.push_back(CGAL::data_file_path("meshes/elephant.off"));

  std::error_code error;
  std::filesystem::create_directories(folder, error);
  std::printf("Cut patterns of the merged pieces after the flow (strain bound 0.5 %%), each mesh %.0f mm across, written to %s\n",
              size, std::filesystem::absolute(folder).string().c_str());
  std::printf("  %-28s %6s %6s %5s %7s %7s %6s %5s %5s %5s %6s %6s %6s %7s %6s %6s %6s %7s %7s %7s\n", "", "pieces", "sheets",
              ">=", "used", "full", "marks", "tabs", "mount", "vall", "text", "leader", "crowd", "mate mm", ">10deg",
              "reflex", "turns", "make s", "write s", "in it.");
  for(const std::string& file : files)
  {
    Mesh mesh;
    if(!read(file, mesh))
      continue;
    const CGAL::Bbox_3 box = PMP::bbox(mesh);
    const double scale = size / (std::max)({ box.xmax() - box.xmin(), box.ymax() - box.ymin(), box.zmax() - box.zmin() });
    for(Mesh::Vertex_index v : vertices(mesh))
      mesh.point(v) = K::Point_3(scale * mesh.point(v).x(), scale * mesh.point(v).y(), scale * mesh.point(v).z());
    const Mesh input = mesh;
    const auto start = std::chrono::steady_clock::now();
    const auto result = PMP::developable_approximation(mesh);
    const double per_iteration = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() /
                                 double((std::max)(std::size_t(1), result.number_of_iterations));
    auto patch = mesh.add_property_map<Mesh::Face_index, std::size_t>("f:patch").first;
    auto seam = mesh.add_property_map<Mesh::Edge_index, bool>("e:seam").first;
    auto uv = mesh.add_property_map<Mesh::Halfedge_index, K::Point_2>("h:uv").first;
    double deviation = 0;
    for(Mesh::Vertex_index v : vertices(mesh))
      deviation = (std::max)(deviation, std::sqrt(CGAL::squared_distance(mesh.point(v), input.point(v))));
    PMP::segment_developable_patches(mesh, patch, seam);
    PMP::merge_developable_patches(mesh, patch, seam,
                                   PMP::parameters::maximum_deviation(deviation).reference_point_map(input.points()));
    PMP::unfold_developable_patches(mesh, patch, uv, PMP::parameters::edge_is_constrained_map(seam));
    const std::string stem = (folder / std::filesystem::path(file).stem()).string();
    std::printf("%s: %zu faces, %.0f mm across; flow %zu iterations, %.3f s per iteration\n",
                std::filesystem::path(file).stem().string().c_str(),
                std::size_t(num_faces(mesh)), size, result.number_of_iterations, per_iteration);
    struct Case
    {
      const char* name;
      std::string file;
      double width, height, allowance, tabs;
    };
    const Case cases[] = { { "SVG, 5 mm tabs, A3", stem + "_pattern_tabs.svg", 420, 297, 0, 5 },
                           { "DXF, 3 mm allowance, 600x400", stem + "_pattern_allowance.dxf", 600, 400, 3, 0 },
                           { "DXF, outlines, 600x400", stem + "_pattern.dxf", 600, 400, 0, 0 } };
    bool order_printed = false;
    for(const Case& c : cases)
    {
      const auto make_start = std::chrono::steady_clock::now();
      PMP::Cut_pattern pattern;
      PMP::Cut_pattern_result r = PMP::make_cut_pattern(
        mesh, patch, uv, pattern,
        PMP::parameters::sheet_width(c.width).sheet_height(c.height).seam_allowance(c.allowance).glue_tab_width(c.tabs)
          .edge_is_constrained_map(seam));
      const auto write_start = std::chrono::steady_clock::now();
      if(r)
        r = PMP::write_cut_pattern(c.file, pattern);
      const auto end = std::chrono::steady_clock::now();
      const double make_seconds = std::chrono::duration<double>(write_start - make_start).count();
      const double seconds = std::chrono::duration<double>(end - write_start).count();
      if(!r)
      {
        std::printf("  %-28s refused: %s\n", c.name, r.message.c_str());
        continue;
      }
      if(!order_printed)
      {
        std::vector<std::size_t> number_of_patch(num_faces(mesh) + 1, 0);
        for(const PMP::Cut_pattern_piece& piece : pattern.pieces)
          number_of_patch[piece.patch] = piece.number;
        const auto assembly = neighbour_numbers(mesh, patch, [&](std::size_t p) { return number_of_patch[p]; });
        std::vector<std::size_t> rank_of_patch(num_faces(mesh) + 1, 0); // numbered by patch id
        std::size_t rank = 0;
        for(const PMP::Cut_pattern_piece& piece : pattern.pieces)
          rank_of_patch[piece.patch] = ++rank;
        const auto by_id = neighbour_numbers(mesh, patch, [&](std::size_t p) { return rank_of_patch[p]; });
        std::printf("  assembly order: median number difference across a seam %.0f (by patch id %.0f); %zu of %zu "
                    "pieces after the first join one numbered before them (by patch id %zu)\n",
                    assembly.first, by_id.first, assembly.second, pattern.pieces.size() - 1, by_id.second);
        order_printed = true;
      }
      std::size_t vertices = 0, sharp = 0, reflex = 0;
      std::vector<double> turns;
      for(const auto& piece : r.pieces)
      {
        vertices += piece.outline_vertices;
        sharp += piece.outline_sharp_turns;
        reflex += piece.outline_reflex_turns;
        turns.push_back(piece.outline_turns);
      }
      std::sort(turns.begin(), turns.end());
      const double median_turns = turns.empty() ? 0. : turns[turns.size() / 2];
      const double share = 100. / double((std::max)(std::size_t(1), vertices));
      std::printf("  %-28s %6zu %6zu %5zu %6.1f%% %6.1f%% %6zu %5zu %5zu %5zu %6.2f %6zu %6zu %7.3f %5.0f%% %5.0f%% %6.1f %7.2f %7.2f %7.1f\n",
                  c.name, r.number_of_pieces, r.number_of_sheets, r.sheets_lower_bound, 100 * r.material_utilisation,
                  100 * r.full_sheet_utilisation, r.number_of_seam_marks, r.number_of_tabs,
                  r.number_of_mountain_fold_lines, r.number_of_valley_fold_lines, r.smallest_text_height,
                  r.number_of_leaders, r.number_of_crowded_marks, r.longest_mate_mismatch, share * double(sharp),
                  share * double(reflex), median_turns, make_seconds, seconds, (make_seconds + seconds) / per_iteration);
    }
  }
  return 0;
}
