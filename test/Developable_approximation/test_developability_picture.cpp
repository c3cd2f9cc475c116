// Tests of write_developability_picture(): the picture is read back (its polygons and their
// fills, per panel) by a small reader of the SVG below, rendered by rsvg-convert (librsvg2-bin),
// and its PNG decoded by cairo.
//
// Checked: on a sphere (every vertex curved) beside an open cylinder (every interior vertex
// developable), the panels' counts of interior and developable vertices are those of an angle
// defect computed here (by arc cosines, not the library's arc tangents), every face of the sphere
// is drawn red and every face of the cylinder blue-grey, and about half of the sphere's faces are
// drawn (the others are hidden); the SVG renders and the PNG (same size as reported) is not blank
// and shows the red panel left of the blue-grey one; a mesh drawn beside itself gives two equal
// panels, the same call twice the same bytes, and another result another picture; with a
// face_patch_map, a third panel with the pieces, their borders, seams of edge_is_constrained_map
// drawn as borders, and the folds of edge_fold_angle_map as mountain or valley lines; far coordinates (1e300) and a mesh collapsed to a
// point are drawn with finite coordinates; bad input is refused with its status and no file (an
// extension other than .svg or .png, a negative threshold, a NaN coordinate, quads, an empty
// mesh, a patch id out of range, an unwritable folder; PNG in a build without cairo).
//
// Usage: test_developability_picture RSVG_CONVERT

#include "developable_test_meshes.h"
#include "developable_test_files.h"

#include <CGAL/Polygon_mesh_processing/write_developability_picture.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#ifdef CGAL_DEVELOPABLE_APPROXIMATION_WITH_CAIRO
#include <cairo.h>
#endif

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <limits>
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
using developable_test::section;
using developable_test::Vec;

std::string rsvg_convert;

// The layout of the writer (picture_steps.h): panels 120 mm wide, 6 mm apart, 8 mm from the left.
int panel_of(double x) { return int(std::floor((x - 8) / 126)); }

// ------------------------------------------------------------------------------------------------
// A reader of the writer's SVG: every closed subpath of a filled path, with its fill.

struct Read_polygon
{
  unsigned fill = 0;
  double x = 0, y = 0; // the mean of its corners
};

struct Read_picture
{
  std::vector<Read_polygon> polygons;
  std::size_t border_segments = 0;
  bool ok = false;
};

Read_picture read_picture(const std::string& file)
{
  Read_picture picture;
  std::ifstream in(file);
  std::string line;
  while(std::getline(in, line))
  {
    const std::string fill_key = "<path fill=\"#", d_key = " d=\"";
    const std::size_t d = line.find(d_key);
    if(line.rfind("<path class=\"border\"", 0) == 0)
      for(char c : line)
        picture.border_segments += c == 'M';
    if(line.compare(0, fill_key.size(), fill_key) != 0 || d == std::string::npos)
      continue;
    const unsigned fill = unsigned(std::stoul(line.substr(fill_key.size(), 6), nullptr, 16));
    std::string path = line.substr(d + d_key.size());
    path = path.substr(0, path.find('"'));
    std::size_t at = 0;
    while((at = path.find('M', at)) != std::string::npos)
    {
      const std::size_t end = path.find('Z', at);
      std::string corners = path.substr(at + 1, end - at - 1);
      for(char& c : corners)
        if(c == 'L')
          c = ' ';
      std::istringstream numbers(corners);
      double x, y, sx = 0, sy = 0;
      int n = 0;
      while(numbers >> x >> y)
      {
        sx += x;
        sy += y;
        ++n;
      }
      if(n >= 3)
        picture.polygons.push_back({ fill, sx / n, sy / n });
      at = end;
    }
  }
  picture.ok = in.eof() && !picture.polygons.empty();
  return picture;
}

// The fills of the faces of panel `k` (not the colour scale below the panels), in drawing order.
std::vector<unsigned> panel_fills(const Read_picture& picture, int k, double area_bottom)
{
  std::vector<unsigned> fills;
  for(const Read_polygon& p : picture.polygons)
    if(panel_of(p.x) == k && p.y < area_bottom)
      fills.push_back(p.fill);
  return fills;
}

unsigned red(unsigned c) { return (c >> 16) & 0xff; }
unsigned green(unsigned c) { return (c >> 8) & 0xff; }
unsigned blue(unsigned c) { return c & 0xff; }

// ------------------------------------------------------------------------------------------------
// The angle defect of every vertex, computed here: 2 pi minus the sum of the corner angles, by
// arc cosines; a vertex on the border has none.

struct Counts
{
  std::size_t interior = 0, developable = 0;
};

Counts count_developable(const Mesh& m, double threshold)
{
  std::vector<double> sum(m.number_of_vertices(), 0.);
  std::vector<char> on_border(m.number_of_vertices(), 0);
  for(auto h : halfedges(m))
    if(is_border(h, m))
      on_border[target(h, m)] = on_border[source(h, m)] = 1;
  for(auto f : faces(m))
    for(auto h : CGAL::halfedges_around_face(halfedge(f, m), m))
    {
      const Point& p = m.point(target(h, m));
      const Vec a(m.point(source(h, m)).x() - p.x(), m.point(source(h, m)).y() - p.y(), m.point(source(h, m)).z() - p.z());
      const Point& q = m.point(target(next(h, m), m));
      const Vec b(q.x() - p.x(), q.y() - p.y(), q.z() - p.z());
      sum[target(h, m)] += std::acos((std::max)(-1., (std::min)(1., a.dot(b) / (a.norm() * b.norm()))));
    }
  Counts c;
  for(auto v : vertices(m))
    if(!on_border[v] && !is_isolated(v, m))
    {
      ++c.interior;
      c.developable += std::abs(2 * developable_test::pi - sum[v]) < threshold;
    }
  return c;
}

// ------------------------------------------------------------------------------------------------
// Rendering.

struct Pixels
{
  int width = 0, height = 0;
  std::vector<unsigned> rgb; // 0xRRGGBB, row-major
  bool ok = false;
};

#ifdef CGAL_DEVELOPABLE_APPROXIMATION_WITH_CAIRO
Pixels decode_png(const std::string& file)
{
  Pixels p;
  cairo_surface_t* s = cairo_image_surface_create_from_png(file.c_str());
  if(cairo_surface_status(s) == CAIRO_STATUS_SUCCESS)
  {
    cairo_surface_flush(s);
    p.width = cairo_image_surface_get_width(s);
    p.height = cairo_image_surface_get_height(s);
    const int stride = cairo_image_surface_get_stride(s);
    const unsigned char* data = cairo_image_surface_get_data(s);
    for(int y = 0; y < p.height; ++y)
      for(int x = 0; x < p.width; ++x)
      {
        std::uint32_t argb;
        std::memcpy(&argb, data + y * stride + 4 * x, 4);
        // Premultiplied alpha: a transparent pixel (rsvg's background) is taken as white.
        const unsigned alpha = argb >> 24;
        p.rgb.push_back(alpha == 0 ? 0xffffffu : (argb & 0xffffffu));
      }
    p.ok = true;
  }
  cairo_surface_destroy(s);
  return p;
}
#endif

// Not blank: a tenth of the pixels or more are not white, in many colours.
void check_not_blank(const Pixels& p, const std::string& what)
{
  std::size_t coloured = 0;
  std::set<unsigned> colours;
  for(unsigned c : p.rgb)
  {
    coloured += c != 0xffffffu;
    colours.insert(c);
  }
  DA_CHECK_MSG(p.ok && coloured > p.rgb.size() / 10 && colours.size() > 30,
               what << ": " << coloured << " of " << p.rgb.size() << " pixels coloured, " << colours.size() << " colours");
}

// The mean of red minus blue over the pixels of panel k that are not white or grey.
double panel_redness(const Pixels& p, int k, double pixels_per_mm)
{
  double sum = 0;
  std::size_t n = 0;
  for(int y = 0; y < p.height; ++y)
    for(int x = 0; x < p.width; ++x)
    {
      const unsigned c = p.rgb[std::size_t(y) * std::size_t(p.width) + std::size_t(x)];
      if(panel_of(x / pixels_per_mm) != k || c == 0xffffffu)
        continue;
      sum += double(red(c)) - double(blue(c));
      ++n;
    }
  return n > 0 ? sum / double(n) : 0;
}

// ------------------------------------------------------------------------------------------------

Mesh sphere() { return developable_test::to_surface_mesh<Point>(developable_test::make_icosphere(3)); }
Mesh cylinder() { return developable_test::to_surface_mesh<Point>(developable_test::make_cylinder(48, 24, 0.6, 2)); }

void test_defects_drawn()
{
  section("a sphere beside a cylinder: counts, colours, hidden faces, rendering");
  const Mesh s = sphere(), c = cylinder();
  const std::string file = "picture_sphere_cylinder.svg";
  std::remove(file.c_str());
  const PMP::Developability_picture_result r = PMP::write_developability_picture(file, s, c);
  DA_CHECK_MSG(r, r.message);
  DA_CHECK(r.panels.size() == 2);
  if(!r || r.panels.size() != 2)
    return;
  const Counts cs = count_developable(s, 1e-3), cc = count_developable(c, 1e-3);
  DA_CHECK(r.panels[0].number_of_interior_vertices == cs.interior && cs.interior == s.number_of_vertices());
  DA_CHECK(r.panels[0].number_of_developable_vertices == cs.developable && cs.developable == 0);
  DA_CHECK(r.panels[1].number_of_interior_vertices == cc.interior && cc.interior == 48 * 23);
  DA_CHECK(r.panels[1].number_of_developable_vertices == cc.developable && cc.developable == cc.interior);
  DA_CHECK_MSG(r.panels[0].title.find(": 0.0 %") != std::string::npos, r.panels[0].title);
  DA_CHECK_MSG(r.panels[1].title.find(": 100.0 %") != std::string::npos, r.panels[1].title);
  // The scale's maximum is the 90th percentile of the sphere's defects: nearly all of them.
  DA_CHECK(r.colour_scale_maximum > 0 && r.colour_scale_maximum < 4 * developable_test::pi / double(s.number_of_vertices()) * 1.5);
  // A closed sphere shows about half its faces.
  const double shown = double(r.panels[0].number_of_drawn_polygons) / double(s.number_of_faces());
  DA_CHECK_MSG(shown > 0.3 && shown < 0.75, shown);

  const Read_picture picture = read_picture(file);
  DA_CHECK(picture.ok);
  const double area_bottom = r.height - 8 - 18;
  const std::vector<unsigned> left = panel_fills(picture, 0, area_bottom), right = panel_fills(picture, 1, area_bottom);
  std::size_t red_faces = 0, grey_faces = 0;
  for(unsigned f : left)
    red_faces += red(f) > green(f) + 40;
  for(unsigned f : right)
    grey_faces += blue(f) >= red(f) && blue(f) >= green(f);
  DA_CHECK_MSG(!left.empty() && red_faces == left.size(), red_faces << " of " << left.size() << " faces red");
  DA_CHECK_MSG(!right.empty() && grey_faces == right.size(), grey_faces << " of " << right.size() << " faces grey");
  DA_CHECK(left.size() == r.panels[0].number_of_drawn_polygons && right.size() == r.panels[1].number_of_drawn_polygons);

#ifdef CGAL_DEVELOPABLE_APPROXIMATION_WITH_CAIRO
  const std::string rendered = "picture_sphere_cylinder_rendered.png";
  std::remove(rendered.c_str());
  const std::string command = "\"" + rsvg_convert + "\" -o " + rendered + " " + file;
  DA_CHECK_MSG(std::system(command.c_str()) == 0, command);
  const Pixels from_svg = decode_png(rendered);
  check_not_blank(from_svg, "the SVG rendered by rsvg-convert");

  const std::string png = "picture_sphere_cylinder.png";
  std::remove(png.c_str());
  const PMP::Developability_picture_result p = PMP::write_developability_picture(png, s, c);
  DA_CHECK_MSG(p, p.message);
  const Pixels pixels = decode_png(png);
  DA_CHECK(pixels.ok && std::size_t(pixels.width) == p.pixel_width && std::size_t(pixels.height) == p.pixel_height);
  DA_CHECK(p.pixel_width == std::size_t(std::ceil(5 * p.width)) && p.width == r.width);
  check_not_blank(pixels, "the PNG");
  const double left_red = panel_redness(pixels, 0, 5), right_red = panel_redness(pixels, 1, 5);
  DA_CHECK_MSG(left_red > 60 && right_red < 0, "red minus blue: " << left_red << " left, " << right_red << " right");
#endif
}

void test_changes_with_the_mesh()
{
  section("a mesh beside itself, the same call twice, another result");
  const Mesh s = sphere();
  const Mesh blob = developable_test::to_surface_mesh<Point>(developable_test::make_blob(3));
  const PMP::Developability_picture_result a = PMP::write_developability_picture("picture_same_a.svg", s, s);
  const PMP::Developability_picture_result b = PMP::write_developability_picture("picture_same_b.svg", s, s);
  const PMP::Developability_picture_result other = PMP::write_developability_picture("picture_other.svg", s, blob);
  DA_CHECK(a && b && other);
  const std::string bytes = file_contents("picture_same_a.svg");
  DA_CHECK(!bytes.empty() && bytes == file_contents("picture_same_b.svg"));
  DA_CHECK(bytes != file_contents("picture_other.svg"));
  const Read_picture picture = read_picture("picture_same_a.svg"), changed = read_picture("picture_other.svg");
  const double bottom = a.height - 8 - 18;
  DA_CHECK(!panel_fills(picture, 0, bottom).empty() && panel_fills(picture, 0, bottom) == panel_fills(picture, 1, bottom));
  DA_CHECK(panel_fills(changed, 0, bottom) == panel_fills(picture, 0, bottom));
  DA_CHECK(panel_fills(changed, 1, other.height - 26) != panel_fills(picture, 1, bottom));
}

void test_pieces_panel()
{
  section("the pieces panel: a cube in six pieces, seams drawn as borders");
  Mesh cube = developable_test::make_cube<Point>(1);
  auto patch = cube.add_property_map<Mesh::Face_index, int>("f:patch", 0).first;
  for(auto f : faces(cube))
    patch[f] = int(std::size_t(f) / 2);
  const PMP::Developability_picture_result r = PMP::write_developability_picture(
    "picture_cube_pieces.svg", cube, cube, PMP::parameters::default_values(), PMP::parameters::face_patch_map(patch));
  DA_CHECK_MSG(r, r.message);
  DA_CHECK(r.panels.size() == 3 && r.panels[2].number_of_pieces == 6);
  const Read_picture picture = read_picture("picture_cube_pieces.svg");
  const std::vector<unsigned> fills = panel_fills(picture, 2, r.height - 26);
  // The view from front-right-above sees three sides, each with its own colour.
  DA_CHECK_MSG(std::set<unsigned>(fills.begin(), fills.end()).size() >= 3, fills.size());
  DA_CHECK(picture.border_segments > 0);

  // One piece: no border but where a seam runs.
  Mesh plane = developable_test::to_surface_mesh<Point>(developable_test::make_plane(6));
  auto one = plane.add_property_map<Mesh::Face_index, int>("f:one", 0).first;
  auto seam = plane.add_property_map<Mesh::Edge_index, bool>("e:seam", false).first;
  const PMP::Developability_picture_result without = PMP::write_developability_picture(
    "picture_plane_no_seam.svg", plane, plane, PMP::parameters::default_values(), PMP::parameters::face_patch_map(one));
  std::size_t seams = 0;
  for(auto e : edges(plane))
    if(!is_border(e, plane) && seams < 4)
    {
      seam[e] = true;
      ++seams;
    }
  const PMP::Developability_picture_result with = PMP::write_developability_picture(
    "picture_plane_seam.svg", plane, plane, PMP::parameters::default_values(),
    PMP::parameters::face_patch_map(one).edge_is_constrained_map(seam));
  DA_CHECK(without && with);
  DA_CHECK(read_picture("picture_plane_no_seam.svg").border_segments == 0);
  DA_CHECK_MSG(read_picture("picture_plane_seam.svg").border_segments >= 1, read_picture("picture_plane_seam.svg").border_segments);

  // Folds: the edges of edge_fold_angle_map drawn in the pattern's conventions, counted.
  auto fold = plane.add_property_map<Mesh::Edge_index, double>("e:fold", 0.).first;
  std::size_t crease = 0;
  for(auto e : edges(plane))
  {
    const Point& a = plane.point(source(halfedge(e, plane), plane));
    const Point& b = plane.point(target(halfedge(e, plane), plane));
    if(std::abs(a.x()) < 1e-12 && std::abs(b.x()) < 1e-12 && !is_border(e, plane))
    {
      fold[e] = 40;
      ++crease;
    }
  }
  const auto np = PMP::parameters::developable_approximation_parameters().face_patch_map(one).edge_fold_angle_map(fold);
  const PMP::Developability_picture_result mountain =
    PMP::write_developability_picture("picture_plane_mountain.svg", plane, plane, PMP::parameters::default_values(), np);
  for(auto e : edges(plane))
    fold[e] = -fold[e];
  const PMP::Developability_picture_result valley =
    PMP::write_developability_picture("picture_plane_valley.svg", plane, plane, PMP::parameters::default_values(), np);
  DA_CHECK(crease == 6 && mountain && valley);
  DA_CHECK(mountain.panels.size() == 3 && mountain.panels[2].number_of_fold_edges == crease);
  DA_CHECK(without.panels.size() == 3 && without.panels[2].number_of_fold_edges == 0);
  const std::string m = file_contents("picture_plane_mountain.svg"), v = file_contents("picture_plane_valley.svg");
  DA_CHECK(m.find("<path class=\"mountain\"") != std::string::npos && m.find("<path class=\"valley\"") == std::string::npos);
  DA_CHECK(v.find("<path class=\"valley\"") != std::string::npos && v.find("<path class=\"mountain\"") == std::string::npos);
}

void test_extreme_coordinates()
{
  section("far coordinates and a mesh collapsed to a point");
  Mesh far = sphere(), point = sphere();
  for(auto v : vertices(far))
    far.point(v) = Point(1e300 * far.point(v).x(), 1e300 * far.point(v).y(), 1e300 * far.point(v).z());
  for(auto v : vertices(point))
    point.point(v) = Point(1, 2, 3);
  const PMP::Developability_picture_result a = PMP::write_developability_picture("picture_far.svg", far, far);
  const PMP::Developability_picture_result b = PMP::write_developability_picture("picture_point.svg", point, point);
  DA_CHECK_MSG(a && read_picture("picture_far.svg").ok, a.message);
  DA_CHECK_MSG(b && file_contents("picture_point.svg").find("nan") == std::string::npos, b.message);
}

void test_refusals()
{
  section("bad input: refused with its status, no file");
  const Mesh s = sphere();
  auto refused = [&](const std::string& file, const PMP::Developability_picture_result& r,
                     PMP::Developability_picture_status expected) {
    DA_CHECK_MSG(r.status == expected && !r.message.empty() && !file_exists(file),
                 file << ": " << PMP::to_string(r.status) << ": " << r.message);
  };
  using Status = PMP::Developability_picture_status;
  refused("picture.jpg", PMP::write_developability_picture("picture.jpg", s, s), Status::INVALID_PARAMETER);
  refused("picture", PMP::write_developability_picture("picture", s, s), Status::INVALID_PARAMETER);
  refused("picture_threshold.svg",
          PMP::write_developability_picture("picture_threshold.svg", s, s, PMP::parameters::default_values(),
                                            PMP::parameters::angle_defect_threshold(-1)),
          Status::INVALID_PARAMETER);
  Mesh nan = s;
  nan.point(*vertices(nan).begin()) = Point(std::numeric_limits<double>::quiet_NaN(), 0, 0);
  refused("picture_nan.svg", PMP::write_developability_picture("picture_nan.svg", s, nan), Status::NON_FINITE_COORDINATES);
  const Mesh quads = developable_test::make_quad_mesh<Point>();
  refused("picture_quads.svg", PMP::write_developability_picture("picture_quads.svg", quads, s), Status::NOT_TRIANGLE_MESH);
  refused("picture_empty.svg", PMP::write_developability_picture("picture_empty.svg", s, Mesh()), Status::EMPTY_MESH);
  Mesh pieces = s;
  auto patch = pieces.add_property_map<Mesh::Face_index, int>("f:patch", 0).first;
  patch[*faces(pieces).begin()] = int(pieces.number_of_faces());
  refused("picture_patch.svg",
          PMP::write_developability_picture("picture_patch.svg", s, pieces, PMP::parameters::default_values(),
                                            PMP::parameters::face_patch_map(patch)),
          Status::INVALID_PARAMETER);
  refused("no_such_folder/picture.svg", PMP::write_developability_picture("no_such_folder/picture.svg", s, s),
          Status::WRITE_FAILED);
#ifndef CGAL_DEVELOPABLE_APPROXIMATION_WITH_CAIRO
  refused("picture_no_cairo.png", PMP::write_developability_picture("picture_no_cairo.png", s, s),
          Status::FORMAT_UNAVAILABLE);
#endif
}

} // namespace

int main(int argc, char* argv[])
{
  if(argc < 2)
  {
    std::cerr << "usage: test_developability_picture RSVG_CONVERT\n";
    return 2;
  }
  rsvg_convert = argv[1];
  test_defects_drawn();
  test_changes_with_the_mesh();
  test_pieces_panel();
  test_extreme_coordinates();
  test_refusals();
  return developable_test::exit_code();
}
