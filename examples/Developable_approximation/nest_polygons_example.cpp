// True-shape nesting of plain polygons, as a CAD pipeline's own parts: L-shaped brackets and
// plates with a round hole (into which small parts may go), nested on 500 x 300 mm sheets at
// 2 mm spacing, in quarter turns; each part's sheet, rotation and translation are printed.
// Usage: nest_polygons_example
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_2.h>
#include <CGAL/Polygon_with_holes_2.h>
#include <CGAL/Polygon_mesh_processing/nest_polygons.h>

#include <cmath>
#include <cstdlib>
#include <iostream>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Polygon_2<K> Polygon;
typedef CGAL::Polygon_with_holes_2<K> Polygon_with_holes;
namespace PMP = CGAL::Polygon_mesh_processing;

int main()
{
  std::vector<Polygon_with_holes> parts;
  for(int i = 0; i < 6; ++i) // L-shaped brackets, 200 x 120 mm, 40 mm wide
  {
    Polygon l;
    for(const auto& p : { K::Point_2(0, 0), K::Point_2(200, 0), K::Point_2(200, 40), K::Point_2(40, 40),
                          K::Point_2(40, 120), K::Point_2(0, 120) })
      l.push_back(p);
    parts.emplace_back(l);
  }
  for(int i = 0; i < 3; ++i) // 160 mm square plates with a 100 mm hole (a 48-gon)
  {
    Polygon square, hole;
    for(const auto& p : { K::Point_2(0, 0), K::Point_2(160, 0), K::Point_2(160, 160), K::Point_2(0, 160) })
      square.push_back(p);
    for(int k = 0; k < 48; ++k)
      hole.push_back(K::Point_2(80 + 50 * std::cos(2 * CGAL_PI * k / 48), 80 + 50 * std::sin(2 * CGAL_PI * k / 48)));
    Polygon_with_holes plate(square);
    plate.add_hole(hole);
    parts.push_back(plate);
  }
  for(int i = 0; i < 8; ++i) // small 30 x 30 mm tabs, which fit in the holes
  {
    Polygon tab;
    for(const auto& p : { K::Point_2(0, 0), K::Point_2(30, 0), K::Point_2(30, 30), K::Point_2(0, 30) })
      tab.push_back(p);
    parts.emplace_back(tab);
  }

  PMP::Polygon_nesting_options options = PMP::Polygon_nesting_options::sheets(500, 300);
  options.piece_spacing = 2;
  const PMP::Polygon_nesting_result layout = PMP::nest_polygons(parts, options);
  if(!layout)
  {
    std::cerr << "Not nested (" << PMP::to_string(layout.status) << "), polygon " << layout.offending_polygon << "\n";
    return EXIT_FAILURE;
  }
  std::cout << parts.size() << " parts on " << layout.number_of_sheets << " sheets, " << 100 * layout.density
            << " % of their area used\n";
  for(std::size_t i = 0; i < parts.size(); ++i)
    std::cout << "part " << i << ": sheet " << layout.sheet[i] << ", turned " << layout.rotation[i] << " degrees, moved by ("
              << layout.translation[i][0] << ", " << layout.translation[i][1] << ")\n";
  return EXIT_SUCCESS;
}
