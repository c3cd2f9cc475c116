// Tests of write_assembly_map(): the page is rendered by rsvg-convert (librsvg2-bin), and read back
// (its views, faces, borders and numbers) by a small reader of the SVG below.
//
// Checked: the file renders; on a cube with one piece per side, each axis view shows the number
// of the side it faces and not that of the opposite side, and draws no face of it; every piece
// has fills of its own on the whole page; a piece hidden behind a slanted one, where sorting the
// faces by their centroids' depth draws them in the wrong order, is neither drawn nor numbered on
// the front view, and is numbered from behind; the drawing order is exact: in every pair of
// drawn polygons that overlap on the page, the later one is the nearer at their overlap, on three
// faces in a cyclic overlap (which a sort by depth gets wrong, and which are split) and on every
// view of a bumpy blob, also once the faces that overlap none are moved first and grouped by fill; on a segmented sphere, the numbers do not overlap, each lies on its own
// piece (the topmost face under it is of that piece), and every piece is numbered or reported;
// seams of edge_is_constrained_map are drawn as piece borders; bad input is refused with its
// status and no file (a bad extension, a patch id out of range, a NaN coordinate, an empty mesh,
// quads, an unwritable folder); far coordinates (1e308) and a mesh collapsed to a point are drawn
// with finite coordinates; an existing file is replaced.
//
// Usage: test_assembly_map RSVG_CONVERT

#include "developable_test_meshes.h"
#include "developable_test_files.h"

#include <CGAL/Polygon_mesh_processing/segment_developable_patches.h>
#include <CGAL/Polygon_mesh_processing/write_assembly_map.h>
#include <CGAL/Polygon_mesh_processing/internal/Cut_pattern/assembly_map_steps.h>
#include <CGAL/Polygon_mesh_processing/internal/Developable_common/depth_order.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <limits>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace {

using developable_test::file_exists;
using developable_test::file_contents;
typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
typedef Kernel::Point_3 Point;
typedef CGAL::Surface_mesh<Point> Mesh;
namespace PMP = CGAL::Polygon_mesh_processing;
namespace AM = PMP::internal::Cut_pattern;
namespace DC = PMP::internal::Developable_common;
using developable_test::section;
using developable_test::Vec;

std::string rsvg_convert;

// ------------------------------------------------------------------------------------------------
// A reader of the writer's SVG: one element per line.

struct Read_face
{
  std::size_t patch = 0;
  std::string fill;
  std::vector<std::array<double, 2> > corners;
};
struct Read_label
{
  std::size_t number = 0; // as written
  std::size_t patch = 0;  // the patch id of that number (Assembly_map_result::piece_numbers)
  double x = 0, y = 0, font = 0;
  bool leader = false; // beside the model, with a line from (anchor_x, anchor_y) on the piece
  double anchor_x = 0, anchor_y = 0;
};
struct Read_view
{
  std::string name;
  std::vector<Read_face> faces; // in drawing order
  std::size_t borders = 0; // segments
  std::vector<Read_label> labels;
  std::set<std::size_t> labelled() const
  {
    std::set<std::size_t> s;
    for(const Read_label& l : labels)
      s.insert(l.patch);
    return s;
  }
};

std::vector<std::array<double, 2> > read_path(const std::string& d)
{
  std::vector<std::array<double, 2> > points;
  const std::regex point("[ML](-?[0-9.]+) (-?[0-9.]+)");
  for(auto it = std::sregex_iterator(d.begin(), d.end(), point); it != std::sregex_iterator(); ++it)
    points.push_back({ { std::stod((*it)[1]), std::stod((*it)[2]) } });
  return points;
}

std::vector<Read_view> read_map(const std::string& file, const std::vector<std::size_t>& piece_numbers)
{
  std::ifstream in(file);
  std::vector<Read_view> views;
  const std::regex view("<g id=\"view-[0-9]+\" [^>]*inkscape:label=\"([^\"]*)\">");
  const std::regex face("<path class=\"p([0-9]+)\" fill=\"(#[0-9a-f]{6})\" stroke=\"#[0-9a-f]{6}\" d=\"([^\"]*)\"/>");
  const std::regex label("<text class=\"number\" x=\"([-0-9.]+)\" y=\"([-0-9.]+)\" font-size=\"([0-9.]+)\"[^>]*>([0-9]+)</text>");
  const std::regex leader("<path class=\"leader\" d=\"M(-?[0-9.]+) (-?[0-9.]+)L");
  std::smatch m;
  bool pending_leader = false;
  double anchor_x = 0, anchor_y = 0;
  for(std::string line; std::getline(in, line);)
  {
    if(std::regex_search(line, m, view))
    {
      views.emplace_back();
      views.back().name = m[1];
    }
    else if(views.empty())
      continue;
    else if(std::regex_search(line, m, face))
    {
      // One closed subpath per face.
      const std::string d = m[3];
      for(std::size_t start = d.find('M'); start != std::string::npos;)
      {
        const std::size_t next = d.find('M', start + 1);
        Read_face f;
        f.patch = std::stoul(m[1]);
        f.fill = m[2];
        f.corners = read_path(d.substr(start, next == std::string::npos ? std::string::npos : next - start));
        views.back().faces.push_back(f);
        start = next;
      }
    }
    else if(line.find("class=\"border\"") != std::string::npos)
      views.back().borders += std::size_t(std::count(line.begin(), line.end(), 'M')); // one subpath per segment
    else if(std::regex_search(line, m, leader))
    {
      pending_leader = true;
      anchor_x = std::stod(m[1]);
      anchor_y = std::stod(m[2]);
    }
    else if(std::regex_search(line, m, label))
    {
      Read_label l;
      l.x = std::stod(m[1]);
      // The writer puts the baseline 0.36 em below the centre of the digits.
      l.font = std::stod(m[3]);
      l.y = std::stod(m[2]) - 0.36 * l.font;
      l.number = std::stoul(m[4]);
      l.patch = std::size_t(std::find(piece_numbers.begin(), piece_numbers.end(), l.number) - piece_numbers.begin());
      l.leader = pending_leader;
      l.anchor_x = anchor_x;
      l.anchor_y = anchor_y;
      pending_leader = false;
      views.back().labels.push_back(l);
    }
  }
  return views;
}

const Read_view* view_named(const std::vector<Read_view>& views, const std::string& prefix)
{
  for(const Read_view& v : views)
    if(v.name.compare(0, prefix.size(), prefix) == 0)
      return &v;
  return nullptr;
}

bool renders(const std::string& file)
{
  const std::string png = file + ".png";
  std::remove(png.c_str());
  const std::string command = "\"" + rsvg_convert + "\" --width 1200 --keep-aspect-ratio -o \"" + png + "\" \"" + file + "\"";
  if(std::system(command.c_str()) != 0)
    return false;
  std::ifstream in(png, std::ios::binary);
  char signature[8] = {};
  in.read(signature, 8);
  return in && std::string(signature + 1, 3) == "PNG";
}

// Every piece's fills are its own on the whole page.
bool fills_are_per_piece(const std::vector<Read_view>& views, std::size_t& fills)
{
  std::map<std::string, std::size_t> owner;
  for(const Read_view& v : views)
    for(const Read_face& f : v.faces)
      if(!owner.emplace(f.fill, f.patch).second && owner[f.fill] != f.patch)
        return false;
  fills = owner.size();
  return true;
}

bool inside(const std::vector<std::array<double, 2> >& polygon, double x, double y)
{
  bool in = false;
  for(std::size_t i = 0, j = polygon.size() - 1; i < polygon.size(); j = i++)
    if((polygon[i][1] > y) != (polygon[j][1] > y) &&
       x < (polygon[j][0] - polygon[i][0]) * (y - polygon[i][1]) / (polygon[j][1] - polygon[i][1]) + polygon[i][0])
      in = !in;
  return in;
}

Mesh::Property_map<Mesh::Face_index, int> patches_of(Mesh& m, int faces_per_patch)
{
  auto patch = m.add_property_map<Mesh::Face_index, int>("f:patch", 0).first;
  int i = 0;
  for(Mesh::Face_index f : faces(m))
    patch[f] = i++ / faces_per_patch;
  return patch;
}

// ------------------------------------------------------------------------------------------------

void test_cube_views()
{
  section("A cube, one piece per side: each view shows the side it faces, not the opposite one");
  Mesh cube = developable_test::make_cube<Point>(1);
  // make_cube's sides, two triangles each: 0 z = 0, 1 z = 1, 2 y = 0, 3 y = 1, 4 x = 0, 5 x = 1.
  auto patch = patches_of(cube, 2);
  const PMP::Assembly_map_result r = PMP::write_assembly_map("map_cube.svg", cube, patch);
  DA_CHECK_MSG(bool(r), "written: " << r.message);
  DA_CHECK_EQ(r.number_of_pieces, std::size_t(6));
  DA_CHECK_EQ(r.number_of_labelled_pieces, std::size_t(6));
  DA_CHECK_MSG(renders("map_cube.svg"), "rsvg-convert renders it to a PNG");
  const std::vector<Read_view> views = read_map("map_cube.svg", r.piece_numbers);
  DA_CHECK_EQ(views.size(), r.views.size());
  const struct
  {
    const char* view;
    std::size_t seen, opposite;
  } expected[] = { { "front", 2, 3 }, { "back", 3, 2 }, { "right", 5, 4 }, { "left", 4, 5 }, { "top", 1, 0 }, { "bottom", 0, 1 } };
  for(const auto& e : expected)
  {
    const Read_view* v = view_named(views, e.view);
    DA_CHECK_MSG(v != nullptr, "the page has a view titled " << e.view);
    if(v == nullptr)
      continue;
    const std::set<std::size_t> labelled = v->labelled();
    bool opposite_drawn = false;
    for(const Read_face& f : v->faces)
      opposite_drawn = opposite_drawn || f.patch == e.opposite;
    DA_CHECK_MSG(labelled.count(e.seen) == 1 && labelled.count(e.opposite) == 0,
                 e.view << " view: numbers " << labelled.size() << ", the side it faces (" << e.seen
                        << ") numbered, the opposite side (" << e.opposite << ") not");
    DA_CHECK_MSG(!opposite_drawn, e.view << " view: no face of the opposite side is drawn");
    DA_CHECK_MSG(v->borders == 4, e.view << " view: " << v->borders << " piece border segments drawn (the side's square)");
  }
  const Read_view* oblique = view_named(views, "oblique (from +x -y +z)");
  DA_CHECK_MSG(oblique != nullptr && oblique->labelled() == std::set<std::size_t>({ 1, 2, 5 }),
               "the oblique view from +x -y +z numbers the top, front and right sides");
  std::size_t fills = 0;
  const bool own_fills = fills_are_per_piece(views, fills);
  DA_CHECK_MSG(own_fills, "no fill is shared by two pieces (" << fills << " fills)");
  // A flat side is lit evenly: one fill per side on a view.
  bool one_fill = true;
  for(const Read_view& v : views)
  {
    std::map<std::size_t, std::set<std::string> > fills_of;
    for(const Read_face& f : v.faces)
      fills_of[f.patch].insert(f.fill);
    for(const auto& entry : fills_of)
      one_fill = one_fill && entry.second.size() == 1;
  }
  DA_CHECK_MSG(one_fill, "each side has one fill on each view");
}

// A square (piece 1) behind a large slanted quad (piece 0) in the front view: the quad is nearer
// over the square, but its triangles' centroids are farther than the square's, so that the
// painter's algorithm would draw the square over it.
void test_hidden_behind_a_slanted_face()
{
  section("A piece hidden behind a slanted one (which a sort by centroid depth gets wrong)");
  Mesh m;
  auto v = [&](double x, double y, double z) { return m.add_vertex(Point(x, y, z)); };
  // The slanted quad y = 2 + x / 2, x in [-2, 12], z in [-2, 3], facing -y (the viewer).
  const auto a = v(-2, 1, -2), b = v(12, 8, -2), c = v(12, 8, 3), d = v(-2, 1, 3);
  m.add_face(a, c, b);
  m.add_face(a, d, c);
  // The square y = 3, x and z in [0, 1], facing -y.
  const auto e = v(0, 3, 0), f = v(1, 3, 0), g = v(1, 3, 1), h = v(0, 3, 1);
  m.add_face(e, g, f);
  m.add_face(e, h, g);
  auto patch = patches_of(m, 2);
  const PMP::Assembly_map_result r = PMP::write_assembly_map("map_hidden.svg", m, patch);
  DA_CHECK_MSG(bool(r), "written: " << r.message);
  const std::vector<Read_view> views = read_map("map_hidden.svg", r.piece_numbers);
  const Read_view* front = view_named(views, "front");
  const Read_view* back = view_named(views, "back");
  DA_CHECK(front != nullptr && back != nullptr);
  if(front == nullptr || back == nullptr)
    return;
  bool square_after_quad = false, quad_drawn = false;
  for(const Read_face& face : front->faces)
  {
    quad_drawn = quad_drawn || face.patch == 0;
    square_after_quad = square_after_quad || (quad_drawn && face.patch == 1);
  }
  DA_CHECK_MSG(quad_drawn && !square_after_quad, "front view: no face of the hidden square is drawn over the quad");
  DA_CHECK_MSG(front->labelled() == std::set<std::size_t>({ 0 }), "front view: only the quad is numbered");
  DA_CHECK_MSG(back->labelled().count(1) == 1, "back view: the square, in front of the quad from behind, is numbered");
  // Check that the test can fail: sorting by centroid depth draws the square last.
  const Eigen::Vector3d direction = AM::standard_views()[0].direction;
  double quad = std::numeric_limits<double>::infinity(), square = -quad;
  for(Mesh::Face_index fi : faces(m))
  {
    Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
    for(auto vi : vertices_around_face(halfedge(fi, m), m))
      centroid += Eigen::Vector3d(m.point(vi).x(), m.point(vi).y(), m.point(vi).z()) / 3.;
    if(patch[fi] == 0)
      quad = (std::min)(quad, direction.dot(centroid));
    else
      square = (std::max)(square, direction.dot(centroid));
  }
  DA_CHECK_MSG(quad > square, "the quad's nearest centroid is at depth " << quad << ", farther than the square's farthest "
                                                                          << square);
}

// The polygons of `order` (drawing order) such that a later one is behind an earlier one where
// they overlap on the page: 0 for an exact order.
std::size_t order_violations(const std::vector<DC::Drawn_polygon>& order)
{
  auto triangle_of = [](const DC::Drawn_polygon& p, std::size_t k) {
    return DC::Page_triangle{ { p.corners[0], p.corners[k], p.corners[k + 1] } };
  };
  std::size_t violations = 0;
  for(std::size_t i = 0; i < order.size(); ++i)
    for(std::size_t j = i + 1; j < order.size(); ++j)
      for(std::size_t a = 1; a + 1 < order[i].corners.size(); ++a)
        for(std::size_t b = 1; b + 1 < order[j].corners.size(); ++b)
        {
          const DC::Page_triangle s = triangle_of(order[i], a), t = triangle_of(order[j], b);
          const DC::Polygon_on_page overlap = DC::overlap_on_page(s, t);
          // Overlaps below 0.01 mm x 0.01 mm (the precision of the file) cannot be seen.
          if(overlap.size() < 3 || std::abs(DC::twice_area(overlap)) < 2e-4)
            continue;
          double u = 0, v = 0, ws = 0, wt = 0;
          for(const auto& p : overlap)
          {
            u += p[0] / double(overlap.size());
            v += p[1] / double(overlap.size());
          }
          if(DC::depth_on_plane(s, u, v, ws) && DC::depth_on_plane(t, u, v, wt) && wt > ws + 1e-7)
            ++violations;
        }
  return violations;
}

void test_exact_order()
{
  section("The drawing order is exact: a later polygon is nearer wherever two overlap");
  // Three long triangles, each over the next on the page and under the previous (interlocking
  // sticks): a cycle that no order of whole faces draws right.
  std::vector<DC::Page_triangle> sticks;
  for(int k = 0; k < 3; ++k)
  {
    const double angle = 2 * developable_test::pi * k / 3;
    const Eigen::Vector2d along(std::cos(angle), std::sin(angle)), across(-along[1], along[0]);
    const Eigen::Vector2d start = 3 * across - 6 * along, end = 3 * across + 6 * along;
    // From near (w = 0) at its start to far (w = 2) at its end, 1.5 wide.
    DC::Page_triangle t = { { Eigen::Vector3d(start[0] - 0.75 * across[0], start[1] - 0.75 * across[1], 0),
                              Eigen::Vector3d(start[0] + 0.75 * across[0], start[1] + 0.75 * across[1], 0),
                              Eigen::Vector3d(end[0], end[1], 2) } };
    for(Eigen::Vector3d& p : t)
      p += Eigen::Vector3d(50, 50, 10);
    sticks.push_back(t);
  }
  const std::vector<AM::Index> all = { 0, 1, 2 };
  const std::vector<std::array<unsigned char, 3> > flags(3, { { 0, 0, 0 } });
  std::vector<char> split;
  const std::vector<DC::Drawn_polygon> order = DC::back_to_front(sticks, all, flags, split);
  std::size_t split_faces = 0;
  for(char s : split)
    split_faces += std::size_t(s);
  std::vector<DC::Drawn_polygon> by_depth;
  for(AM::Index f : all)
    by_depth.push_back(DC::Drawn_polygon{ f, { sticks[f].begin(), sticks[f].end() }, { 0, 0, 0 } });
  std::size_t best_whole_order = 1000;
  std::vector<std::size_t> permutation = { 0, 1, 2 };
  do
  {
    std::vector<DC::Drawn_polygon> whole;
    for(std::size_t i : permutation)
      whole.push_back(by_depth[i]);
    best_whole_order = (std::min)(best_whole_order, order_violations(whole));
  } while(std::next_permutation(permutation.begin(), permutation.end()));
  DA_CHECK_MSG(best_whole_order > 0, "the sticks overlap in a cycle: every order of the whole faces has "
                                         << best_whole_order << " or more wrong pairs");
  DA_CHECK_MSG(split_faces > 0 && order.size() > 3, split_faces << " faces split into " << order.size() << " polygons");
  DA_CHECK_EQ(order_violations(order), std::size_t(0));

  // Every view of a bumpy blob (arms in front of the body in the oblique views).
  const Mesh blob = developable_test::to_surface_mesh<Point>(developable_test::make_blob(3, 0.6));
  std::vector<Eigen::Vector3d> points;
  for(auto vi : vertices(blob))
    points.emplace_back(blob.point(vi).x(), blob.point(vi).y(), blob.point(vi).z());
  const AM::Page_layout page = AM::lay_out_page(points, std::vector<char>(points.size(), 1), AM::standard_views());
  std::size_t violations = 0, regrouped_violations = 0, drawn = 0, free_polygons = 0, faces_total = 0;
  for(const DC::View_frame& frame : page.frames)
  {
    std::vector<DC::Page_triangle> triangles;
    for(auto fi : faces(blob))
    {
      DC::Page_triangle t;
      int k = 0;
      for(auto vi : vertices_around_face(halfedge(fi, blob), blob))
        t[std::size_t(k++)] = frame.to_page(points[std::size_t(vi)]);
      triangles.push_back(t);
    }
    const DC::View_raster raster = DC::rasterize(triangles, frame);
    const std::vector<char> draw = DC::faces_to_draw(triangles, raster);
    std::vector<AM::Index> kept;
    for(std::size_t f = 0; f < draw.size(); ++f)
      if(draw[f])
        kept.push_back(AM::Index(f));
    const std::vector<std::array<unsigned char, 3> > no_flags(triangles.size(), { { 0, 0, 0 } });
    const std::vector<DC::Drawn_polygon> drawn_order = DC::back_to_front(triangles, kept, no_flags, split);
    violations += order_violations(drawn_order);
    drawn += drawn_order.size();
    // And once the faces that overlap none are moved first and grouped by fill (pieces of 7 faces).
    AM::Drawn_view view;
    view.polygons = drawn_order;
    std::vector<AM::Index> patch_of(triangles.size());
    for(std::size_t f = 0; f < patch_of.size(); ++f)
      patch_of[f] = AM::Index(f / 7);
    AM::Piece_colours colours;
    AM::colour_and_group(triangles, patch_of, colours, view);
    regrouped_violations += order_violations(view.polygons);
    free_polygons += std::size_t(std::count_if(view.polygons.begin(), view.polygons.end(),
                                               [](const DC::Drawn_polygon& p) { return !p.overlaps; }));
    faces_total += triangles.size();
  }
  DA_CHECK_MSG(drawn < faces_total * 8 / 10, "the blob's views draw " << drawn << " polygons of " << faces_total
                                                                     << " faces (the hidden ones are left out)");
  DA_CHECK_EQ(violations, std::size_t(0));
  DA_CHECK_MSG(regrouped_violations == 0 && free_polygons > drawn / 2,
               "regrouped by fill, " << free_polygons << " polygons that overlap none moved first: "
                                     << regrouped_violations << " wrong pairs");
}

// The numbers of the map `file` of `r`: not overlapping, none smaller than the smallest size,
// each on its own piece (the topmost face under its centre) or, beside the model, on no face and
// with its line ending on its piece; a number beside the model only for a piece numbered nowhere
// on it; every piece numbered or reported.
void check_numbers(const std::string& file, const PMP::Assembly_map_result& r, std::size_t& leaders)
{
  const std::vector<Read_view> views = read_map(file, r.piece_numbers);
  std::set<std::size_t> numbered, on_pieces;
  std::vector<std::size_t> beside;
  std::size_t labels = 0, overlapping = 0, off_piece = 0, small = 0, leader_off = 0;
  leaders = 0;
  auto topmost = [](const Read_view& v, double x, double y) {
    std::size_t top = std::size_t(-1);
    for(const Read_face& f : v.faces)
      if(inside(f.corners, x, y))
        top = f.patch;
    return top;
  };
  for(const Read_view& v : views)
    for(std::size_t i = 0; i < v.labels.size(); ++i)
    {
      const Read_label& a = v.labels[i];
      numbered.insert(a.patch);
      ++labels;
      small += a.font < AM::smallest_label_font - 0.01;
      const AM::Map_label box_a = AM::label_box(a.patch, a.number, a.font);
      for(std::size_t j = 0; j < i; ++j)
      {
        const Read_label& b = v.labels[j];
        const AM::Map_label box_b = AM::label_box(b.patch, b.number, b.font);
        overlapping += std::abs(a.x - b.x) < box_a.half_width + box_b.half_width - 0.02 &&
                       std::abs(a.y - b.y) < box_a.half_height + box_b.half_height - 0.02;
      }
      if(a.leader)
      {
        ++leaders;
        beside.push_back(a.patch);
        leader_off += topmost(v, a.x, a.y) != std::size_t(-1) || topmost(v, a.anchor_x, a.anchor_y) != a.patch;
      }
      else
      {
        on_pieces.insert(a.patch);
        off_piece += topmost(v, a.x, a.y) != a.patch;
      }
    }
  std::size_t beside_and_on = 0;
  for(std::size_t p : beside)
    beside_and_on += on_pieces.count(p);
  DA_CHECK_MSG(numbered.size() == r.number_of_labelled_pieces, numbered.size() << " different numbers on the page");
  DA_CHECK_MSG(r.number_of_labelled_pieces + r.visible_pieces_without_label.size() + r.hidden_pieces.size() == r.number_of_pieces,
               r.number_of_labelled_pieces << " pieces numbered, " << r.visible_pieces_without_label.size()
                                           << " seen but not numbered, " << r.hidden_pieces.size() << " hidden");
  DA_CHECK_MSG(overlapping == 0, labels << " numbers, " << overlapping << " overlapping pairs");
  DA_CHECK_MSG(off_piece == 0, off_piece << " numbers not on their own piece");
  DA_CHECK_MSG(leader_off == 0 && beside_and_on == 0,
               leaders << " numbers beside the model: " << leader_off << " on a face or with a line that misses its piece, "
                       << beside_and_on << " of a piece numbered on it elsewhere");
  DA_CHECK_MSG(small == 0, "no number smaller than " << AM::smallest_label_font << " mm");
  std::size_t fills = 0;
  const bool own_fills = fills_are_per_piece(views, fills);
  DA_CHECK_MSG(own_fills, "no fill is shared by two pieces (" << fills << " fills)");
}

void test_numbers_on_their_pieces()
{
  section("A segmented sphere: numbers on their own pieces, not overlapping, every piece accounted for");
  Mesh sphere = developable_test::to_surface_mesh<Point>(developable_test::make_icosphere(3));
  auto patch = sphere.add_property_map<Mesh::Face_index, int>("f:patch", 0).first;
  auto seam = sphere.add_property_map<Mesh::Edge_index, bool>("e:seam", false).first;
  PMP::segment_developable_patches(sphere, patch, seam, PMP::parameters::maximum_edge_strain(0.01));
  const PMP::Assembly_map_result r =
    PMP::write_assembly_map("map_sphere.svg", sphere, patch, PMP::parameters::edge_is_constrained_map(seam));
  DA_CHECK_MSG(bool(r), "written: " << r.message);
  DA_CHECK_MSG(renders("map_sphere.svg"), "rsvg-convert renders it");
  DA_CHECK_MSG(r.number_of_pieces > 20, r.number_of_pieces << " pieces");
  DA_CHECK_MSG(r.hidden_pieces.empty() && r.visible_pieces_without_label.empty(),
               "every piece of the sphere is seen and numbered");
  std::size_t leaders = 0;
  check_numbers("map_sphere.svg", r, leaders);

  section("A sphere in 640 small pieces: those too small for their number are numbered beside the model");
  Mesh small = developable_test::to_surface_mesh<Point>(developable_test::make_icosphere(3));
  auto tiny = patches_of(small, 2);
  const PMP::Assembly_map_result t = PMP::write_assembly_map("map_small_pieces.svg", small, tiny);
  DA_CHECK_MSG(bool(t) && t.number_of_pieces == 640, "written: " << t.number_of_pieces << " pieces " << t.message);
  DA_CHECK_MSG(renders("map_small_pieces.svg"), "rsvg-convert renders it");
  check_numbers("map_small_pieces.svg", t, leaders);
  DA_CHECK_MSG(leaders > 0, leaders << " numbers beside the model, " << t.number_of_labelled_pieces << " pieces numbered");
}

void test_seams_are_borders()
{
  section("Seams of edge_is_constrained_map are drawn as piece borders");
  Mesh cube = developable_test::make_cube<Point>(1);
  auto patch = patches_of(cube, 12); // one piece
  const PMP::Assembly_map_result whole = PMP::write_assembly_map("map_one_piece.svg", cube, patch);
  std::size_t borders = 0;
  for(const Read_view& v : read_map("map_one_piece.svg", whole.piece_numbers))
    borders += v.borders;
  DA_CHECK_MSG(bool(whole) && borders == 0, "a closed cube in one piece has no border (" << borders << ")");
  auto seam = cube.add_property_map<Mesh::Edge_index, bool>("e:seam", false).first;
  std::size_t seams = 0;
  for(Mesh::Edge_index e : edges(cube))
  {
    const Point& p = cube.point(source(halfedge(e, cube), cube));
    const Point& q = cube.point(target(halfedge(e, cube), cube));
    // The four vertical edges of the cube: a tube cut open on all four sides.
    if(p.x() == q.x() && p.y() == q.y())
    {
      seam[e] = true;
      ++seams;
    }
  }
  const PMP::Assembly_map_result cut =
    PMP::write_assembly_map("map_one_piece.svg", cube, patch, PMP::parameters::edge_is_constrained_map(seam));
  borders = 0;
  const std::vector<Read_view> views = read_map("map_one_piece.svg", cut.piece_numbers);
  for(const Read_view& v : views)
    borders += v.borders;
  // Each axis view but the top and the bottom sees two vertical edges, on its silhouette; each
  // oblique view three, the middle one drawn with both its faces.
  DA_CHECK_MSG(bool(cut) && seams == 4 && borders == 4 * 2 + 2 * 4,
               "with its 4 vertical edges as seams: " << borders << " border segments on the page");
  const Read_view* top = view_named(views, "top");
  DA_CHECK_MSG(top != nullptr && top->borders == 0, "the top view sees no seam (they are all vertical, edge-on there)");
}

void test_refusals()
{
  section("Bad input: refused with its status, no file");
  Mesh cube = developable_test::make_cube<Point>(1);
  auto patch = patches_of(cube, 2);
  auto refused = [](const PMP::Assembly_map_result& r, PMP::Assembly_map_status status, const std::string& file,
                    const std::string& what) {
    DA_CHECK_MSG(r.status == status && !r.message.empty() && !file_exists(file) && !file_exists(file + ".part"),
                 what << ": " << PMP::to_string(r.status) << ": " << r.message);
  };
  std::remove("map_refused.svg");
  refused(PMP::write_assembly_map("map_refused.png", cube, patch), PMP::Assembly_map_status::INVALID_PARAMETER,
          "map_refused.png", "a file name without .svg");
  for(int bad : { -1, 12 })
  {
    patch[*faces(cube).begin()] = bad;
    refused(PMP::write_assembly_map("map_refused.svg", cube, patch), PMP::Assembly_map_status::INVALID_PARAMETER,
            "map_refused.svg", "patch id " + std::to_string(bad));
  }
  patch[*faces(cube).begin()] = 0;
  Mesh with_nan = cube;
  with_nan.point(*vertices(with_nan).begin()) = Point(std::nan(""), 0, 0);
  refused(PMP::write_assembly_map("map_refused.svg", with_nan, with_nan.add_property_map<Mesh::Face_index, int>("f:patch", 0).first),
          PMP::Assembly_map_status::NON_FINITE_COORDINATES, "map_refused.svg", "a NaN coordinate");
  Mesh empty;
  refused(PMP::write_assembly_map("map_refused.svg", empty, empty.add_property_map<Mesh::Face_index, int>("f:patch", 0).first),
          PMP::Assembly_map_status::EMPTY_MESH, "map_refused.svg", "an empty mesh");
  Mesh quads = developable_test::make_cube<Point>(1, false);
  refused(PMP::write_assembly_map("map_refused.svg", quads, quads.add_property_map<Mesh::Face_index, int>("f:patch", 0).first),
          PMP::Assembly_map_status::NOT_TRIANGLE_MESH, "map_refused.svg", "quads");
  refused(PMP::write_assembly_map("no_such_folder/map.svg", cube, patch), PMP::Assembly_map_status::WRITE_FAILED,
          "no_such_folder/map.svg", "an unwritable folder");

  // Far or degenerate geometry is drawn, not refused, and the file's coordinates stay finite.
  for(double far : { 1e300, 1e308 })
  {
    Mesh shifted = cube;
    for(auto vi : vertices(shifted))
      shifted.point(vi) = Point(far * (0.5 + 0.5 * shifted.point(vi).x()), shifted.point(vi).y(), shifted.point(vi).z());
    const PMP::Assembly_map_result r =
      PMP::write_assembly_map("map_far.svg", shifted, shifted.add_property_map<Mesh::Face_index, int>("f:patch", 0).first);
    const std::string text = file_contents("map_far.svg");
    DA_CHECK_MSG(bool(r) && text.find("nan") == std::string::npos && text.find("inf") == std::string::npos,
                 "a cube stretched to x in [" << far / 2 << ", " << far << "]: written, finite: " << r.message);
  }
  Mesh collapsed = cube;
  for(auto vi : vertices(collapsed))
    collapsed.point(vi) = Point(1, 2, 3);
  const PMP::Assembly_map_result point =
    PMP::write_assembly_map("map_point.svg", collapsed, collapsed.add_property_map<Mesh::Face_index, int>("f:patch", 0).first);
  DA_CHECK_MSG(bool(point) && point.hidden_pieces.size() == 6,
               "a cube collapsed to a point: written, its 6 pieces seen nowhere (" << point.hidden_pieces.size() << ")");

  // An existing file is replaced.
  {
    std::ofstream old("map_replaced.svg");
    old << "old contents\n";
  }
  const PMP::Assembly_map_result r = PMP::write_assembly_map("map_replaced.svg", cube, patch);
  std::ifstream in("map_replaced.svg");
  std::string first;
  std::getline(in, first);
  DA_CHECK_MSG(bool(r) && first.compare(0, 5, "<?xml") == 0 && !file_exists("map_replaced.svg.part"),
               "an existing file is replaced");
}

} // namespace

int main(int argc, char* argv[])
{
  if(argc < 2)
  {
    std::cerr << "usage: test_assembly_map RSVG_CONVERT\n";
    return EXIT_FAILURE;
  }
  rsvg_convert = argv[1];
  test_cube_views();
  test_hidden_behind_a_slanted_face();
  test_exact_order();
  test_numbers_on_their_pieces();
  test_seams_are_borders();
  test_refusals();
  return developable_test::exit_code();
}
