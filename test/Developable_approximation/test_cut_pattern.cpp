// Tests of write_cut_pattern(): the files are read back by real readers, not by our writer: the
// DXF by ezdxf (python3-ezdxf), the SVG parsed by Python's XML parser and rendered by rsvg-convert
// (librsvg2-bin). The pieces are those of segment_developable_patches() and
// unfold_developable_patches() on generated meshes.
//
// Checked: one closed outline per piece; each outline's area is its 3D piece's area within the
// piece's strain bound; the SVG renders to a non-blank image; every piece number is written and
// every seam code twice; the allowance and the tabs grow each cut line and keep it simple; nested
// pieces do not overlap (CGAL's exact predicates on their edges) and lie inside their sheets; an
// existing file is replaced; bad input (parameters out of range, in mesh units or once converted to
// the file's unit, invalid meshes, patch ids out of range, pieces that are not disks, a sheet
// smaller than a piece) is refused with its status and no file. Folds: a cube merged into one net
// (merge_developable_patches()) has its 5 folded edges, and only those, on the MOUNTAIN layer of
// both files, at their length, each fold line with "90°" beside it; none above its fold angle.
//
// Usage: test_cut_pattern PYTHON READ_DXF_SCRIPT READ_SVG_SCRIPT (PYTHON: Debian's, with ezdxf)

#include "developable_test_meshes.h"
#include "developable_test_files.h"
#include "polygons_meet.h"

#include <CGAL/Polygon_mesh_processing/merge_developable_patches.h>
#include <CGAL/Polygon_mesh_processing/segment_developable_patches.h>
#include <CGAL/Polygon_mesh_processing/unfold_developable_patches.h>
#include <CGAL/Polygon_mesh_processing/write_cut_pattern.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_2.h>
#include <CGAL/Polygon_2_algorithms.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <array>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

namespace {

using developable_test::file_exists;
typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
typedef Kernel::Point_3 Point;
typedef CGAL::Surface_mesh<Point> Mesh;
namespace PMP = CGAL::Polygon_mesh_processing;
namespace CP = PMP::internal::Cut_pattern;

std::string python, dxf_script, svg_script;

struct Pieces
{
  Mesh mesh;
  Mesh::Property_map<Mesh::Face_index, int> patch;
  Mesh::Property_map<Mesh::Edge_index, bool> seam;
  Mesh::Property_map<Mesh::Halfedge_index, Kernel::Point_2> uv;
  PMP::Developable_patches_result flat;
};

Pieces cut(const Mesh& input, double strain)
{
  Pieces p;
  p.mesh = input;
  p.patch = p.mesh.add_property_map<Mesh::Face_index, int>("f:patch", 0).first;
  p.seam = p.mesh.add_property_map<Mesh::Edge_index, bool>("e:seam", false).first;
  p.uv = p.mesh.add_property_map<Mesh::Halfedge_index, Kernel::Point_2>("h:uv").first;
  PMP::segment_developable_patches(p.mesh, p.patch, p.seam, PMP::parameters::maximum_edge_strain(strain));
  p.flat = PMP::unfold_developable_patches(p.mesh, p.patch, p.uv,
                                           PMP::parameters::maximum_edge_strain(strain).edge_is_constrained_map(p.seam));
  return p;
}

std::string run_reader(const std::string& script, const std::string& file)
{
  const std::string json = file + ".json";
  const std::string command = python + " " + script + " " + file + " > " + json;
  if(std::system(command.c_str()) != 0)
    return "";
  std::ifstream in(json);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<double> outline_areas(const std::string& json)
{
  std::vector<double> areas;
  const std::regex area("\"area\": (-?[0-9.eE+-]+)");
  for(auto it = std::sregex_iterator(json.begin(), json.end(), area); it != std::sregex_iterator(); ++it)
    areas.push_back(std::stod((*it)[1]));
  return areas;
}

std::vector<std::string> labels_of(const std::string& json)
{
  std::vector<std::string> labels;
  const std::size_t start = json.find("\"labels\": [");
  if(start == std::string::npos)
    return labels;
  const std::string list = json.substr(start, json.find(']', start) - start);
  const std::regex text("\"([^\"]*)\"");
  for(auto it = std::sregex_iterator(list.begin(), list.end(), text); it != std::sregex_iterator(); ++it)
    if((*it)[1] != "labels")
      labels.push_back((*it)[1]);
  return labels;
}

// Every piece number once, every seam code exactly twice.
using developable_test::section;
using developable_test::exit_code;
using developable_test::make_icosphere;
using developable_test::to_surface_mesh;
using developable_test::make_cube;

void check_labels(const std::vector<std::string>& labels, const PMP::Cut_pattern_result& r, const std::string& what)
{
  std::map<std::string, int> count;
  for(const std::string& l : labels)
    ++count[l];
  bool numbers = true, codes = true;
  for(const auto& piece : r.pieces)
    numbers = numbers && count[std::to_string(piece.number)] >= 1;
  std::size_t code_count = 0;
  for(const auto& entry : count)
    if(!entry.first.empty() && std::isalpha(static_cast<unsigned char>(entry.first[0])))
    {
      ++code_count;
      codes = codes && entry.second == 2;
    }
  DA_CHECK_MSG(numbers, what + ": every piece number is written");
  DA_CHECK_MSG(codes && code_count == r.number_of_seam_marks,
        what + ": " + std::to_string(code_count) + " seam codes, each on the two pieces of its seam (" +
          std::to_string(r.number_of_seam_marks) + " marks)");
}

// Flat outline areas read back from a file against the 3D areas: matched by size, each within the
// area change that the strain bound allows ((1 + eps)^2 - 1).
void check_areas_against_3d(std::vector<double> read, const PMP::Cut_pattern_result& r, double strain,
                            double unit_scale, const std::string& what)
{
  std::vector<double> expected;
  for(const auto& piece : r.pieces)
    expected.push_back(piece.area_3d);
  for(double& a : read)
    a = std::abs(a) * unit_scale * unit_scale;
  std::sort(read.begin(), read.end());
  std::sort(expected.begin(), expected.end());
  double worst = 0;
  for(std::size_t i = 0; i < read.size() && i < expected.size(); ++i)
    worst = (std::max)(worst, std::abs(read[i] / expected[i] - 1));
  DA_CHECK_MSG(read.size() == r.number_of_pieces, what + ": " + std::to_string(read.size()) + " closed outlines for " +
                                              std::to_string(r.number_of_pieces) + " pieces");
  DA_CHECK_MSG(worst <= 2 * strain + strain * strain + 1e-9,
        what + ": each outline's area is its piece's 3D area within the strain bound (worst " + std::to_string(worst) + ")");
}

void test_svg_at_true_scale()
{
  section("SVG, read back and rendered");
  const double strain = 0.01;
  Pieces p = cut(to_surface_mesh<Point>(make_icosphere(3)), strain);
  // The sphere in centimetres: the file is in cm, areas read back in cm^2.
  const PMP::Cut_pattern_result r =
    PMP::write_cut_pattern("pattern_sphere.svg", p.mesh, p.patch, p.uv,
                           PMP::parameters::length_unit_in_millimeters(10).edge_is_constrained_map(p.seam));
  DA_CHECK_MSG(bool(r), "written: " + r.message);
  DA_CHECK_MSG(r.number_of_pieces == p.flat.number_of_patches && r.number_of_pieces > 20,
        std::to_string(r.number_of_pieces) + " pieces");
  DA_CHECK_MSG(r.unit == "cm" && r.number_of_sheets == 1, "unit " + r.unit + ", one sheet sized to the pieces");
  const std::string json = run_reader(svg_script, "pattern_sphere.svg");
  DA_CHECK_MSG(!json.empty(), "read_svg_pattern.py parsed and rendered the file");
  DA_CHECK_MSG(json.find("\"unit\": \"mm\"") != std::string::npos, "the document is in mm (SVG's view box is in mm)");
  DA_CHECK_MSG(json.find("\"rendered_blank\": false") != std::string::npos, "rsvg-convert renders a non-blank image");
  check_areas_against_3d(outline_areas(json), r, strain, 0.1, "SVG"); // mm^2 read, cm^2 expected
  check_labels(labels_of(json), r, "SVG");
}

void test_dxf_with_allowance_on_sheets()
{
  section("DXF with a seam allowance, nested on sheets, read back by ezdxf");
  const double strain = 0.01;
  Pieces p = cut(to_surface_mesh<Point>(make_icosphere(3)), strain);
  // The unit sphere as a part 2 m across, in mm: scale the mesh.
  for(auto v : vertices(p.mesh))
    p.mesh.point(v) = Point(1000 * p.mesh.point(v).x(), 1000 * p.mesh.point(v).y(), 1000 * p.mesh.point(v).z());
  for(auto h : halfedges(p.mesh))
    p.uv[h] = Kernel::Point_2(1000 * p.uv[h].x(), 1000 * p.uv[h].y());
  const PMP::Cut_pattern_result r =
    PMP::write_cut_pattern("pattern_sphere.dxf", p.mesh, p.patch, p.uv,
                           PMP::parameters::sheet_width(2000).sheet_height(1500).seam_allowance(15).edge_is_constrained_map(p.seam));
  DA_CHECK_MSG(bool(r), "written: " + r.message);
  DA_CHECK_MSG(r.number_of_sheets >= 2, std::to_string(r.number_of_sheets) + " sheets of 2000 x 1500 mm");
  const std::string json = run_reader(dxf_script, "pattern_sphere.dxf");
  DA_CHECK_MSG(!json.empty(), "read_dxf_pattern.py (ezdxf, with its auditor) read the file");
  DA_CHECK_MSG(json.find("\"units\": 4") != std::string::npos, "$INSUNITS is millimetres");
  std::vector<double> read = outline_areas(json);
  DA_CHECK_MSG(read.size() == r.number_of_pieces, std::to_string(read.size()) + " closed cut outlines for " +
                                             std::to_string(r.number_of_pieces) + " pieces");
  // The cut lines are the outlines grown by 15 mm: each encloses at least its piece plus a
  // 15 mm band along part of its border, and the file holds exactly the areas reported.
  std::vector<double> reported;
  bool grown = true;
  for(const auto& piece : r.pieces)
  {
    reported.push_back(piece.cut_area);
    grown = grown && piece.cut_area > piece.flat_area;
  }
  for(double& a : read)
    a = std::abs(a);
  std::sort(read.begin(), read.end());
  std::sort(reported.begin(), reported.end());
  double worst = 0;
  for(std::size_t i = 0; i < read.size() && i < reported.size(); ++i)
    worst = (std::max)(worst, std::abs(read[i] / reported[i] - 1));
  DA_CHECK_MSG(grown, "every cut line encloses more than its piece");
  DA_CHECK_MSG(worst < 1e-6, "the areas read back are the reported cut areas (worst relative difference " + std::to_string(worst) + ")");
  DA_CHECK_MSG(r.material_utilisation > 0.2 && r.material_utilisation < 1,
        "material used " + std::to_string(r.material_utilisation));
  check_labels(labels_of(json), r, "DXF");
}

// Exact test of the nesting on the pattern as the writers get it.
void test_nesting_has_no_overlap()
{
  section("nesting: no overlap, inside the sheets (exact predicates)");
  typedef Kernel EK;
  Pieces p = cut(to_surface_mesh<Point>(make_icosphere(3)), 0.005);
  std::vector<CP::Flat_piece> pieces;
  PMP::Cut_pattern_result extracted;
  DA_CHECK(CP::extract_flat_pieces(p.mesh, p.patch, p.uv, p.seam, p.mesh.points(), Kernel(), 100., 30., pieces, extracted));
  for(double tab : { 0., 4. })
  {
    CP::Pattern_options options;
    options.unit = "mm";
    options.sheet_width = 210;
    options.sheet_height = 297;
    options.glue_tab_width = tab;
    options.piece_spacing = 1;
    CP::Pattern pattern;
    PMP::Cut_pattern_result r;
    DA_CHECK_MSG(CP::assemble_pattern(pieces, options, pattern, r), "assembled on A4 sheets" + std::string(tab > 0 ? " with tabs" : ""));
    std::vector<CGAL::Polygon_2<EK> > polygons;
    bool inside = true, simple = true;
    for(const CP::Pattern_piece& piece : pattern.pieces)
    {
      CGAL::Polygon_2<EK> polygon;
      for(const auto& q : piece.cut_line)
      {
        polygon.push_back(EK::Point_2(q[0], q[1]));
        const bool in = q[0] >= 0 && q[0] <= 210 && q[1] >= 0 && q[1] <= 297;
        if(!in && inside)
          std::cout << "  outside: " << q[0] << " " << q[1] << "\n";
        inside = inside && in;
      }
      simple = simple && polygon.is_simple();
      polygons.push_back(polygon);
    }
    std::size_t overlaps = 0;
    for(std::size_t i = 0; i < polygons.size(); ++i)
      for(std::size_t j = i + 1; j < polygons.size(); ++j)
        if(pattern.pieces[i].sheet == pattern.pieces[j].sheet && developable_test::polygons_meet(polygons[i], polygons[j]))
          ++overlaps;
    DA_CHECK_MSG(simple, "every cut line is a simple polygon");
    DA_CHECK_MSG(inside, "every piece lies inside its sheet");
    DA_CHECK_MSG(overlaps == 0, std::to_string(overlaps) + " overlapping pairs on " + std::to_string(r.number_of_sheets) + " sheets");
    if(tab > 0)
    {
      std::size_t tabbed = 0;
      for(const auto& piece : r.pieces)
        tabbed += piece.number_of_tabs > 0 && piece.cut_area > piece.flat_area;
      DA_CHECK_MSG(r.number_of_tabs >= r.number_of_seam_marks * 9 / 10,
            std::to_string(r.number_of_tabs) + " tabs for " + std::to_string(r.number_of_seam_marks) + " seams");
      DA_CHECK_MSG(tabbed > 0, "pieces with tabs take more material than their outline");
    }
  }
}

// Both writers replace an existing file, and leave no temporary file behind.
void test_existing_file_is_replaced()
{
  section("an existing file is replaced, on every platform");
  Pieces p = cut(to_surface_mesh<Point>(make_icosphere(2)), 0.01);
  for(const std::string file : { "replaced.svg", "replaced.dxf" })
  {
    {
      std::ofstream old(file);
      old << "an older file, not a pattern\n";
    }
    const PMP::Cut_pattern_result r = PMP::write_cut_pattern(file, p.mesh, p.patch, p.uv,
                                                             PMP::parameters::edge_is_constrained_map(p.seam));
    std::ifstream in(file);
    std::string first_line;
    std::getline(in, first_line);
    DA_CHECK_MSG(bool(r) && first_line.find("older") == std::string::npos && !file_exists(file + ".part"),
                 file + ": " + r.message + " (first line: " + first_line + ")");
    std::remove(file.c_str());
  }
}

void test_refusals()
{
  section("refusals: a status, and no file");
  Pieces p = cut(to_surface_mesh<Point>(make_icosphere(2)), 0.01);
  auto refused = [&](const std::string& file, const PMP::Cut_pattern_result& r, PMP::Cut_pattern_status status,
                     const std::string& what) {
    DA_CHECK_MSG(r.status == status && !r.message.empty() && !file_exists(file) && !file_exists(file + ".part"),
          what + ": \"" + r.message + "\"");
  };
  std::remove("refused.svg");
  refused("refused.svg", PMP::write_cut_pattern("refused.svg", p.mesh, p.patch, p.uv,
                                                PMP::parameters::sheet_width(0.05).sheet_height(0.05).edge_is_constrained_map(p.seam)),
          PMP::Cut_pattern_status::PIECE_TOO_LARGE, "a sheet smaller than a piece");
  const PMP::Cut_pattern_result small = PMP::write_cut_pattern("refused.svg", p.mesh, p.patch, p.uv,
                                                               PMP::parameters::sheet_width(0.05).sheet_height(0.05));
  DA_CHECK_MSG(small.message.find("piece ") != std::string::npos && small.message.find(" x ") != std::string::npos,
        "the message names the piece and its size");
  refused("refused.svg", PMP::write_cut_pattern("refused.svg", p.mesh, p.patch, p.uv, PMP::parameters::length_unit_in_millimeters(0)),
          PMP::Cut_pattern_status::INVALID_PARAMETER, "a unit of 0");
  refused("refused.svg", PMP::write_cut_pattern("refused.svg", p.mesh, p.patch, p.uv, PMP::parameters::sheet_width(-1).sheet_height(1)),
          PMP::Cut_pattern_status::INVALID_PARAMETER, "a negative sheet size");
  // -1 (once the library's mark of "not given") is refused as any other negative size.
  refused("refused.svg", PMP::write_cut_pattern("refused.svg", p.mesh, p.patch, p.uv, PMP::parameters::piece_spacing(-1)),
          PMP::Cut_pattern_status::INVALID_PARAMETER, "a spacing of -1");
  refused("refused.svg", PMP::write_cut_pattern("refused.svg", p.mesh, p.patch, p.uv, PMP::parameters::sheet_margin(-1)),
          PMP::Cut_pattern_status::INVALID_PARAMETER, "a margin of -1");
  refused("refused.svg", PMP::write_cut_pattern("refused.svg", p.mesh, p.patch, p.uv, PMP::parameters::minimum_text_height(-1)),
          PMP::Cut_pattern_status::INVALID_PARAMETER, "a text height of -1");
  refused("refused.svg", PMP::write_cut_pattern("refused.svg", p.mesh, p.patch, p.uv, PMP::parameters::cut_line_tolerance(-1)),
          PMP::Cut_pattern_status::INVALID_PARAMETER, "a tolerance of -1");
  refused("refused.svg", PMP::write_cut_pattern("refused.svg", p.mesh, p.patch, p.uv, PMP::parameters::seam_allowance(0.01).glue_tab_width(0.01)),
          PMP::Cut_pattern_status::INVALID_PARAMETER, "an allowance and tabs");
  refused("refused.eps", PMP::write_cut_pattern("refused.eps", p.mesh, p.patch, p.uv), PMP::Cut_pattern_status::INVALID_PARAMETER,
          "an unknown extension");
  refused("no_such_folder/refused.svg", PMP::write_cut_pattern("no_such_folder/refused.svg", p.mesh, p.patch, p.uv),
          PMP::Cut_pattern_status::WRITE_FAILED, "an unwritable path (SVG)");
  refused("no_such_folder/refused.dxf", PMP::write_cut_pattern("no_such_folder/refused.dxf", p.mesh, p.patch, p.uv),
          PMP::Cut_pattern_status::WRITE_FAILED, "an unwritable path (DXF)");
  // A finite sheet that the unit makes infinite: refused before anything is scaled or nested.
  refused("refused.svg",
          PMP::write_cut_pattern("refused.svg", p.mesh, p.patch, p.uv,
                                 PMP::parameters::length_unit_in_millimeters(1e300).sheet_width(1e10).sheet_height(1e10)),
          PMP::Cut_pattern_status::INVALID_PARAMETER, "a sheet that is infinite in the file's unit");
  refused("refused.svg",
          PMP::write_cut_pattern("refused.svg", p.mesh, p.patch, p.uv,
                                 PMP::parameters::length_unit_in_millimeters(1e300).piece_spacing(1e10)),
          PMP::Cut_pattern_status::INVALID_PARAMETER, "a spacing that is infinite in the file's unit");
  {
    Mesh wrong_ids = p.mesh;
    auto ids = wrong_ids.add_property_map<Mesh::Face_index, int>("f:patch").first;
    ids[*faces(wrong_ids).begin()] = int(num_faces(wrong_ids));
    auto flat = wrong_ids.add_property_map<Mesh::Halfedge_index, Kernel::Point_2>("h:uv").first;
    refused("refused.svg", PMP::write_cut_pattern("refused.svg", wrong_ids, ids, flat),
            PMP::Cut_pattern_status::INVALID_PARAMETER, "a patch id out of range");
    Mesh with_nan = p.mesh;
    with_nan.point(*vertices(with_nan).begin()) = Point(std::nan(""), 0, 0);
    refused("refused.svg",
            PMP::write_cut_pattern("refused.svg", with_nan, with_nan.add_property_map<Mesh::Face_index, int>("f:patch").first,
                                   with_nan.add_property_map<Mesh::Halfedge_index, Kernel::Point_2>("h:uv").first),
            PMP::Cut_pattern_status::NON_FINITE_COORDINATES, "a NaN coordinate");
    Mesh broken = p.mesh;
    broken.set_next(*halfedges(broken).begin(), *halfedges(broken).begin());
    refused("refused.svg",
            PMP::write_cut_pattern("refused.svg", broken, broken.add_property_map<Mesh::Face_index, int>("f:patch").first,
                                   broken.add_property_map<Mesh::Halfedge_index, Kernel::Point_2>("h:uv").first),
            PMP::Cut_pattern_status::INVALID_MESH, "a broken halfedge structure");
  }
  {
    Mesh quads = developable_test::make_quad_mesh<Point>();
    auto ids = quads.add_property_map<Mesh::Face_index, int>("f:patch", 0).first;
    auto flat = quads.add_property_map<Mesh::Halfedge_index, Kernel::Point_2>("h:uv").first;
    refused("refused.svg", PMP::write_cut_pattern("refused.svg", quads, ids, flat),
            PMP::Cut_pattern_status::NOT_TRIANGLE_MESH, "quads");
  }
  Mesh empty;
  auto patch = empty.add_property_map<Mesh::Face_index, int>("f:patch", 0).first;
  auto uv = empty.add_property_map<Mesh::Halfedge_index, Kernel::Point_2>("h:uv").first;
  refused("refused.svg", PMP::write_cut_pattern("refused.svg", empty, patch, uv), PMP::Cut_pattern_status::EMPTY_MESH,
          "no piece");
  // A closed sphere as one patch has no outline: not a piece that can be cut.
  for(auto f : faces(p.mesh))
    p.patch[f] = 0;
  refused("refused.svg", PMP::write_cut_pattern("refused.svg", p.mesh, p.patch, p.uv), PMP::Cut_pattern_status::INVALID_PIECE,
          "a patch that is not a disk");
}

} // namespace

// {"lines": L, "segments": S, "length": X} of layer `kind` in the readers' JSON.
bool fold_figures(const std::string& json, const std::string& kind, std::size_t& lines, std::size_t& segments,
                  double& length)
{
  const std::regex figures("\"" + kind + "\": \\{\"lines\": ([0-9]+), \"segments\": ([0-9]+), \"length\": ([0-9.eE+-]+)\\}");
  std::smatch match;
  if(!std::regex_search(json, match, figures))
    return false;
  lines = std::stoul(match[1]);
  segments = std::stoul(match[2]);
  length = std::stod(match[3]);
  return true;
}

void test_fold_lines()
{
  section("fold lines: a cube's net, its 5 folds mountain at 90 degrees, read back from SVG and DXF");
  Mesh m = make_cube<Point>(1.);
  auto patch = m.add_property_map<Mesh::Face_index, std::size_t>("f:patch", 0).first;
  auto seam = m.add_property_map<Mesh::Edge_index, bool>("e:seam", false).first;
  auto uv = m.add_property_map<Mesh::Halfedge_index, Kernel::Point_2>("h:uv").first;
  PMP::segment_developable_patches(m, patch, seam, PMP::parameters::sharp_edge_angle(30));
  const PMP::Developable_merging_result merged =
    PMP::merge_developable_patches(m, patch, seam, PMP::parameters::sharp_edge_angle(30));
  DA_CHECK(bool(merged));
  DA_CHECK_EQ(merged.patches.number_of_patches, std::size_t(1));
  DA_CHECK_EQ(merged.patches.number_of_fold_edges, std::size_t(5));
  DA_CHECK(bool(PMP::unfold_developable_patches(m, patch, uv, PMP::parameters::edge_is_constrained_map(seam))));
  for(const std::string file : { "pattern_cube.svg", "pattern_cube.dxf" })
  {
    // 1 mesh unit = 100 mm: each fold is 100 mm long in the file.
    const PMP::Cut_pattern_result r = PMP::write_cut_pattern(
      file, m, patch, uv, PMP::parameters::length_unit_in_millimeters(100).edge_is_constrained_map(seam));
    DA_CHECK_MSG(bool(r), file + " written: " + r.message);
    std::cout << "  " << file << ": " << r.number_of_mountain_fold_lines << " mountain, "
              << r.number_of_valley_fold_lines << " valley fold lines\n";
    DA_CHECK(r.number_of_mountain_fold_lines >= 1 && r.number_of_mountain_fold_lines <= 5);
    DA_CHECK_EQ(r.number_of_valley_fold_lines, std::size_t(0));
    DA_CHECK_EQ(r.pieces.at(0).number_of_mountain_fold_lines, r.number_of_mountain_fold_lines);
    const std::string json = run_reader(file.back() == 'g' ? svg_script : dxf_script, file);
    DA_CHECK_MSG(!json.empty(), "read back: " + file);
    std::size_t lines = 0, segments = 0;
    double length = 0;
    DA_CHECK(fold_figures(json, "MOUNTAIN", lines, segments, length));
    DA_CHECK_EQ(lines, r.number_of_mountain_fold_lines);
    DA_CHECK_EQ(segments, std::size_t(5)); // one segment per folded edge
    DA_CHECK_LE(std::abs(length - 500), 1e-6);
    DA_CHECK(fold_figures(json, "VALLEY", lines, segments, length));
    DA_CHECK_EQ(lines, std::size_t(0));
    std::size_t angle_labels = 0;
    for(const std::string& label : labels_of(json))
      angle_labels += label == "90\\u00b0";
    DA_CHECK_EQ(angle_labels, r.number_of_mountain_fold_lines);
  }
  // A fold angle above the cube's: no fold line; out of range: refused, no file.
  const PMP::Cut_pattern_result blunt = PMP::write_cut_pattern(
    "pattern_cube_blunt.svg", m, patch, uv, PMP::parameters::fold_angle(100).edge_is_constrained_map(seam));
  DA_CHECK(bool(blunt) && blunt.number_of_mountain_fold_lines == 0 && blunt.number_of_valley_fold_lines == 0);
  std::remove("pattern_cube_bad.svg");
  const PMP::Cut_pattern_result bad = PMP::write_cut_pattern(
    "pattern_cube_bad.svg", m, patch, uv, PMP::parameters::fold_angle(0).edge_is_constrained_map(seam));
  DA_CHECK(bad.status == PMP::Cut_pattern_status::INVALID_PARAMETER && !file_exists("pattern_cube_bad.svg"));
  std::cout << "  fold_angle 0: " << bad.message << "\n";
}


typedef std::vector<std::array<double, 2> > Points;

Points points_of(const nlohmann::json& list)
{
  Points points;
  for(const auto& p : list)
    points.push_back({ { p[0].get<double>(), p[1].get<double>() } });
  return points;
}

double distance_to_segment(const std::array<double, 2>& p, const std::array<double, 2>& a, const std::array<double, 2>& b)
{
  const double dx = b[0] - a[0], dy = b[1] - a[1], l2 = dx * dx + dy * dy;
  const double t = l2 > 0 ? (std::max)(0., (std::min)(1., ((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / l2)) : 0.;
  return std::hypot(p[0] - a[0] - t * dx, p[1] - a[1] - t * dy);
}

double distance_to_polylines(const std::array<double, 2>& p, const std::vector<Points>& lines)
{
  double nearest = 1e300;
  for(const Points& line : lines)
    for(std::size_t i = 0; i + 1 < line.size(); ++i)
      nearest = (std::min)(nearest, distance_to_segment(p, line[i], line[i + 1]));
  return nearest;
}

// The box of a text as the manual states it: one cap height per character plus 0.2 wide, 1.6
// tall, centred on its alignment point, turned by its rotation.
CGAL::Polygon_2<Kernel> text_box_of(const nlohmann::json& text)
{
  const std::string s = text["text"];
  std::size_t characters = 0;
  for(unsigned char c : s)
    characters += (c & 0xC0) != 0x80;
  const double h = text["height"], angle = text["angle"].get<double>() * CGAL_PI / 180;
  const double w = h * double(characters) + 0.2 * h, t = 1.6 * h;
  const double ux = std::cos(angle), uy = std::sin(angle), x = text["x"], y = text["y"];
  CGAL::Polygon_2<Kernel> box;
  for(const auto& corner : { std::make_pair(-1., -1.), std::make_pair(1., -1.), std::make_pair(1., 1.), std::make_pair(-1., 1.) })
    box.push_back(Kernel::Point_2(x + corner.first * w / 2 * ux - corner.second * t / 2 * uy,
                                  y + corner.first * w / 2 * uy + corner.second * t / 2 * ux));
  return box;
}

bool box_crosses(const CGAL::Polygon_2<Kernel>& box, const std::vector<Points>& lines)
{
  const CGAL::Bbox_2 b = box.bbox();
  for(const Points& line : lines)
    for(std::size_t i = 0; i + 1 < line.size(); ++i)
    {
      const Kernel::Segment_2 s(Kernel::Point_2(line[i][0], line[i][1]), Kernel::Point_2(line[i + 1][0], line[i + 1][1]));
      if(!CGAL::do_overlap(b, s.bbox()))
        continue;
      for(auto e = box.edges_begin(); e != box.edges_end(); ++e)
        if(CGAL::do_intersect(*e, s))
          return true;
    }
  return false;
}

// The shop details, read back with ezdxf: the round allowance's reach, the sheet's margin, texts
// at least the minimum height, none overlapping another or crossing a cut line or an outline.
void test_marks_allowance_and_margin()
{
  section("readable marks, round allowance within 1.005 of itself, margin to the sheet's edge (ezdxf)");
  Pieces p = cut(to_surface_mesh<Point>(make_icosphere(3)), 0.005);
  for(auto v : vertices(p.mesh)) // a sphere 300 mm across, in mm
    p.mesh.point(v) = Point(150 * p.mesh.point(v).x(), 150 * p.mesh.point(v).y(), 150 * p.mesh.point(v).z());
  for(auto h : halfedges(p.mesh))
    p.uv[h] = Kernel::Point_2(150 * p.uv[h].x(), 150 * p.uv[h].y());
  const double allowance = 3, margin = 8;
  const PMP::Cut_pattern_result r = PMP::write_cut_pattern(
    "pattern_marks.dxf", p.mesh, p.patch, p.uv,
    PMP::parameters::sheet_width(600).sheet_height(400).seam_allowance(allowance).sheet_margin(margin).edge_is_constrained_map(p.seam));
  DA_CHECK_MSG(bool(r), "written: " + r.message);
  const std::string read = run_reader(dxf_script, "pattern_marks.dxf");
  DA_CHECK_MSG(!read.empty(), "read_dxf_pattern.py (ezdxf, with its auditor) read the file");
  if(read.empty())
    return;
  const nlohmann::json json = nlohmann::json::parse(read);
  std::vector<Points> cuts, outlines, lines;
  for(const auto& c : json["cut_polygons"])
  {
    cuts.push_back(points_of(c));
    cuts.back().push_back(cuts.back().front());
  }
  for(const auto& f : json["fold_polylines"])
    outlines.push_back(points_of(f));
  lines = cuts;
  lines.insert(lines.end(), outlines.begin(), outlines.end());
  DA_CHECK_MSG(cuts.size() == r.number_of_pieces && outlines.size() == r.number_of_pieces,
               std::to_string(cuts.size()) + " cut lines and " + std::to_string(outlines.size()) + " seam lines for " +
                 std::to_string(r.number_of_pieces) + " pieces");

  // The allowance: every vertex of a cut line (and the middle of every side) is at least the
  // allowance and at most 1.005 allowances from the nearest outline.
  double nearest = 1e300, farthest = 0;
  for(const Points& cut_line : cuts)
    for(std::size_t i = 0; i + 1 < cut_line.size(); ++i)
    {
      const std::array<double, 2> middle = { { (cut_line[i][0] + cut_line[i + 1][0]) / 2, (cut_line[i][1] + cut_line[i + 1][1]) / 2 } };
      const double at_vertex = distance_to_polylines(cut_line[i], outlines);
      farthest = (std::max)(farthest, at_vertex);
      nearest = (std::min)({ nearest, at_vertex, distance_to_polylines(middle, outlines) });
    }
  DA_CHECK_MSG(nearest >= allowance * (1 - 1e-6) && farthest <= 1.005 * allowance * (1 + 1e-6),
               "the cut lines lie " + std::to_string(nearest) + " to " + std::to_string(farthest) +
                 " mm from the outlines (allowance 3 mm, bound 3.015 mm)");

  // The margin: every cut line vertex at least `margin` inside its sheet.
  double closest_to_edge = 1e300;
  for(const Points& cut_line : cuts)
    for(const auto& q : cut_line)
      for(const auto& sheet : json["sheets"])
        if(q[0] >= sheet["x0"].get<double>() && q[0] <= sheet["x1"].get<double>())
          closest_to_edge = (std::min)({ closest_to_edge, q[0] - sheet["x0"].get<double>(), sheet["x1"].get<double>() - q[0],
                                         q[1] - sheet["y0"].get<double>(), sheet["y1"].get<double>() - q[1] });
  DA_CHECK_MSG(closest_to_edge >= margin * (1 - 1e-6),
               "the nearest cut line is " + std::to_string(closest_to_edge) + " mm from a sheet's edge (margin 8 mm)");

  // The texts: none under 2 mm (the default), numbers at most 10 mm; no two boxes meet, none
  // crosses a cut line or an outline.
  double smallest = 1e300, largest_number = 0;
  std::vector<CGAL::Polygon_2<Kernel> > boxes;
  std::size_t crossing = 0;
  for(const auto& text : json["texts"])
  {
    const double h = text["height"];
    smallest = (std::min)(smallest, h);
    if(std::isdigit(static_cast<unsigned char>(text["text"].get<std::string>()[0])) &&
       text["text"].get<std::string>().find("\xC2\xB0") == std::string::npos)
      largest_number = (std::max)(largest_number, h);
    boxes.push_back(text_box_of(text));
    crossing += box_crosses(boxes.back(), lines);
  }
  std::size_t overlapping = 0;
  for(std::size_t i = 0; i < boxes.size(); ++i)
    for(std::size_t j = i + 1; j < boxes.size(); ++j)
      overlapping += developable_test::polygons_meet(boxes[i], boxes[j]);
  DA_CHECK_MSG(smallest >= 2 - 1e-9 && std::abs(r.smallest_text_height - smallest) < 1e-9,
               "smallest text " + std::to_string(smallest) + " mm (reported " + std::to_string(r.smallest_text_height) +
                 ", minimum 2 mm)");
  DA_CHECK_MSG(largest_number <= 10 + 1e-9, "largest piece number " + std::to_string(largest_number) + " mm (at most 10 mm)");
  DA_CHECK_MSG(r.number_of_crowded_marks == 0, std::to_string(r.number_of_crowded_marks) + " crowded marks, " +
                                                 std::to_string(r.number_of_leaders) + " with leaders, of " +
                                                 std::to_string(boxes.size()) + " texts");
  DA_CHECK_MSG(overlapping == 0 && crossing == 0, std::to_string(overlapping) + " pairs of texts overlap, " +
                                                    std::to_string(crossing) + " texts cross a cut line or an outline");
  DA_CHECK_MSG(json["leaders"].size() == r.number_of_leaders,
               std::to_string(json["leaders"].size()) + " leader lines for " + std::to_string(r.number_of_leaders) + " moved texts");
  DA_CHECK_MSG(r.sheets_lower_bound >= 1 && r.sheets_lower_bound <= r.number_of_sheets &&
                 r.full_sheet_utilisation > 0 && r.full_sheet_utilisation <= 1,
               std::to_string(r.number_of_sheets) + " sheets, at least " + std::to_string(r.sheets_lower_bound) +
                 " by area, full sheets used " + std::to_string(r.full_sheet_utilisation));
  check_labels(labels_of(read), r, "DXF with marks");
}

// Without a sheet, the one sheet holds a long thin piece lying across its box (it was sized by
// the box's sides, which the turned piece exceeds).
void test_default_sheet_holds_a_thin_piece()
{
  section("the default sheet holds a long thin piece laid diagonally");
  Mesh strip;
  std::vector<Mesh::Vertex_index> side_a, side_b;
  const double length = 1000, width = 5;
  for(int i = 0; i <= 40; ++i)
  {
    const double t = length * i / 40 / std::sqrt(2.);
    side_a.push_back(strip.add_vertex(Point(t - width / 2 / std::sqrt(2.), t + width / 2 / std::sqrt(2.), 0)));
    side_b.push_back(strip.add_vertex(Point(t + width / 2 / std::sqrt(2.), t - width / 2 / std::sqrt(2.), 0)));
  }
  for(std::size_t i = 0; i + 1 < side_a.size(); ++i)
  {
    strip.add_face(side_b[i], side_b[i + 1], side_a[i + 1]);
    strip.add_face(side_b[i], side_a[i + 1], side_a[i]);
  }
  auto patch = strip.add_property_map<Mesh::Face_index, int>("f:patch", 0).first;
  auto uv = strip.add_property_map<Mesh::Halfedge_index, Kernel::Point_2>("h:uv").first;
  for(auto h : halfedges(strip))
    uv[h] = Kernel::Point_2(strip.point(target(h, strip)).x(), strip.point(target(h, strip)).y());
  const PMP::Cut_pattern_result r = PMP::write_cut_pattern("thin_piece.svg", strip, patch, uv);
  DA_CHECK_MSG(bool(r) && r.number_of_sheets == 1,
               "written on one sheet of " + std::to_string(r.sheet_width) + " mm: " + r.message);
}

int main(int argc, char* argv[])
{
  if(argc != 4)
  {
    std::cerr << "usage: test_cut_pattern PYTHON READ_DXF_SCRIPT READ_SVG_SCRIPT\n";
    return 2;
  }
  python = argv[1];
  dxf_script = argv[2];
  svg_script = argv[3];
  test_svg_at_true_scale();
  test_dxf_with_allowance_on_sheets();
  test_nesting_has_no_overlap();
  test_existing_file_is_replaced();
  test_refusals();
  test_fold_lines();
  test_marks_allowance_and_margin();
  test_default_sheet_holds_a_thin_piece();
  return exit_code();
}
