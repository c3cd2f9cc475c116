// Tests of make_cut_pattern(), the placed cut pattern in memory, and of write_cut_pattern() of a
// pattern. Checked, each by code independent of the package's:
// - the writers sit on the pattern: writing the pattern gives the same bytes (SVG, DXF) and the
//   same figures as writing from the mesh in one call;
// - the placement: every vertex of a placed outline is R(rotation) uv + translation of a vertex of
//   its patch (the user's own uv map, scaled to the unit), and the placed cut lines of one sheet
//   do not meet (CGAL's predicates) and lie inside the sheet's margin;
// - the numbers: 1 to N, each written as the piece's first text, 1 on the largest piece, every
//   other piece sharing a mesh edge with a piece of a smaller number (the order builds the model
//   piece by piece), and the same numbers on the assembly map;
// - a pattern edited by the user (a text with XML's special characters) is written and parsed by
//   Python's XML parser; a pattern that cannot be written (no piece, unknown unit, a piece on a
//   missing sheet, a non-finite coordinate, a zero text height, too many sheets, a bad extension,
//   a bad pdf_page) is refused with INVALID_PARAMETER and no file.
//
// Usage: test_cut_pattern_in_memory PYTHON READ_SVG_SCRIPT

#include "developable_test_meshes.h"
#include "developable_test_files.h"
#include "polygons_meet.h"

#include <CGAL/Polygon_mesh_processing/make_cut_pattern.h>
#include <CGAL/Polygon_mesh_processing/segment_developable_patches.h>
#include <CGAL/Polygon_mesh_processing/unfold_developable_patches.h>
#include <CGAL/Polygon_mesh_processing/write_assembly_map.h>
#include <CGAL/Polygon_mesh_processing/write_cut_pattern.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_2.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace {

using developable_test::file_exists;
typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
typedef Kernel::Point_3 Point;
typedef CGAL::Surface_mesh<Point> Mesh;
namespace PMP = CGAL::Polygon_mesh_processing;
using developable_test::section;
using developable_test::exit_code;

std::string python, svg_script;

struct Pieces
{
  Mesh mesh;
  Mesh::Property_map<Mesh::Face_index, int> patch;
  Mesh::Property_map<Mesh::Edge_index, bool> seam;
  Mesh::Property_map<Mesh::Halfedge_index, Kernel::Point_2> uv;
};

// The icosphere of radius 1 in cm (a 2 cm ball), cut within 1 % strain.
Pieces sphere_pieces()
{
  Pieces p;
  p.mesh = developable_test::to_surface_mesh<Point>(developable_test::make_icosphere(3));
  p.patch = p.mesh.add_property_map<Mesh::Face_index, int>("f:patch", 0).first;
  p.seam = p.mesh.add_property_map<Mesh::Edge_index, bool>("e:seam", false).first;
  p.uv = p.mesh.add_property_map<Mesh::Halfedge_index, Kernel::Point_2>("h:uv").first;
  PMP::segment_developable_patches(p.mesh, p.patch, p.seam, PMP::parameters::maximum_edge_strain(0.01));
  PMP::unfold_developable_patches(p.mesh, p.patch, p.uv,
                                  PMP::parameters::maximum_edge_strain(0.01).edge_is_constrained_map(p.seam));
  return p;
}

std::string file_bytes(const std::string& name)
{
  std::ifstream in(name, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The pattern's parameters of these tests: cm, 40 x 30 mm sheets, a 1 mm allowance, 0.5 mm texts.
auto pattern_parameters(const Pieces& p)
{
  return PMP::parameters::length_unit_in_millimeters(10)
    .sheet_width(4)
    .sheet_height(3)
    .seam_allowance(0.1)
    .minimum_text_height(0.05)
    .edge_is_constrained_map(p.seam);
}

void test_writers_on_the_pattern(const Pieces& p, const PMP::Cut_pattern& pattern, const PMP::Cut_pattern_result& made)
{
  section("the writers write the pattern: same bytes and figures as from the mesh");
  std::vector<std::string> extensions = { ".svg" };
#ifdef CGAL_DEVELOPABLE_APPROXIMATION_WITH_DXFLIB
  extensions.push_back(".dxf");
#endif
  for(const std::string& extension : extensions)
  {
    const PMP::Cut_pattern_result from_pattern = PMP::write_cut_pattern("in_memory" + extension, pattern);
    const PMP::Cut_pattern_result from_mesh =
      PMP::write_cut_pattern("from_mesh" + extension, p.mesh, p.patch, p.uv, pattern_parameters(p));
    DA_CHECK_MSG(bool(from_pattern) && bool(from_mesh), from_pattern.message << from_mesh.message);
    DA_CHECK_MSG(file_bytes("in_memory" + extension) == file_bytes("from_mesh" + extension) &&
                   !file_bytes("in_memory" + extension).empty(),
                 extension << ": the same bytes written from the pattern and from the mesh");
    for(const PMP::Cut_pattern_result* r : { &from_pattern, &from_mesh })
    {
      DA_CHECK_EQ(r->number_of_sheets, made.number_of_sheets);
      DA_CHECK_EQ(r->sheets_lower_bound, made.sheets_lower_bound);
      DA_CHECK_EQ(r->material_utilisation, made.material_utilisation);
      DA_CHECK_EQ(r->full_sheet_utilisation, made.full_sheet_utilisation);
      DA_CHECK_EQ(r->number_of_seam_marks, made.number_of_seam_marks);
      DA_CHECK_EQ(r->number_of_leaders, made.number_of_leaders);
      DA_CHECK_EQ(r->smallest_text_height, made.smallest_text_height);
      DA_CHECK_EQ(r->pieces.size(), made.pieces.size());
      for(std::size_t k = 0; k < made.pieces.size() && k < r->pieces.size(); ++k)
        DA_CHECK_MSG(r->pieces[k].number == made.pieces[k].number && r->pieces[k].sheet == made.pieces[k].sheet &&
                       r->pieces[k].cut_area == made.pieces[k].cut_area,
                     "piece " << k << " reported alike");
    }
  }
}

void test_placement(const Pieces& p, const PMP::Cut_pattern& pattern)
{
  section("the placement maps the user's uv map onto the sheet; placed pieces do not meet");
  const double scale = 1; // the mesh is in cm and so is the pattern
  std::map<int, std::vector<std::array<double, 2> > > uv_of_patch;
  for(auto h : halfedges(p.mesh))
    if(!is_border(h, p.mesh))
      uv_of_patch[p.patch[face(h, p.mesh)]].push_back({ { scale * p.uv[h].x(), scale * p.uv[h].y() } });
  std::size_t unmatched = 0, vertices = 0;
  double worst = 0;
  for(const PMP::Cut_pattern_piece& piece : pattern.pieces)
  {
    const double c = std::cos(piece.rotation), s = std::sin(piece.rotation);
    const std::vector<std::array<double, 2> >& uvs = uv_of_patch[int(piece.patch)];
    for(const std::array<double, 2>& q : piece.outline)
    {
      double nearest = std::numeric_limits<double>::infinity();
      for(const std::array<double, 2>& u : uvs)
        nearest = (std::min)(nearest, std::hypot(c * u[0] - s * u[1] + piece.translation[0] - q[0],
                                                 s * u[0] + c * u[1] + piece.translation[1] - q[1]));
      ++vertices;
      unmatched += nearest > 1e-9;
      worst = (std::max)(worst, nearest);
    }
  }
  DA_CHECK_MSG(vertices > 0 && unmatched == 0, unmatched << " of " << vertices
                                                         << " placed outline vertices are no placed uv vertex (worst "
                                                         << worst << " cm)");

  typedef CGAL::Polygon_2<Kernel> Polygon;
  std::vector<Polygon> cut_lines;
  std::size_t outside = 0, meeting = 0;
  const double margin = 0.005 * 3; // the default spacing: 0.5 % of the shorter side, and the margin
  for(const PMP::Cut_pattern_piece& piece : pattern.pieces)
  {
    Polygon polygon;
    for(const std::array<double, 2>& q : piece.cut_line)
    {
      polygon.push_back(Kernel::Point_2(q[0], q[1]));
      outside += q[0] < margin - 1e-9 || q[1] < margin - 1e-9 || q[0] > pattern.sheet_width - margin + 1e-9 ||
                 q[1] > pattern.sheet_height - margin + 1e-9;
    }
    cut_lines.push_back(polygon);
  }
  for(std::size_t i = 0; i < cut_lines.size(); ++i)
    for(std::size_t j = 0; j < i; ++j)
      meeting += pattern.pieces[i].sheet == pattern.pieces[j].sheet &&
                 developable_test::polygons_meet(cut_lines[i], cut_lines[j]);
  DA_CHECK_MSG(outside == 0 && meeting == 0, outside << " cut line vertices outside the sheets' margin, " << meeting
                                                     << " pairs of pieces that meet");
}

void test_assembly_order(const Pieces& p, const PMP::Cut_pattern& pattern)
{
  section("the pieces are numbered in an order to assemble them, the map writes the same numbers");
  const std::size_t n = pattern.pieces.size();
  std::map<std::size_t, std::size_t> number_of_patch;
  std::set<std::size_t> numbers;
  double largest_area = 0;
  std::size_t largest = 0, first_text_is_number = 0;
  for(const PMP::Cut_pattern_piece& piece : pattern.pieces)
  {
    number_of_patch[piece.patch] = piece.number;
    numbers.insert(piece.number);
    if(piece.area_3d > largest_area)
    {
      largest_area = piece.area_3d;
      largest = piece.number;
    }
    first_text_is_number += !piece.labels.empty() && piece.labels.front().text == std::to_string(piece.number);
  }
  DA_CHECK_MSG(n > 10 && numbers.size() == n && *numbers.begin() == 1 && *numbers.rbegin() == n,
               n << " pieces numbered 1 to " << (numbers.empty() ? 0 : *numbers.rbegin()));
  DA_CHECK_EQ(first_text_is_number, n);
  DA_CHECK_EQ(largest, std::size_t(1));
  // Each piece after the first shares an edge with one numbered before it (the sphere is connected).
  std::map<std::size_t, std::size_t> smallest_neighbour;
  for(auto e : edges(p.mesh))
  {
    const auto h = halfedge(e, p.mesh);
    if(is_border_edge(h, p.mesh))
      continue;
    const std::size_t a = number_of_patch[std::size_t(p.patch[face(h, p.mesh)])];
    const std::size_t b = number_of_patch[std::size_t(p.patch[face(opposite(h, p.mesh), p.mesh)])];
    if(a == b)
      continue;
    for(const auto& pair : { std::make_pair(a, b), std::make_pair(b, a) })
      if(!smallest_neighbour.count(pair.first) || pair.second < smallest_neighbour[pair.first])
        smallest_neighbour[pair.first] = pair.second;
  }
  std::size_t joined = 0;
  for(std::size_t k = 2; k <= n; ++k)
    joined += smallest_neighbour.count(k) && smallest_neighbour[k] < k;
  DA_CHECK_MSG(joined == n - 1, joined << " of " << n - 1 << " pieces after the first share a seam with a piece before them");

  const PMP::Assembly_map_result map =
    PMP::write_assembly_map("in_memory_map.svg", p.mesh, p.patch, PMP::parameters::edge_is_constrained_map(p.seam));
  DA_CHECK_MSG(bool(map), map.message);
  std::size_t same = 0;
  for(const auto& entry : number_of_patch)
    same += entry.first < map.piece_numbers.size() && map.piece_numbers[entry.first] == entry.second;
  DA_CHECK_MSG(same == n, same << " of " << n << " pieces carry the same number on the pattern and the map");
}

void test_edited_and_invalid_patterns(const PMP::Cut_pattern& pattern)
{
  section("an edited pattern is written; one that cannot be written is refused, with no file");
  PMP::Cut_pattern edited = pattern;
  edited.pieces.front().labels.front().text = "1 <&> \"one\"";
  const PMP::Cut_pattern_result written = PMP::write_cut_pattern("edited.svg", edited);
  DA_CHECK_MSG(bool(written), written.message);
  const std::string command = python + " " + svg_script + " edited.svg > edited.svg.json";
  DA_CHECK_MSG(std::system(command.c_str()) == 0, "Python's XML parser reads the edited SVG");
  DA_CHECK_MSG(file_bytes("edited.svg.json").find("1 <&> \\\"one\\\"") != std::string::npos,
               "the edited text is read back as written");

  auto refused = [&](const PMP::Cut_pattern& bad, const std::string& filename, const std::string& why) {
    std::remove(filename.c_str());
    const PMP::Cut_pattern_result r = PMP::write_cut_pattern(filename, bad);
    DA_CHECK_MSG(!r && r.status == PMP::Cut_pattern_status::INVALID_PARAMETER && !r.message.empty() &&
                   !file_exists(filename),
                 why << ": refused (" << r.message << ") with no file");
  };
  refused(PMP::Cut_pattern(), "refused.svg", "an empty pattern");
  PMP::Cut_pattern bad = pattern;
  bad.unit = "furlong";
  refused(bad, "refused.svg", "an unknown unit");
  bad = pattern;
  bad.pieces.back().sheet = bad.number_of_sheets;
  refused(bad, "refused.dxf", "a piece on a missing sheet");
  bad = pattern;
  bad.pieces.front().cut_line[1][0] = std::numeric_limits<double>::quiet_NaN();
  refused(bad, "refused.svg", "a NaN coordinate");
  bad = pattern;
  bad.pieces.front().labels.front().height = 0;
  refused(bad, "refused.svg", "a text of height 0");
  bad = pattern;
  bad.number_of_sheets = std::size_t(1) << 40;
  refused(bad, "refused.svg", "more sheets than pieces");
  bad = pattern;
  bad.sheet_width = std::numeric_limits<double>::infinity();
  refused(bad, "refused.svg", "an infinite sheet");
  bad = pattern;
  bad.pieces.front().outline.resize(2);
  refused(bad, "refused.svg", "an outline of 2 points");
  refused(pattern, "refused.png", "an unknown extension");
  std::remove("refused_page.svg");
  const PMP::Cut_pattern_result page = PMP::write_cut_pattern(
    "refused_page.svg", pattern, PMP::parameters::pdf_page(static_cast<PMP::Cut_pattern_pdf_page>(7)));
  DA_CHECK_MSG(!page && page.status == PMP::Cut_pattern_status::INVALID_PARAMETER && !file_exists("refused_page.svg"),
               "pdf_page out of its values: " << page.message);
}

} // namespace

int main(int argc, char* argv[])
{
  if(argc < 3)
  {
    std::cerr << "usage: test_cut_pattern_in_memory PYTHON READ_SVG_SCRIPT\n";
    return 2;
  }
  python = argv[1];
  svg_script = argv[2];
  const Pieces p = sphere_pieces();
  PMP::Cut_pattern pattern;
  const PMP::Cut_pattern_result made = PMP::make_cut_pattern(p.mesh, p.patch, p.uv, pattern, pattern_parameters(p));
  DA_CHECK_MSG(bool(made) && made.number_of_pieces == pattern.pieces.size() && pattern.unit == "cm" &&
                 pattern.number_of_sheets == made.number_of_sheets && made.number_of_sheets > 1,
               "made: " << made.message << ", " << pattern.pieces.size() << " pieces on " << pattern.number_of_sheets
                        << " sheets");
  PMP::Cut_pattern untouched = pattern;
  const PMP::Cut_pattern_result refused = PMP::make_cut_pattern(p.mesh, p.patch, p.uv, untouched,
                                                                PMP::parameters::sheet_width(0.1).sheet_height(0.1));
  DA_CHECK_MSG(!refused && refused.status == PMP::Cut_pattern_status::PIECE_TOO_LARGE && untouched.pieces.empty(),
               "a sheet smaller than a piece: refused, the pattern left empty (" << refused.message << ")");
  if(!pattern.pieces.empty())
  {
    test_writers_on_the_pattern(p, pattern, made);
    test_placement(p, pattern);
    test_assembly_order(p, pattern);
    test_edited_and_invalid_patterns(pattern);
  }
  return exit_code();
}
