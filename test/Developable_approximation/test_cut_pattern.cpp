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

#include <CGAL/Polygon_mesh_processing/merge_developable_patches.h>
#include <CGAL/Polygon_mesh_processing/segment_developable_patches.h>
#include <CGAL/Polygon_mesh_processing/unfold_developable_patches.h>
#include <CGAL/Polygon_mesh_processing/write_cut_pattern.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_2.h>
#include <CGAL/Polygon_2_algorithms.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

namespace {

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

bool file_exists(const std::string& name) { return std::ifstream(name).good(); }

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
    numbers = numbers && count[std::to_string(piece.patch)] >= 1;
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

// Whether two simple polygons share a point, with exact predicates: an edge of one crosses or
// touches an edge of the other, or one lies inside the other.
template <typename K>
bool polygons_intersect(const CGAL::Polygon_2<K>& a, const CGAL::Polygon_2<K>& b)
{
  for(auto e = a.edges_begin(); e != a.edges_end(); ++e)
    for(auto f = b.edges_begin(); f != b.edges_end(); ++f)
      if(CGAL::do_intersect(*e, *f))
        return true;
  return a.bounded_side(b[0]) != CGAL::ON_UNBOUNDED_SIDE || b.bounded_side(a[0]) != CGAL::ON_UNBOUNDED_SIDE;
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
        if(pattern.pieces[i].sheet == pattern.pieces[j].sheet && CGAL::do_overlap(polygons[i].bbox(), polygons[j].bbox()) &&
           polygons_intersect(polygons[i], polygons[j]))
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
  return exit_code();
}
