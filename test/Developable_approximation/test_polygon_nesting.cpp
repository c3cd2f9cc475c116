// Properties of nest_polygons() checked on what it returns, so that they hold for any correct
// nesting (and a wrong one breaks them):
// - the exact layout check (exact_layout_check.h) itself sees an overlap, a spacing not held and a
//   piece outside, and accepts touching pieces and a piece inside another's hole;
// - on sheets and along a strip, with and without spacing, with listed and with free rotations:
//   every layout passes the exact check (no overlap, the spacing held, every piece inside its
//   sheet or the strip), uses only allowed rotations, and reports the density it has;
// - hole filling: a square that fits nowhere but in a frame's hole goes there (one sheet; on a
//   strip, no longer than the frame);
// - a piece that fits only exactly (the strip's height, the sheet's size) is placed, not refused;
// - known answers: 16 equal squares a little under a quarter of the sheet's side take one sheet at
//   99 % density (and 32 take two); no fewer sheets than the total area needs; along a strip, the
//   length is at least the total area over the height;
// - the search never makes the layout worse than the greedy order it starts from;
// - bad input is refused with its status (and the polygon concerned): non-finite coordinate,
//   non-simple polygon, hole outside its polygon, bad spacing, bad container, bad rotations,
//   piece larger than the sheet or higher than the strip;
// - determinism: the same input twice, the same layout to the last bit.
// No file is read: the polygons are made here.

#include "developable_test_checks.h"

#include <CGAL/Polygon_mesh_processing/nest_polygons.h>
#include <CGAL/Polygon_mesh_processing/internal/Polygon_nesting/exact_layout_check.h>

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_2.h>
#include <CGAL/Polygon_with_holes_2.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <random>
#include <string>
#include <vector>

namespace PMP = CGAL::Polygon_mesh_processing;
namespace pn = CGAL::Polygon_mesh_processing::internal::Polygon_nesting;
typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Polygon_2<K> Polygon;
typedef CGAL::Polygon_with_holes_2<K> Polygon_with_holes;
typedef PMP::Polygon_nesting_result Result;
typedef PMP::Polygon_nesting_status Status;
typedef PMP::Polygon_nesting_options Options;
using namespace developable_test;

namespace {

std::mt19937_64 random_engine(20261223);

// Uniform in [a, b), from the engine's bits (the standard fixes them, unlike its distributions).
double uniform(double a, double b) { return a + (b - a) * (double(random_engine() >> 11) / 9007199254740992.0); }

Polygon rectangle(double x, double y, double width, double height)
{
  Polygon p;
  p.push_back(K::Point_2(x, y));
  p.push_back(K::Point_2(x + width, y));
  p.push_back(K::Point_2(x + width, y + height));
  p.push_back(K::Point_2(x, y + height));
  return p;
}

// Simple: star-shaped about its centre, anywhere in the plane (the nesting must not rely on the
// input's position), half of them clockwise.
Polygon random_piece(double size)
{
  const int n = 3 + int(random_engine() % 12);
  const double cx = uniform(-300, 300), cy = uniform(-300, 300);
  Polygon polygon;
  for(int i = 0; i < n; ++i)
  {
    const double t = 2 * CGAL_PI * (i + uniform(0, 0.7)) / n, r = size * uniform(0.2, 0.5);
    polygon.push_back(K::Point_2(cx + r * std::cos(t), cy + r * std::sin(t)));
  }
  if(random_engine() % 2 == 0)
    polygon.reverse_orientation();
  return polygon;
}

std::vector<Polygon_with_holes> random_pieces(std::size_t n, double smallest, double largest)
{
  std::vector<Polygon_with_holes> pieces;
  for(std::size_t i = 0; i < n; ++i)
    pieces.emplace_back(random_piece(uniform(smallest, largest)));
  return pieces;
}

// A square frame of side `outer` around a centred square hole of side `hole`, at (x, y).
Polygon_with_holes frame(double x, double y, double outer, double hole)
{
  Polygon_with_holes f(rectangle(x, y, outer, outer));
  Polygon h = rectangle(x + (outer - hole) / 2, y + (outer - hole) / 2, hole, hole);
  h.reverse_orientation();
  f.add_hole(h);
  return f;
}

double area(const Polygon_with_holes& p)
{
  double a = std::abs(CGAL::to_double(p.outer_boundary().area()));
  for(auto h = p.holes_begin(); h != p.holes_end(); ++h)
    a -= std::abs(CGAL::to_double(h->area()));
  return a;
}

std::vector<std::vector<pn::Polyline_2d> > placed_rings(const std::vector<Polygon_with_holes>& pieces, const Result& result)
{
  std::vector<std::vector<pn::Polyline_2d> > placed;
  for(std::size_t i = 0; i < pieces.size(); ++i)
    placed.push_back(pn::rings_of(PMP::place_nested_polygon(pieces[i], result.rotation[i], result.translation[i])));
  return placed;
}

// The exact check of a layout on its container, the allowed rotations, and the density reported.
bool valid_layout(const std::vector<Polygon_with_holes>& pieces, const Result& result, const Options& options,
                  const std::vector<double>& allowed, const std::string& what)
{
  if(!result || result.sheet.size() != pieces.size())
  {
    DA_CHECK_MSG(false, what << ": " << PMP::to_string(result.status));
    return false;
  }
  const bool strip = options.container == Options::Container::STRIP;
  const double width = strip ? result.strip_length : options.sheet_width;
  const double height = strip ? options.strip_height : options.sheet_height;
  const pn::Exact_layout_check check =
    pn::check_layout_exactly(placed_rings(pieces, result), result.sheet, width, height, options.piece_spacing);
  DA_CHECK_MSG(check.valid(), what << ": " << check.outside << " outside, " << check.overlapping << " overlapping, "
                                   << check.too_close << " closer than " << options.piece_spacing);
  std::size_t bad_rotations = 0, bad_sheets = 0;
  for(std::size_t i = 0; i < pieces.size(); ++i)
  {
    bad_rotations += std::find(allowed.begin(), allowed.end(), result.rotation[i]) == allowed.end() ? 1 : 0;
    bad_sheets += result.sheet[i] < result.number_of_sheets ? 0 : 1;
  }
  DA_CHECK_MSG(bad_rotations == 0 && bad_sheets == 0,
               what << ": " << bad_rotations << " rotations not allowed, " << bad_sheets << " sheets out of range");
  double total = 0;
  for(const Polygon_with_holes& p : pieces)
    total += area(p);
  const double used = strip ? height * result.strip_length : width * height * double(result.number_of_sheets);
  DA_CHECK_MSG(std::abs(result.density - total / used) < 1e-9 * result.density,
               what << ": density " << result.density << ", total area / used area " << total / used);
  return check.valid() && bad_rotations == 0 && bad_sheets == 0;
}

// ------------------------------------------------------------------------------------------------

void exact_check_sees_overlap_and_spacing()
{
  section("the exact check sees overlap, spacing and outside, and accepts touching and holes");
  const auto rings = [](const Polygon_with_holes& p) { return pn::rings_of(p); };
  const std::vector<std::size_t> same = { 0, 0 };
  const Polygon_with_holes a(rectangle(0, 0, 10, 10));
  struct Case { const char* what; Polygon_with_holes b; double spacing; std::size_t outside, overlapping, too_close; };
  const Case cases[] = { { "overlapping by 1e-12", Polygon_with_holes(rectangle(10 - 1e-12, 0, 5, 5)), 0, 0, 1, 0 },
                         { "touching along an edge", Polygon_with_holes(rectangle(10, 0, 5, 5)), 0, 0, 0, 0 },
                         { "0.5 apart, spacing 0.5", Polygon_with_holes(rectangle(10.5, 0, 5, 5)), 0.5, 0, 0, 0 },
                         { "0.5 apart, spacing 0.6", Polygon_with_holes(rectangle(10.5, 0, 5, 5)), 0.6, 0, 0, 1 },
                         { "inside the other", Polygon_with_holes(rectangle(2, 2, 3, 3)), 0.5, 0, 1, 0 },
                         { "outside the container", Polygon_with_holes(rectangle(20, 15, 1, 6)), 0, 1, 0, 0 } };
  for(const Case& c : cases)
  {
    const pn::Exact_layout_check check = pn::check_layout_exactly({ rings(a), rings(c.b) }, same, 20, 20, c.spacing);
    DA_CHECK_MSG(check.outside == c.outside && check.overlapping == c.overlapping && check.too_close == c.too_close,
                 c.what << ": " << check.outside << " outside, " << check.overlapping << " overlapping, "
                        << check.too_close << " too close");
  }
  // A square in a frame's hole, 1 from the hole's sides: apart at spacing 1, too close at 1.01.
  const Polygon_with_holes f = frame(0, 0, 20, 10), square(rectangle(6, 6, 8, 8));
  DA_CHECK(pn::check_layout_exactly({ rings(f), rings(square) }, same, 20, 20, 1).valid());
  DA_CHECK(pn::check_layout_exactly({ rings(f), rings(square) }, same, 20, 20, 1.01).too_close == 1);
  DA_CHECK(pn::check_layout_exactly({ rings(f), rings(square) }, { 0, 1 }, 20, 20, 5).valid());
}

void sheets_and_strips_are_valid()
{
  section("sheets and strips: no overlap, spacing held, inside, allowed rotations only (exact)");
  struct Case { bool strip; double width, height, spacing; std::size_t n; double smallest, largest; std::vector<double> rotations; std::size_t free; };
  const Case cases[] = { { false, 100, 100, 0, 80, 5, 30, { 0, 90, 180, 270 }, 0 },
                         { false, 250, 100, 2.5, 60, 8, 40, { 0, 180 }, 0 },
                         { false, 90, 90, 0.3, 120, 3, 15, {}, 12 },
                         { true, 0, 40, 0, 60, 3, 12, { 0, 180 }, 0 },
                         { true, 0, 100, 1.5, 40, 5, 30, { 0, 90, 180, 270 }, 0 },
                         { true, 0, 60, 0.2, 50, 4, 20, {}, 8 } };
  for(const Case& c : cases)
  {
    const std::vector<Polygon_with_holes> pieces = random_pieces(c.n, c.smallest, c.largest);
    Options options = c.strip ? Options::strip(c.height) : Options::sheets(c.width, c.height);
    options.piece_spacing = c.spacing;
    options.allowed_rotations = c.rotations;
    options.number_of_free_rotations = c.free;
    options.number_of_evaluations = 40;
    std::vector<double> allowed = c.rotations;
    for(std::size_t k = 0; k < c.free; ++k)
      allowed.push_back(360.0 * double(k) / double(c.free));
    const Result result = PMP::nest_polygons(pieces, options);
    const std::string what = std::string(c.strip ? "strip " : "sheets ") + std::to_string(c.n) + " pieces, spacing " +
                             std::to_string(c.spacing) + ", " + std::to_string(allowed.size()) + " rotations";
    if(!valid_layout(pieces, result, options, allowed, what))
      continue;
    double total = 0;
    for(const Polygon_with_holes& p : pieces)
      total += area(p);
    if(c.strip)
      DA_CHECK_MSG(result.strip_length * c.height >= total && result.number_of_sheets == 1,
                   what << ": length " << result.strip_length << ", at least " << total / c.height);
    else
      DA_CHECK_MSG(double(result.number_of_sheets) * c.width * c.height >= total,
                   what << ": " << result.number_of_sheets << " sheets, at least " << total / (c.width * c.height));
    std::cout << "  " << what << ": density " << result.density << "\n";
  }
}

void hole_filled()
{
  section("a square that fits only in a frame's hole goes there");
  for(double spacing : { 0.0, 2.0 })
  {
    // The frame fills its sheet but for the hole, of 60, and a margin of 0.5; the square of 50
    // fits nowhere else.
    const std::vector<Polygon_with_holes> pieces = { frame(-40, 17, 99.5, 60), Polygon_with_holes(rectangle(300, 5, 50, 50)) };
    Options options = Options::sheets(100, 100);
    options.piece_spacing = spacing;
    const Result on_sheets = PMP::nest_polygons(pieces, options);
    if(valid_layout(pieces, on_sheets, options, options.allowed_rotations, "sheet, spacing " + std::to_string(spacing)))
      DA_CHECK_MSG(on_sheets.number_of_sheets == 1, "spacing " << spacing << ": " << on_sheets.number_of_sheets
                                                               << " sheets, expected 1 (the square in the hole)");
    // Along a strip of 100, the square in the hole keeps the strip as long as the frame.
    Options strip = Options::strip(100);
    strip.piece_spacing = spacing;
    const Result along = PMP::nest_polygons(pieces, strip);
    if(valid_layout(pieces, along, strip, strip.allowed_rotations, "strip, spacing " + std::to_string(spacing)))
      // (99.5 and the masks' guard, a few 1e-7: the square beside the frame would make it 150.)
      DA_CHECK_MSG(along.strip_length < 99.5 + 1e-5, "spacing " << spacing << ": strip length " << along.strip_length
                                                             << ", expected 99.5 (the square in the hole)");
  }
}

void exact_fits_placed()
{
  section("a piece exactly as high as the strip, or as large as the sheet, is placed");
  const std::vector<Polygon_with_holes> pieces = { Polygon_with_holes(rectangle(3, 3, 10, 10)),
                                                   Polygon_with_holes(rectangle(0, 0, 30, 50)),
                                                   Polygon_with_holes(rectangle(5, 5, 20, 8)) };
  for(double spacing : { 0.0, 1.0 })
  {
    Options strip = Options::strip(50);
    strip.piece_spacing = spacing;
    const Result along = PMP::nest_polygons(pieces, strip);
    if(valid_layout(pieces, along, strip, strip.allowed_rotations, "strip of its height, spacing " + std::to_string(spacing)))
      DA_CHECK_MSG(along.strip_length < 30 + 20 + 2 * spacing + 1, "strip length " << along.strip_length);
    Options sheets = Options::sheets(50, 30);
    sheets.piece_spacing = spacing;
    const Result on_sheets = PMP::nest_polygons(pieces, sheets);
    if(valid_layout(pieces, on_sheets, sheets, sheets.allowed_rotations, "sheet of its size, spacing " + std::to_string(spacing)))
      DA_CHECK_MSG(on_sheets.number_of_sheets == 2, on_sheets.number_of_sheets << " sheets, expected 2");
  }
}

void known_densities()
{
  section("16 squares a little under a quarter of the side fill one sheet at 99 %");
  for(std::size_t n : { std::size_t(16), std::size_t(32) })
  {
    std::vector<Polygon_with_holes> squares;
    for(std::size_t i = 0; i < n; ++i)
      squares.emplace_back(rectangle(uniform(-100, 100), uniform(-100, 100), 24.9, 24.9));
    const Options options = Options::sheets(100, 100);
    const Result result = PMP::nest_polygons(squares, options);
    if(valid_layout(squares, result, options, options.allowed_rotations, std::to_string(n) + " squares"))
      DA_CHECK_MSG(result.number_of_sheets == n / 16 && result.density >= 0.99,
                   n << " squares: " << result.number_of_sheets << " sheets, density " << result.density);
    const Options strip = Options::strip(100);
    const Result along = PMP::nest_polygons(squares, strip);
    if(valid_layout(squares, along, strip, strip.allowed_rotations, std::to_string(n) + " squares along a strip"))
      DA_CHECK_MSG(along.density >= 0.99, n << " squares along a strip of 100: length " << along.strip_length
                                            << ", density " << along.density);
  }
}

void search_no_worse_than_greedy()
{
  section("the search never ends worse than its greedy start");
  const std::vector<Polygon_with_holes> pieces = random_pieces(70, 5, 35);
  Options greedy = Options::sheets(100, 80), searched = greedy;
  greedy.number_of_evaluations = 2;
  searched.number_of_evaluations = 200;
  const Result a = PMP::nest_polygons(pieces, greedy), b = PMP::nest_polygons(pieces, searched);
  DA_CHECK_MSG(a && b && b.number_of_sheets <= a.number_of_sheets,
               "sheets: greedy " << a.number_of_sheets << ", searched " << b.number_of_sheets);
  Options strip_greedy = Options::strip(50), strip_searched = strip_greedy;
  strip_greedy.number_of_evaluations = 2;
  strip_searched.number_of_evaluations = 200;
  const Result c = PMP::nest_polygons(pieces, strip_greedy), d = PMP::nest_polygons(pieces, strip_searched);
  // The search compares lengths in cells; the exact lengths may differ by less than a cell.
  const double cell = 50.0 / 256;
  DA_CHECK_MSG(c && d && d.strip_length <= c.strip_length + cell,
               "strip length: greedy " << c.strip_length << ", searched " << d.strip_length);
}

void bad_input_refused()
{
  section("bad input refused with its status");
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  const std::vector<Polygon_with_holes> good = random_pieces(4, 5, 20);
  struct Container_case { const char* what; Options options; Status expected; };
  std::vector<Container_case> cases;
  cases.push_back({ "zero sheet width", Options::sheets(0, 100), Status::INVALID_CONTAINER });
  cases.push_back({ "NaN sheet height", Options::sheets(100, nan), Status::INVALID_CONTAINER });
  cases.push_back({ "infinite strip height", Options::strip(inf), Status::INVALID_CONTAINER });
  cases.push_back({ "negative strip height", Options::strip(-3), Status::INVALID_CONTAINER });
  Options o = Options::sheets(100, 100);
  o.piece_spacing = -0.1;
  cases.push_back({ "negative spacing", o, Status::INVALID_SPACING });
  o.piece_spacing = nan;
  cases.push_back({ "NaN spacing", o, Status::INVALID_SPACING });
  o.piece_spacing = 0;
  o.allowed_rotations = { 0, inf };
  cases.push_back({ "infinite rotation", o, Status::INVALID_ROTATIONS });
  o.allowed_rotations = {};
  o.number_of_free_rotations = 0;
  cases.push_back({ "no rotation", o, Status::INVALID_ROTATIONS });
  for(const Container_case& c : cases)
  {
    const Result result = PMP::nest_polygons(good, c.options);
    DA_CHECK_MSG(result.status == c.expected && !result && result.sheet.empty(),
                 c.what << ": " << PMP::to_string(result.status) << ", expected " << PMP::to_string(c.expected));
  }

  struct Polygon_case { const char* what; Polygon_with_holes bad; Options options; Status expected; };
  Polygon bowtie;
  for(const auto& p : { K::Point_2(0, 0), K::Point_2(10, 10), K::Point_2(10, 0), K::Point_2(0, 10) })
    bowtie.push_back(p);
  Polygon two_points;
  two_points.push_back(K::Point_2(0, 0));
  two_points.push_back(K::Point_2(1, 0));
  Polygon_with_holes hole_outside(rectangle(0, 0, 10, 10));
  hole_outside.add_hole(rectangle(20, 20, 2, 2));
  Polygon_with_holes non_finite(rectangle(0, 0, 10, 10));
  non_finite.outer_boundary()[2] = K::Point_2(nan, 3);
  Polygon_with_holes infinite_hole = frame(0, 0, 10, 4);
  infinite_hole.holes_begin()->push_back(K::Point_2(5, inf));
  std::vector<Polygon_case> polygon_cases = {
    { "bow tie", Polygon_with_holes(bowtie), Options::sheets(100, 100), Status::NOT_SIMPLE_POLYGON },
    { "two points", Polygon_with_holes(two_points), Options::sheets(100, 100), Status::NOT_SIMPLE_POLYGON },
    { "hole outside", hole_outside, Options::sheets(100, 100), Status::NOT_SIMPLE_POLYGON },
    { "NaN coordinate", non_finite, Options::sheets(100, 100), Status::NON_FINITE_COORDINATE },
    { "infinite hole coordinate", infinite_hole, Options::strip(100), Status::NON_FINITE_COORDINATE },
    { "larger than the sheet", Polygon_with_holes(rectangle(0, 0, 150, 10)), Options::sheets(100, 100), Status::PIECE_TOO_LARGE },
    { "higher than the strip", Polygon_with_holes(rectangle(0, 0, 60, 120)), Options::strip(50), Status::PIECE_TOO_LARGE } };
  for(const Polygon_case& c : polygon_cases)
  {
    std::vector<Polygon_with_holes> pieces = good;
    pieces.insert(pieces.begin() + 2, c.bad);
    const Result result = PMP::nest_polygons(pieces, c.options);
    DA_CHECK_MSG(result.status == c.expected && result.offending_polygon == 2 && result.sheet.empty(),
                 c.what << ": " << PMP::to_string(result.status) << " for polygon " << result.offending_polygon
                        << ", expected " << PMP::to_string(c.expected) << " for polygon 2");
  }
  const Result none = PMP::nest_polygons(std::vector<Polygon>(), Options::sheets(10, 10));
  DA_CHECK_MSG(none && none.number_of_sheets == 0 && none.sheet.empty(), "no polygon: success, no sheet");
}

void deterministic()
{
  section("the same input twice gives the same layout to the last bit");
  std::vector<Polygon> pieces;
  for(int i = 0; i < 50; ++i)
    pieces.push_back(random_piece(uniform(4, 30)));
  for(const Options& options : { Options::sheets(120, 90), Options::strip(70) })
  {
    const Result a = PMP::nest_polygons(pieces, options), b = PMP::nest_polygons(pieces, options);
    bool same = a && b && a.sheet == b.sheet && a.rotation == b.rotation && a.number_of_sheets == b.number_of_sheets &&
                a.strip_length == b.strip_length;
    for(std::size_t i = 0; same && i < pieces.size(); ++i)
      same = a.translation[i] == b.translation[i];
    DA_CHECK_MSG(same, (options.container == Options::Container::STRIP ? "strip" : "sheets")
                         << ": density " << a.density << " and " << b.density);
  }
}

} // namespace

int main()
{
  exact_check_sees_overlap_and_spacing();
  sheets_and_strips_are_valid();
  hole_filled();
  exact_fits_placed();
  known_densities();
  search_no_worse_than_greedy();
  bad_input_refused();
  deterministic();
  return exit_code();
}
