// A user's program: a bumpy height field made piecewise developable, its developability measured
// before and after with the package's measures. Exits with 0 if the run succeeded and made the
// mesh more developable.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Polygon_mesh_processing/angle_defects.h>
#include <CGAL/Polygon_mesh_processing/developable_approximation.h>
#include <CGAL/version.h>

#include <cmath>
#include <cstdlib>
#include <iostream>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
namespace PMP = CGAL::Polygon_mesh_processing;

int main()
{
  Mesh mesh;
  const int n = 24;
  std::vector<Mesh::Vertex_index> grid;
  for(int i = 0; i <= n; ++i)
    for(int j = 0; j <= n; ++j)
    {
      const double x = double(i) / n, y = double(j) / n;
      grid.push_back(mesh.add_vertex(K::Point_3(x, y, 0.1 * std::sin(6 * x) * std::cos(5 * y))));
    }
  auto at = [&](int i, int j) { return grid[std::size_t(i * (n + 1) + j)]; };
  for(int i = 0; i < n; ++i)
    for(int j = 0; j < n; ++j)
    {
      mesh.add_face(at(i, j), at(i + 1, j), at(i + 1, j + 1));
      mesh.add_face(at(i, j), at(i + 1, j + 1), at(i, j + 1));
    }

  const PMP::Angle_defect_statistics before = PMP::angle_defect_statistics(mesh);
  const PMP::Developable_approximation_result result = PMP::developable_approximation(
    mesh, CGAL::parameters::developable_approximation_parameters().number_of_iterations(30).convergence_threshold(0));
  const PMP::Angle_defect_statistics after = PMP::angle_defect_statistics(mesh);
#ifdef CGAL_LINKED_WITH_TBB
  const char* tbb = "with TBB";
#else
  const char* tbb = "without TBB";
#endif
  std::cout << "CGAL " << CGAL_VERSION_STR << ", " << tbb << ": " << PMP::to_string(result.status) << ", "
            << result.number_of_iterations << " iterations, median angle defect " << before.median << " -> "
            << after.median << "\n";
  return result && after.median < 0.5 * before.median ? EXIT_SUCCESS : EXIT_FAILURE;
}
