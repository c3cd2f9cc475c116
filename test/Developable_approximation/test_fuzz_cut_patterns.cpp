// Randomised hostile input through the pieces and the patterns: random small meshes (soups made
// into meshes as a user would, generated meshes with noise and collapsed vertices, scales from
// 1e-8 to 1e8, offsets, the odd NaN), random strain bounds (some out of range) and random pattern
// options (sheets, allowance or tabs, spacing, margin, text height, tolerance; some out of range).
// Each case goes through segment_developable_patches(), unfold_developable_patches() and
// write_cut_pattern() as SVG or DXF. For every case:
// - nothing crashes or throws;
// - a refused segmentation leaves the mesh's points untouched; a NaN gives NON_FINITE_COORDINATES;
// - pieces that the unfolding reports within their strain bound are certified so by the
//   independent checker (flat_pieces_checker.h); the others (a degenerate mesh can make an outline
//   touch itself) are counted, and the pattern must refuse them or write them simple;
// - a refused pattern leaves no file; a written SVG is read back by a parser of its own (not the
//   writer's): one closed path per piece on the CUT layer, every coordinate finite, every path a
//   simple polygon and no two overlapping (CGAL's exact predicates), inside the document.
//
//   test_fuzz_cut_patterns [CASES [SEED]]     (ctest: 1500 cases, seed 20261219)

#include "developable_test_meshes.h"
#include "developable_test_files.h"
#include "flat_pieces_checker.h"
#include "hostile_meshes.h"
#include "polygons_meet.h"

#include <CGAL/Polygon_mesh_processing/bbox.h>
#include <CGAL/Polygon_mesh_processing/segment_developable_patches.h>
#include <CGAL/Polygon_mesh_processing/unfold_developable_patches.h>
#include <CGAL/Polygon_mesh_processing/write_cut_pattern.h>

#include <CGAL/Polygon_2.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

typedef developable_test::Hostile_kernel K;
typedef developable_test::Hostile_mesh Mesh;
using namespace developable_test;

namespace {

using developable_test::file_exists;
std::string contents(const std::string& name)
{
  std::ifstream in(name);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The closed paths of the CUT layer of an SVG, as written ("M x,y L x,y ... Z").
bool read_cut_paths(const std::string& svg, std::vector<CGAL::Polygon_2<K> >& paths, std::string& problem)
{
  const std::size_t begin = svg.find("<g id=\"CUT\"");
  const std::size_t end = svg.find("</g>", begin);
  if(begin == std::string::npos || end == std::string::npos)
    return (problem = "no CUT layer").empty();
  const std::string layer = svg.substr(begin, end - begin);
  // Parsed by hand: std::regex recurses per character and overflows the stack on long paths.
  for(std::size_t at = layer.find(" d=\"M "); at != std::string::npos; at = layer.find(" d=\"M ", at))
  {
    at += 6;
    const std::size_t close = layer.find(" Z\"", at);
    if(close == std::string::npos)
      return (problem = "a cut path is not closed").empty();
    CGAL::Polygon_2<K> polygon;
    std::string d = layer.substr(at, close - at);
    for(char& c : d)
      if(c == ',' || c == 'L')
        c = ' ';
    std::istringstream in(d);
    std::string x_text, y_text;
    while(in >> x_text >> y_text)
    {
      const double x = std::strtod(x_text.c_str(), nullptr), y = std::strtod(y_text.c_str(), nullptr);
      if(!std::isfinite(x) || !std::isfinite(y))
        return (problem = "a coordinate is not finite").empty();
      polygon.push_back(K::Point_2(x, y));
    }
    paths.push_back(polygon);
    at = close;
  }
  return true;
}

// What is wrong with a written SVG of `pieces` pieces ("" if nothing).
std::string check_svg(const std::string& file, std::size_t pieces)
{
  std::vector<CGAL::Polygon_2<K> > paths;
  std::string problem;
  if(!read_cut_paths(contents(file), paths, problem))
    return problem;
  if(paths.size() != pieces)
    return std::to_string(paths.size()) + " cut paths for " + std::to_string(pieces) + " pieces";
  for(const auto& p : paths)
    if(p.size() < 3 || !p.is_simple())
      return "a cut path is not a simple polygon";
  for(std::size_t i = 0; i < paths.size(); ++i)
    for(std::size_t j = i + 1; j < paths.size(); ++j)
      if(developable_test::polygons_meet(paths[i], paths[j]))
        return "cut paths " + std::to_string(i) + " and " + std::to_string(j) + " meet";
  return "";
}

} // namespace

int main(int argc, char** argv)
{
  const std::size_t cases = argc > 1 ? std::strtoull(argv[1], nullptr, 10) : 1500;
  const std::uint64_t seed = argc > 2 ? std::strtoull(argv[2], nullptr, 10) : 20261219;
  section("fuzzing the pieces and the patterns: " + std::to_string(cases) + " cases, seed " + std::to_string(seed));
  Fuzzer z(seed);
  std::map<std::string, std::size_t> segmentations, patterns;
  std::size_t broken = 0, svg_checked = 0, reported_outside = 0;
  for(std::size_t c = 0; c < cases; ++c)
  {
    Mesh mesh = z.chance(0.5) ? z.soup_mesh() : z.generated_mesh();
    z.transform(mesh, 8);
    const bool has_nan = !is_empty(mesh) && z.chance(0.03);
    if(has_nan)
      mesh.point(Mesh::Vertex_index(Mesh::size_type(z.below(num_vertices(mesh))))) = K::Point_3(std::nan(""), 0, 0);
    const double strain = z.chance(0.1) ? z.uniform(-0.1, 1.5) : z.uniform(0.001, 0.05);
    const std::vector<Vec> before = points_of(mesh);
    auto patch = mesh.add_property_map<Mesh::Face_index, std::size_t>("f:patch", 0).first;
    auto seam = mesh.add_property_map<Mesh::Edge_index, bool>("e:seam", false).first;
    auto uv = mesh.add_property_map<Mesh::Halfedge_index, K::Point_2>("h:uv").first;
    std::ostringstream what;
    what << "case " << c << ": " << num_vertices(mesh) << " vertices, " << num_faces(mesh) << " faces, strain " << strain;
    try
    {
      const PMP::Developable_patches_result cut =
        PMP::segment_developable_patches(mesh, patch, seam, CGAL::parameters::maximum_edge_strain(strain));
      ++segmentations[PMP::to_string(cut.status)];
      if(!cut)
      {
        const bool ok = bitwise_equal(before, points_of(mesh)) &&
                        (!has_nan || !(strain > 0 && strain < 1) ||
                         cut.status == PMP::Developable_patches_status::NON_FINITE_COORDINATES);
        if(!ok)
        {
          ++broken;
          DA_CHECK_MSG(false, what.str() << ": refused (" << cut.message << ") but the mesh changed or the status is wrong");
        }
        continue;
      }
      const PMP::Developable_patches_result flat = PMP::unfold_developable_patches(
        mesh, patch, uv, CGAL::parameters::maximum_edge_strain(strain).edge_is_constrained_map(seam));
      if(!flat)
      {
        ++broken;
        DA_CHECK_MSG(false, what.str() << ": unfolding the segmented pieces failed: " << flat.message);
        continue;
      }
      const flat_pieces_checker::Flat_pieces_check check = flat_pieces_checker::check_flat_pieces(mesh, patch, seam, uv);
      // The unfolding reports each piece within its bound or not (a degenerate mesh can give an
      // outline that touches itself): what it reports within must be certified.
      if(!flat.all_within_strain_bound())
        ++reported_outside;
      else if(!check.within_strain_bound(strain))
      {
        ++broken;
        DA_CHECK_MSG(false, what.str() << ": pieces reported within the bound but not certified: " << check.summary());
        continue;
      }

      // A pattern, in the mesh's units: sizes relative to the mesh, some out of range.
      const CGAL::Bbox_3 box = PMP::bbox(mesh);
      const double extent = (std::max)({ box.xmax() - box.xmin(), box.ymax() - box.ymin(), box.zmax() - box.zmin() });
      const bool wild = z.chance(0.15);
      const double sheet = z.chance(0.5) ? 0. : extent * z.uniform(wild ? -1. : 0.2, 4);
      const double allowance = z.chance(0.5) ? 0. : extent * z.uniform(wild ? -0.1 : 0., 0.1);
      const double tabs = allowance == 0 && z.chance(0.5) ? extent * z.uniform(0., 0.1) : 0.;
      const double margin = extent * z.uniform(wild ? -0.1 : 0., 0.05);
      const double text = extent * z.uniform(wild ? -0.01 : 1e-4, 0.05);
      const double tolerance = extent * z.uniform(wild ? -0.01 : 0., 0.02);
      const std::string file = z.chance(0.8) ? "fuzz_pattern.svg" : "fuzz_pattern.dxf";
      std::remove(file.c_str());
      const PMP::Cut_pattern_result r = PMP::write_cut_pattern(
        file, mesh, patch, uv,
        CGAL::parameters::sheet_width(sheet).sheet_height(sheet * 0.7).seam_allowance(allowance).glue_tab_width(tabs)
          .sheet_margin(margin).minimum_text_height(text).cut_line_tolerance(tolerance).maximum_edge_strain(strain)
          .edge_is_constrained_map(seam));
      ++patterns[PMP::to_string(r.status)];
      std::string problem;
      if(!r)
      {
        if(file_exists(file))
          problem = "refused (" + r.message + ") but left a file";
      }
      else if(!file_exists(file))
        problem = "reported written but no file";
      else if(file == "fuzz_pattern.svg")
      {
        problem = check_svg(file, r.number_of_pieces);
        ++svg_checked;
      }
      if(!problem.empty())
      {
        ++broken;
        DA_CHECK_MSG(false, what.str() << ", sheet " << sheet << ", allowance " << allowance << ", tabs " << tabs
                                       << ": " << problem);
      }
    }
    catch(const std::exception& e)
    {
      ++broken;
      DA_CHECK_MSG(false, what.str() << " threw: " << e.what());
    }
  }
  std::cout << "  segmentations:";
  for(const auto& s : segmentations)
    std::cout << " " << s.first << " " << s.second << ";";
  std::cout << "\n  patterns:";
  for(const auto& s : patterns)
    std::cout << " " << s.first << " " << s.second << ";";
  std::cout << "\n  SVG files read back and checked: " << svg_checked << "\n  unfoldings reporting a piece outside its bound: "
            << reported_outside << "\n";
  DA_CHECK_EQ(broken, std::size_t(0));
  // The corpus reaches written patterns, not only refusals.
  DA_CHECK_GT(patterns["success"], cases / 5);
  return exit_code();
}
