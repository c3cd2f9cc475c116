// Properties of the nesting of flat pieces on sheets (nest_on_sheets() and place()), checked on
// what they return, not on how they search, so that they hold for any correct nesting:
// - known answers: k x m equal rectangles a little smaller than W/k x H/m take exactly
//   ceil(N / (k m)) sheets; pieces whose total area exceeds a sheet take at least
//   ceil(total / sheet area) sheets;
// - every placed polygon lies inside its sheet [0, W] x [0, H], compared exactly;
// - the spacing, measured exactly (exact kernel): any two polygons on the same sheet are at least
//   `spacing` apart, and neither lies inside the other; with spacing 0, their interiors are
//   disjoint (touching is allowed);
// - a piece larger than the sheet in every orientation: PIECE_TOO_LARGE, its index and its
//   min-area rectangle;
// - a piece that fits the sheet only exactly (its size, or turned a quarter): a sheet of its own;
// - INVALID_INPUT for a non-finite or non-positive sheet side, a negative or NaN spacing, a
//   non-finite coordinate;
// - determinism (the same input twice, the same result to the last bit) and proper rotations
//   (place() keeps the signed area and the distances: no mirroring).

#include "developable_test_checks.h"

#include <CGAL/Polygon_mesh_processing/internal/Cut_pattern/sheet_nesting.h>

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Polygon_2_algorithms.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <random>
#include <string>
#include <vector>

namespace nesting = CGAL::Polygon_mesh_processing::internal::Cut_pattern;
typedef nesting::Nesting_result Result;
typedef Result::Outcome Outcome;
typedef nesting::Point_2d Point;
typedef nesting::Polyline_2d Polygon;
typedef CGAL::Exact_predicates_exact_constructions_kernel EK;
using namespace developable_test;

namespace {

// ------------------------------------------------------------------------------------------------
// Pieces.

std::mt19937_64 random_engine(20260101);

// Uniform in [a, b), from the engine's bits (the standard fixes them, unlike its distributions).
double uniform(double a, double b) { return a + (b - a) * (double(random_engine() >> 11) / 9007199254740992.0); }

Polygon moved(Polygon polygon, double angle, double dx, double dy)
{
  const double c = std::cos(angle), s = std::sin(angle);
  for(Point& p : polygon)
    p = { { c * p[0] - s * p[1] + dx, s * p[0] + c * p[1] + dy } };
  return polygon;
}

// Somewhere else, turned anyhow: the nesting must not rely on the input's position.
Polygon anywhere(const Polygon& polygon)
{
  const double angle = uniform(0, 2 * CGAL_PI), dx = uniform(-500, 500), dy = uniform(-500, 500);
  return moved(polygon, angle, dx, dy);
}

Polygon rectangle(double width, double height)
{
  return { { { 0, 0 } }, { { width, 0 } }, { { width, height } }, { { 0, height } } };
}

// Counterclockwise, simple: a convex polygon on an ellipse, or a star-shaped one.
Polygon random_piece(double size)
{
  Polygon polygon;
  const int n = 3 + int(random_engine() % 14);
  if(random_engine() % 2 == 0)
  {
    std::vector<double> angles;
    for(int i = 0; i < n; ++i)
      angles.push_back(uniform(0, 2 * CGAL_PI));
    std::sort(angles.begin(), angles.end());
    angles.erase(std::unique(angles.begin(), angles.end()), angles.end());
    const double a = size * uniform(0.15, 0.5), b = size * uniform(0.15, 0.5);
    for(double t : angles)
      polygon.push_back({ { a * std::cos(t), b * std::sin(t) } });
    if(polygon.size() < 3)
      return rectangle(size / 2, size / 3);
  }
  else
    for(int i = 0; i < n + 3; ++i)
    {
      const double t = 2 * CGAL_PI * (i + uniform(0, 0.7)) / (n + 3), r = size * uniform(0.1, 0.5);
      polygon.push_back({ { r * std::cos(t), r * std::sin(t) } });
    }
  return anywhere(polygon);
}

std::vector<Polygon> random_pieces(std::size_t n, double smallest, double largest)
{
  std::vector<Polygon> pieces;
  for(std::size_t i = 0; i < n; ++i)
    pieces.push_back(random_piece(uniform(smallest, largest)));
  return pieces;
}

std::vector<Polygon> placed_pieces(const std::vector<Polygon>& pieces, const Result& result)
{
  std::vector<Polygon> placed;
  for(std::size_t i = 0; i < pieces.size(); ++i)
    placed.push_back(nesting::place(pieces[i], result.rotation[i], result.translation[i]));
  return placed;
}

bool well_formed(const std::vector<Polygon>& pieces, const Result& result)
{
  if(!result || result.sheet.size() != pieces.size() || result.rotation.size() != pieces.size() ||
     result.translation.size() != pieces.size())
    return false;
  for(std::size_t s : result.sheet)
    if(s >= result.number_of_sheets)
      return false;
  return true;
}

// ------------------------------------------------------------------------------------------------
// Exact measures.

// Coordinates are doubles, exact numbers: comparing them with the sheet's sides is exact.
bool inside_sheet(const Polygon& polygon, double width, double height)
{
  for(const Point& p : polygon)
    if(!(p[0] >= 0 && p[0] <= width && p[1] >= 0 && p[1] <= height))
      return false;
  return true;
}

struct Exact_polygon
{
  std::vector<EK::Point_2> points;
  double min_x, min_y, max_x, max_y; // its box, exact (the coordinates themselves)
};

Exact_polygon exact(const Polygon& polygon)
{
  Exact_polygon e;
  e.min_x = e.min_y = std::numeric_limits<double>::infinity();
  e.max_x = e.max_y = -e.min_x;
  for(const Point& p : polygon)
  {
    e.points.emplace_back(p[0], p[1]);
    e.min_x = (std::min)(e.min_x, p[0]);
    e.max_x = (std::max)(e.max_x, p[0]);
    e.min_y = (std::min)(e.min_y, p[1]);
    e.max_y = (std::max)(e.max_y, p[1]);
  }
  return e;
}

// The boxes [a_min, a_max] and [b_min, b_max] (along one axis) are more than `gap` apart, exactly.
bool farther_than(double a_min, double a_max, double b_min, double b_max, const EK::FT& gap)
{
  return EK::FT(a_min) - EK::FT(b_max) > gap || EK::FT(b_min) - EK::FT(a_max) > gap;
}

bool strictly_inside(const EK::Point_2& p, const Exact_polygon& polygon)
{
  return CGAL::bounded_side_2(polygon.points.begin(), polygon.points.end(), p, EK()) == CGAL::ON_BOUNDED_SIDE;
}

// The smallest distance between the boundaries of a and b is >= spacing (spacing^2 as an exact
// number made from the double), and neither lies inside the other. With spacing 0, touching is
// allowed but not crossing: no two edges cross properly, and no vertex or edge midpoint of one
// lies strictly inside the other.
bool apart(const Exact_polygon& a, const Exact_polygon& b, double spacing)
{
  const EK::FT gap(spacing), squared_gap = gap * gap;
  if(farther_than(a.min_x, a.max_x, b.min_x, b.max_x, gap) || farther_than(a.min_y, a.max_y, b.min_y, b.max_y, gap))
    return true;
  const std::size_t na = a.points.size(), nb = b.points.size();
  for(std::size_t i = 0; i < na; ++i)
  {
    const EK::Segment_2 e(a.points[i], a.points[(i + 1) % na]);
    for(std::size_t j = 0; j < nb; ++j)
    {
      const EK::Segment_2 f(b.points[j], b.points[(j + 1) % nb]);
      if(spacing > 0)
      {
        if(CGAL::squared_distance(e, f) < squared_gap)
          return false;
        continue;
      }
      const int o1 = int(CGAL::orientation(e.source(), e.target(), f.source()));
      const int o2 = int(CGAL::orientation(e.source(), e.target(), f.target()));
      const int o3 = int(CGAL::orientation(f.source(), f.target(), e.source()));
      const int o4 = int(CGAL::orientation(f.source(), f.target(), e.target()));
      if(o1 * o2 < 0 && o3 * o4 < 0)
        return false;
    }
  }
  for(int side = 0; side < 2; ++side)
  {
    const Exact_polygon& p = side == 0 ? a : b;
    const Exact_polygon& q = side == 0 ? b : a;
    for(std::size_t i = 0; i < p.points.size(); ++i)
      if(strictly_inside(p.points[i], q) ||
         (spacing == 0 && strictly_inside(CGAL::midpoint(p.points[i], p.points[(i + 1) % p.points.size()]), q)))
        return false;
  }
  return true;
}

// The pairs of pieces on the same sheet closer than `spacing` (or overlapping).
std::size_t pairs_too_close(const std::vector<Polygon>& placed, const Result& result, double spacing)
{
  std::vector<Exact_polygon> exact_pieces;
  for(const Polygon& polygon : placed)
    exact_pieces.push_back(exact(polygon));
  std::size_t too_close = 0;
  for(std::size_t i = 0; i < placed.size(); ++i)
    for(std::size_t j = i + 1; j < placed.size(); ++j)
      if(result.sheet[i] == result.sheet[j] && !apart(exact_pieces[i], exact_pieces[j], spacing))
        ++too_close;
  return too_close;
}

std::size_t pieces_outside(const std::vector<Polygon>& placed, double width, double height)
{
  std::size_t outside = 0;
  for(const Polygon& polygon : placed)
    outside += inside_sheet(polygon, width, height) ? 0 : 1;
  return outside;
}

// The shoelace formula about the first vertex, so that a polygon far from the origin loses no
// digits: a mirrored placement changes the sign, rounding only the last digits.
double signed_area_about_first_vertex(const Polygon& polygon)
{
  double twice = 0;
  for(std::size_t k = 1; k + 1 < polygon.size(); ++k)
    twice += (polygon[k][0] - polygon[0][0]) * (polygon[k + 1][1] - polygon[0][1]) -
             (polygon[k + 1][0] - polygon[0][0]) * (polygon[k][1] - polygon[0][1]);
  return twice / 2;
}

bool same_bits(const Result& a, const Result& b)
{
  if(a.outcome != b.outcome || a.number_of_sheets != b.number_of_sheets || a.sheet != b.sheet ||
     a.rotation.size() != b.rotation.size() || a.translation.size() != b.translation.size())
    return false;
  for(std::size_t i = 0; i < a.rotation.size(); ++i)
    if(!(a.rotation[i] == b.rotation[i] && a.translation[i][0] == b.translation[i][0] &&
         a.translation[i][1] == b.translation[i][1]))
      return false;
  return true;
}

// ------------------------------------------------------------------------------------------------
// Checks.

// The raster is conservative: a piece w wide may cover floor(w / cell) + 1 cells, so tiles exactly
// W/k wide could need k cells more than a row has. The cells are at most 1/1024 of the sheet's
// longer side (Polygon_nesting/raster_nesting.h: 1024 or 2048 cells along it, fewer along the shorter side only
// when that is finer): tiles one such cell narrower and lower than W/k x H/m fit k x m to a sheet.
void equal_rectangles_tile_sheets()
{
  section("equal rectangles a cell smaller than W/k x H/m tile ceil(N / (k m)) sheets");
  struct Case { double width, height; int k, m; std::size_t n; };
  const Case cases[] = { { 100, 100, 4, 4, 16 }, { 100, 100, 4, 4, 35 }, { 300, 100, 5, 2, 23 },
                         { 130, 210, 2, 6, 12 }, { 1000, 70, 8, 1, 17 }, { 64, 96, 3, 3, 1 } };
  for(const Case& c : cases)
  {
    const double margin = (std::max)(c.width, c.height) / 1024;
    std::vector<Polygon> tiles;
    for(std::size_t i = 0; i < c.n; ++i)
      tiles.push_back(anywhere(rectangle(c.width / c.k - margin, c.height / c.m - margin)));
    const Result result = nesting::nest_on_sheets(tiles, c.width, c.height, 0);
    const std::size_t per_sheet = std::size_t(c.k * c.m), expected = (c.n + per_sheet - 1) / per_sheet;
    DA_CHECK_MSG(well_formed(tiles, result) && result.number_of_sheets == expected,
                 c.n << " tiles, " << c.k << " x " << c.m << " to a " << c.width << " x " << c.height
                     << " sheet: " << result.number_of_sheets << " sheets, expected " << expected);
    if(!result)
      continue;
    const std::vector<Polygon> placed = placed_pieces(tiles, result);
    DA_CHECK_MSG(pieces_outside(placed, c.width, c.height) == 0 && pairs_too_close(placed, result, 0) == 0,
                 c.n << " tiles inside their sheets, without overlap");
  }
}

void sheets_at_least_total_area()
{
  section("pieces whose total area exceeds a sheet take at least ceil(total / sheet area) sheets");
  const double width = 120, height = 80;
  for(int trial = 0; trial < 3; ++trial)
  {
    std::vector<Polygon> pieces = random_pieces(40, 20, 45);
    pieces.push_back(anywhere(rectangle(70, 50)));
    pieces.push_back(anywhere(rectangle(100, 10)));
    double total = 0;
    for(const Polygon& p : pieces)
      total += std::abs(nesting::signed_area(p));
    const Result result = nesting::nest_on_sheets(pieces, width, height, 1);
    const std::size_t lower_bound = std::size_t(std::ceil(total / (width * height)));
    DA_CHECK_MSG(well_formed(pieces, result) && lower_bound >= 2 && result.number_of_sheets >= lower_bound,
                 "total area " << total << " on " << width << " x " << height << ": " << result.number_of_sheets
                               << " sheets, at least " << lower_bound);
  }
}

void pieces_inside_sheets_and_apart()
{
  section("every placed piece inside its sheet, any two on a sheet at least the spacing apart (exact)");
  struct Case { double width, height, spacing; std::size_t n; double smallest, largest; };
  // Enough pieces for two to four sheets each, so that the sheets are crowded.
  const Case cases[] = { { 100, 100, 0, 180, 5, 30 },   { 100, 100, 0.7, 180, 5, 30 }, { 250, 100, 3, 120, 8, 40 },
                         { 60, 180, 0.05, 150, 3, 25 }, { 400, 50, 6, 60, 5, 45 },     { 100, 100, 12, 25, 10, 40 },
                         { 90, 90, 0, 400, 2, 12 } };
  for(const Case& c : cases)
  {
    const std::vector<Polygon> pieces = random_pieces(c.n, c.smallest, c.largest);
    const Result result = nesting::nest_on_sheets(pieces, c.width, c.height, c.spacing);
    const std::string what = std::to_string(c.n) + " pieces on " + std::to_string(int(c.width)) + " x " +
                             std::to_string(int(c.height)) + ", spacing " + std::to_string(c.spacing);
    DA_CHECK_MSG(well_formed(pieces, result), what << ": placed on " << result.number_of_sheets << " sheets");
    if(!result)
      continue;
    const std::vector<Polygon> placed = placed_pieces(pieces, result);
    const std::size_t outside = pieces_outside(placed, c.width, c.height);
    DA_CHECK_MSG(outside == 0, what << ": " << outside << " outside");
    const std::size_t close = pairs_too_close(placed, result, c.spacing);
    DA_CHECK_MSG(close == 0, what << ": " << close << " pairs closer than the spacing");
  }
}

void piece_too_large()
{
  section("a piece larger than the sheet in every orientation: PIECE_TOO_LARGE, its index and its min-area rectangle");
  // 150 x 10 fits a 100 x 100 square in no orientation: along a diagonal it would need
  // (150 + 10) / sqrt(2) = 113 > 100.
  std::vector<Polygon> pieces = random_pieces(3, 10, 30);
  pieces.push_back(anywhere(rectangle(150, 10)));
  pieces.push_back(random_piece(20));
  const Result result = nesting::nest_on_sheets(pieces, 100, 100, 0.5);
  DA_CHECK(!result);
  DA_CHECK(result.outcome == Outcome::PIECE_TOO_LARGE);
  DA_CHECK_EQ(result.too_large_piece, std::size_t(3));
  DA_CHECK_MSG(std::abs(result.too_large_width - 150) < 1e-9 && std::abs(result.too_large_height - 10) < 1e-9,
               result.too_large_width << " x " << result.too_large_height << ", expected 150 x 10");

  // Wider than the sheet on both of its sides; the index stays valid when it is the only piece.
  const std::vector<Polygon> one = { anywhere(rectangle(80, 130)) };
  const Result alone = nesting::nest_on_sheets(one, 120, 70, 0);
  DA_CHECK(alone.outcome == Outcome::PIECE_TOO_LARGE && alone.too_large_piece < one.size());
  DA_CHECK_MSG(std::abs(alone.too_large_width - 130) < 1e-9 && std::abs(alone.too_large_height - 80) < 1e-9,
               alone.too_large_width << " x " << alone.too_large_height << ", expected 130 x 80");
}

// A rectangle the size of the sheet fits it exactly, but not once rounded out to cells.
void exact_fit_gets_a_sheet_alone()
{
  section("a piece that fits the sheet only exactly gets a sheet of its own");
  const double width = 100, height = 60;
  const Polygon as_large = rectangle(width, height);
  const Polygon turned = moved(rectangle(height, width), 0, 7, -3); // needs a quarter turn
  for(int variant = 0; variant < 2; ++variant)
    for(double spacing : { 0.0, 2.0 })
    {
      std::vector<Polygon> pieces = random_pieces(12, 5, 25);
      const std::size_t big = 5;
      pieces.insert(pieces.begin() + big, variant == 0 ? as_large : turned);
      const Result result = nesting::nest_on_sheets(pieces, width, height, spacing);
      const std::string what = std::string(variant == 0 ? "the sheet's size" : "turned a quarter") + ", spacing " +
                               std::to_string(spacing);
      DA_CHECK_MSG(well_formed(pieces, result), what << ": placed on " << result.number_of_sheets << " sheets");
      if(!result)
        continue;
      const std::vector<Polygon> placed = placed_pieces(pieces, result);
      std::size_t sharing = 0;
      for(std::size_t i = 0; i < pieces.size(); ++i)
        sharing += i != big && result.sheet[i] == result.sheet[big] ? 1 : 0;
      DA_CHECK_MSG(inside_sheet(placed[big], width, height), what << ": inside its sheet");
      DA_CHECK_MSG(sharing == 0 && result.number_of_sheets >= 2,
                   what << ": " << sharing << " other pieces on its sheet, " << result.number_of_sheets << " sheets");
      DA_CHECK_MSG(pieces_outside(placed, width, height) == 0 && pairs_too_close(placed, result, spacing) == 0,
                   what << ": the others inside their sheets and apart");
    }
}

void invalid_input()
{
  section("INVALID_INPUT for a bad sheet, spacing or coordinate");
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  const std::vector<Polygon> pieces = random_pieces(4, 5, 20);
  struct Case { const char* what; double width, height, spacing; };
  const Case cases[] = { { "NaN width", nan, 100, 0 },      { "infinite height", 100, inf, 0 },
                         { "zero width", 0, 100, 0 },       { "negative height", 100, -5, 0 },
                         { "negative spacing", 100, 100, -0.1 }, { "NaN spacing", 100, 100, nan },
                         { "infinite spacing", 100, 100, inf } };
  for(const Case& c : cases)
  {
    const Result result = nesting::nest_on_sheets(pieces, c.width, c.height, c.spacing);
    DA_CHECK_MSG(result.outcome == Outcome::INVALID_INPUT && !result, c.what);
  }
  const double bad_values[] = { nan, inf, -inf };
  for(int b = 0; b < 3; ++b)
  {
    const double bad = bad_values[b];
    std::vector<Polygon> with_bad = pieces;
    with_bad[2][1][std::size_t(b % 2)] = bad;
    const Result result = nesting::nest_on_sheets(with_bad, 100, 100, 1);
    DA_CHECK_MSG(result.outcome == Outcome::INVALID_INPUT && !result, "a coordinate " << bad);
  }
  const Result none = nesting::nest_on_sheets({}, 100, 100, 0);
  DA_CHECK_MSG(none.outcome == Outcome::PLACED && none.sheet.empty(), "no piece is valid input");
}

void deterministic_proper_rotations()
{
  section("the same input gives the same result; placements are proper rigid motions");
  const std::vector<Polygon> pieces = random_pieces(80, 3, 35);
  const Result first = nesting::nest_on_sheets(pieces, 150, 110, 1.5);
  const Result second = nesting::nest_on_sheets(pieces, 150, 110, 1.5);
  DA_CHECK(well_formed(pieces, first));
  DA_CHECK_MSG(same_bits(first, second), "two runs, " << first.number_of_sheets << " sheets each");
  if(!first)
    return;
  double worst_area = 0, worst_length = 0;
  for(std::size_t i = 0; i < pieces.size(); ++i)
  {
    const Polygon placed = nesting::place(pieces[i], first.rotation[i], first.translation[i]);
    const double area = signed_area_about_first_vertex(pieces[i]);
    worst_area = (std::max)(worst_area, std::abs(signed_area_about_first_vertex(placed) - area) / std::abs(area));
    for(std::size_t k = 0; k < placed.size(); ++k)
    {
      const std::size_t l = (k + 1) % placed.size();
      const double before = std::hypot(pieces[i][l][0] - pieces[i][k][0], pieces[i][l][1] - pieces[i][k][1]);
      const double after = std::hypot(placed[l][0] - placed[k][0], placed[l][1] - placed[k][1]);
      worst_length = (std::max)(worst_length, std::abs(after - before) / before);
    }
  }
  DA_CHECK_MSG(worst_area < 1e-9, "signed area kept (no mirroring): worst relative change " << worst_area);
  DA_CHECK_MSG(worst_length < 1e-9, "edge lengths kept: worst relative change " << worst_length);
}

} // namespace

int main()
{
  equal_rectangles_tile_sheets();
  sheets_at_least_total_area();
  pieces_inside_sheets_and_apart();
  piece_too_large();
  exact_fit_gets_a_sheet_alone();
  invalid_input();
  deterministic_proper_rotations();
  return exit_code();
}
