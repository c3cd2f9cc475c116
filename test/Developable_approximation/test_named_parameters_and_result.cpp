// Properties:
// - chains that mix this package's named parameters with CGAL's compile, in any order and from
//   any start (a package parameter, a CGAL parameter, developable_approximation_parameters()),
//   and every value takes effect;
// - CGAL's vertex_point_map, geom_traits and sparse_linear_solver parameters are honoured;
// - the convergence test waits for the minimum cone angle, then stops at the first iteration
//   below the threshold;
// - the result reports the iterations done, the convergence, the final cone angle, the last
//   displacement in the normalised frame (the mesh scaled to a unit-diameter bounding sphere) and
//   the normalisation, which gives that displacement in the mesh's units;
// - a stateful visitor passed with std::ref is the one called.

#include "developable_test_meshes.h"

#include <CGAL/Eigen_solver_traits.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <Eigen/SparseCholesky>

#include <functional>
#include <type_traits>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
typedef Mesh::Vertex_index Vertex;
using namespace developable_test;
typedef PMP::Developable_approximation_iteration Iteration;

namespace {

// Records what the visitor sees.
struct Recorder
{
  std::vector<Iteration>* seen;
  bool operator()(const Iteration& it) const
  {
    seen->push_back(it);
    return true;
  }
};

double min_cone_angle(const std::vector<Iteration>& seen)
{
  double m = HUGE_VAL;
  for(const Iteration& it : seen)
    m = (std::min)(m, it.cone_angle);
  return m;
}

Mesh noisy_cylinder() { return to_surface_mesh<K::Point_3>(add_noise(make_cylinder(32, 16), 0.015)); }

// The types: a chain started by this package keeps its type through CGAL's members.
template <typename T>
constexpr bool is_package_pack = false;
template <typename T, typename Tag, typename Base>
constexpr bool is_package_pack<PMP::Developable_approximation_named_parameters<T, Tag, Base>> = true;

void compile_time()
{
  section("compile time");
  Mesh mesh;
  Mesh::Property_map<Vertex, bool> m = mesh.add_property_map<Vertex, bool>("v:fixed", false).first;
  auto chain = CGAL::parameters::minimum_cone_angle(5).neighborhood_radius(0.05).number_of_iterations(7)
                 .vertex_is_constrained_map(m).convergence_threshold(0);
  static_assert(is_package_pack<decltype(chain)>, "a package chain keeps its type after CGAL parameters");
  auto from_empty = CGAL::parameters::developable_approximation_parameters().number_of_iterations(7).minimum_cone_angle(5);
  static_assert(is_package_pack<decltype(from_empty)>, "developable_approximation_parameters() starts a package chain");
  auto via_pmp = CGAL::Polygon_mesh_processing::parameters::initial_cone_angle(30).cone_angle_decay(0.9);
  static_assert(is_package_pack<decltype(via_pmp)>, "the PMP alias of CGAL::parameters has them too");
}

void chains_take_effect()
{
  section("mixed chains take effect");
  const Mesh input = noisy_cylinder();

  // Package parameter first, CGAL parameters after, then package parameters again.
  {
    Mesh mesh = input;
    Mesh::Property_map<Vertex, bool> m = mesh.add_property_map<Vertex, bool>("v:fixed", false).first;
    for(Vertex v : vertices(mesh))
      m[v] = (std::size_t(v) % 5 == 0);
    const std::vector<Vec> before = points_of(mesh);
    std::vector<Iteration> seen;
    const PMP::Developable_approximation_result r = PMP::developable_approximation(
      mesh, CGAL::parameters::minimum_cone_angle(5).neighborhood_radius(0.05).number_of_iterations(7)
              .vertex_is_constrained_map(m).convergence_threshold(0).cone_angle_decay(0.5)
              .visitor(Recorder{ &seen }));
    DA_CHECK_MSG(r && r.number_of_iterations == 7 && seen.size() == 7, describe(r));
    // 25, 12.5, 6.25, then the minimum 5.
    DA_CHECK_MSG(!seen.empty() && seen[1].cone_angle == 12.5 && seen[3].cone_angle == 5 &&
                   min_cone_angle(seen) == 5,
                 "smallest cone angle " << min_cone_angle(seen));
    bool kept = true;
    for(Vertex v : vertices(mesh))
      if(m[v])
        kept = kept && bitwise_equal({ before[std::size_t(v)] }, { points_of(mesh)[std::size_t(v)] });
    DA_CHECK_MSG(kept, "the constrained vertices keep their points");

    // neighborhood_radius took effect: the neighbourhoods are smaller than with the default 0.1.
    Mesh other = input;
    std::vector<Iteration> seen_default;
    PMP::developable_approximation(
      other, CGAL::parameters::minimum_cone_angle(5).number_of_iterations(1).visitor(Recorder{ &seen_default }));
    DA_CHECK_MSG(!seen_default.empty() && seen_default[0].mean_neighborhood_size > 1.5 * seen[0].mean_neighborhood_size,
                 "mean neighbourhood size r = 0.1: " << seen_default[0].mean_neighborhood_size
                                                     << ", r = 0.05: " << seen[0].mean_neighborhood_size);
  }

  // A plain CGAL chain (it cannot disable the convergence test: the input is noisier, so that
  // every iteration moves a vertex by more than the default threshold 1e-3).
  {
    const Mesh rough = to_surface_mesh<K::Point_3>(add_noise(make_cylinder(32, 16), 0.08));
    Mesh mesh = rough;
    const PMP::Developable_approximation_result r =
      PMP::developable_approximation(mesh, CGAL::parameters::number_of_iterations(7));
    DA_CHECK_MSG(r && r.number_of_iterations == 7 && !r.converged, describe(r));
    std::vector<Iteration> seen;
    Mesh again = rough;
    const PMP::Developable_approximation_result r2 = PMP::developable_approximation(
      again, CGAL::parameters::number_of_iterations(7).visitor(Recorder{ &seen }));
    DA_CHECK_MSG(r2 && seen.size() == 7 && seen.front().cone_angle == 25, describe(r2));
    std::cout << "  displacements:";
    for(const Iteration& it : seen)
      std::cout << " " << it.max_displacement;
    std::cout << "\n";
    DA_CHECK(bitwise_equal(points_of(mesh), points_of(again)));
  }

  // An empty package chain, continued with CGAL's and then the package's parameters.
  {
    Mesh mesh = input;
    std::vector<Iteration> seen;
    const PMP::Developable_approximation_result r = PMP::developable_approximation(
      mesh, CGAL::parameters::developable_approximation_parameters().number_of_iterations(7).minimum_cone_angle(5)
              .initial_cone_angle(40).cone_angle_decay(0.5).convergence_threshold(0).visitor(Recorder{ &seen }));
    DA_CHECK_MSG(r && r.number_of_iterations == 7 && seen.size() == 7, describe(r));
    DA_CHECK_MSG(!seen.empty() && seen.front().cone_angle == 40 && seen[1].cone_angle == 20 &&
                   min_cone_angle(seen) == 5,
                 "first " << (seen.empty() ? 0. : seen.front().cone_angle) << ", smallest " << min_cone_angle(seen));
  }

  // The other package parameters change the result.
  {
    Mesh reference = input;
    PMP::developable_approximation(reference, CGAL::parameters::convergence_threshold(0).number_of_iterations(5));
    const std::vector<Vec> expected = points_of(reference);
    auto differs = [&](const std::string& name, Mesh mesh, const auto& np) {
      const PMP::Developable_approximation_result r = PMP::developable_approximation(mesh, np);
      const double d = max_distance(expected, points_of(mesh));
      DA_CHECK_MSG(r && d > 1e-7, name << " changes the result by " << d);
    };
    differs("weight_falloff(0.5)", input, CGAL::parameters::weight_falloff(0.5).convergence_threshold(0).number_of_iterations(5));
    differs("position_weight(1)", input, CGAL::parameters::position_weight(1).convergence_threshold(0).number_of_iterations(5));
    differs("fairing_weight(1e-2)", input, CGAL::parameters::fairing_weight(1e-2).convergence_threshold(0).number_of_iterations(5));
    differs("initial_cone_angle(10)", input, CGAL::parameters::initial_cone_angle(10).convergence_threshold(0).number_of_iterations(5));
    differs("neighborhood_radius(0.2)", input, CGAL::parameters::neighborhood_radius(0.2).convergence_threshold(0).number_of_iterations(5));
    // A radius in mean edge lengths is that multiple of the mean edge length in the normalised
    // frame (centroid of the vertices at the origin, farthest vertex at 0.5), measured here.
    {
      const std::vector<Vec> points = points_of(input);
      Vec center = Vec::Zero();
      for(const Vec& p : points)
        center += p;
      center /= double(points.size());
      double farthest = 0;
      for(const Vec& p : points)
        farthest = (std::max)(farthest, (p - center).norm());
      double length = 0;
      for(auto e : edges(input))
        length += (points[source(e, input).idx()] - points[target(e, input).idx()]).norm();
      const double mean_edge = length / double(num_edges(input)) * 0.5 / farthest;
      Mesh absolute = input, relative = input;
      PMP::developable_approximation(absolute, CGAL::parameters::neighborhood_radius(6 * mean_edge)
                                                 .convergence_threshold(0).number_of_iterations(5));
      PMP::developable_approximation(relative, CGAL::parameters::neighborhood_radius_in_edge_lengths(6)
                                                 .neighborhood_radius(0.3) // replaced by the relative radius
                                                 .convergence_threshold(0).number_of_iterations(5));
      std::cout << "  mean edge length " << mean_edge << " (normalised), r = 6 of them = " << 6 * mean_edge << "\n";
      DA_CHECK_LT(max_distance(points_of(absolute), points_of(relative)), 1e-12);
      DA_CHECK_GT(max_distance(points_of(absolute), expected), 1e-7); // not the default radius
    }
    // The same values as the defaults give the same points.
    Mesh same = input;
    PMP::developable_approximation(
      same, CGAL::parameters::minimum_cone_angle(2.5).initial_cone_angle(25).cone_angle_decay(0.95)
              .neighborhood_radius(0.1).weight_falloff(2).position_weight(1e-3).fairing_weight(1e-5)
              .convergence_threshold(0).number_of_iterations(5));
    DA_CHECK_MSG(bitwise_equal(expected, points_of(same)), "the defaults, given explicitly");
  }
}

void cgal_parameters()
{
  section("CGAL's vertex_point_map, geom_traits, sparse_linear_solver");
  const Mesh input = noisy_cylinder();
  Mesh reference = input;
  const auto np = CGAL::parameters::convergence_threshold(0).number_of_iterations(10);
  PMP::developable_approximation(reference, np);
  const std::vector<Vec> expected = points_of(reference);

  // The points of another property map are deformed; the mesh's own points are not.
  Mesh mesh = input;
  Mesh::Property_map<Vertex, K::Point_3> other = mesh.add_property_map<Vertex, K::Point_3>("v:other").first;
  for(Vertex v : vertices(mesh))
    other[v] = mesh.point(v);
  const std::vector<Vec> own = points_of(mesh);
  const PMP::Developable_approximation_result r =
    PMP::developable_approximation(mesh, np.vertex_point_map(other).geom_traits(K()));
  DA_CHECK_MSG(bool(r), describe(r));
  std::vector<Vec> deformed;
  for(Vertex v : vertices(mesh))
    deformed.push_back(Vec{ other[v].x(), other[v].y(), other[v].z() });
  DA_CHECK(bitwise_equal(own, points_of(mesh)));
  DA_CHECK(bitwise_equal(deformed, expected));

  // The default solver, given explicitly: same points; another ordering (Eigen's minimum degree,
  // the default's without METIS) or factorisation: nearly the same.
  typedef CGAL::Eigen_sparse_matrix<double>::EigenType Matrix;
  Mesh ldlt = input;
  PMP::developable_approximation(
    ldlt, np.sparse_linear_solver(PMP::internal::Developable_approximation::Default_solver()));
  DA_CHECK(bitwise_equal(points_of(ldlt), expected));
  auto check_near_default = [&](const auto& solver, const char* name) {
    Mesh other_solver = input;
    const PMP::Developable_approximation_result r_other =
      PMP::developable_approximation(other_solver, np.sparse_linear_solver(solver));
    DA_CHECK_MSG(bool(r_other), describe(r_other));
    const double d = max_distance(points_of(other_solver), expected);
    DA_CHECK_MSG(d < 1e-9, name << " differs from the default solver by " << d);
  };
  check_near_default(CGAL::Eigen_solver_traits<Eigen::SimplicialLDLT<Matrix>>(), "minimum degree ordering");
  check_near_default(CGAL::Eigen_solver_traits<Eigen::SimplicialLLT<Matrix>>(), "SimplicialLLT");
}

// The default solver's ordering: a valid permutation (the solution is that of minimum degree to
// rounding), and, with METIS, less fill than minimum degree on the two-ring stencil of the
// Poisson system (a grid's L + 1e-5 L^T L + 1e-3 I); tiny and diagonal systems (minimum degree).
void fill_reducing_ordering()
{
  section("default solver: nested dissection (METIS) or minimum degree");
  typedef Eigen::SparseMatrix<double> Sparse;
  auto grid_system = [](int n) {
    std::vector<Eigen::Triplet<double>> entries;
    auto id = [n](int i, int j) { return i * n + j; };
    for(int i = 0; i < n; ++i)
      for(int j = 0; j < n; ++j)
        for(auto [di, dj] : { std::pair<int, int>(0, 1), std::pair<int, int>(1, 0) })
          if(i + di < n && j + dj < n)
          {
            const int a = id(i, j), b = id(i + di, j + dj);
            entries.emplace_back(a, a, 1.);
            entries.emplace_back(b, b, 1.);
            entries.emplace_back(a, b, -1.);
            entries.emplace_back(b, a, -1.);
          }
    Sparse l(n * n, n * n);
    l.setFromTriplets(entries.begin(), entries.end());
    Sparse identity(n * n, n * n);
    identity.setIdentity();
    return Sparse(l + Sparse(1e-5 * (l.transpose() * l)) + Sparse(1e-3 * identity));
  };
  typedef PMP::internal::Developable_approximation::Default_solver::Solver Default_ldlt;
  for(int n : { 5, 60 })
  {
    const Sparse a = grid_system(n);
    const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(a.rows(), -1., 2.);
    Default_ldlt ordered(a);
    Eigen::SimplicialLDLT<Sparse> minimum_degree(a);
    DA_CHECK(ordered.info() == Eigen::Success && minimum_degree.info() == Eigen::Success);
    const Eigen::VectorXd x = ordered.solve(b), y = minimum_degree.solve(b);
    DA_CHECK_MSG((x - y).norm() <= 1e-10 * y.norm(), "solutions differ by " << (x - y).norm() / y.norm());
    DA_CHECK_MSG((a * x - b).norm() <= 1e-10 * b.norm(), "residual " << (a * x - b).norm() / b.norm());
    const long filled = long(ordered.matrixL().nestedExpression().nonZeros());
    const long filled_by_minimum_degree = long(minimum_degree.matrixL().nestedExpression().nonZeros());
#ifdef CGAL_METIS_ENABLED
    const bool nested_dissection = n * n >= 64;
#else
    const bool nested_dissection = false;
#endif
    if(nested_dissection)
      DA_CHECK_MSG(filled < filled_by_minimum_degree,
                   "METIS fill " << filled << ", minimum degree " << filled_by_minimum_degree);
    else
      DA_CHECK_MSG(filled == filled_by_minimum_degree,
                   "fill " << filled << ", minimum degree " << filled_by_minimum_degree);
  }
  // No edge in the graph: minimum degree, which keeps the diagonal.
  Sparse diagonal(100, 100);
  diagonal.setIdentity();
  Default_ldlt d(diagonal);
  DA_CHECK(d.info() == Eigen::Success && d.matrixL().nestedExpression().nonZeros() == 0);
}

void result_fields()
{
  section("result: iterations, convergence, displacement in the normalised frame");
  // A mesh far from the origin and large, so that the normalisation matters.
  Soup soup = add_noise(make_cylinder(32, 16), 0.015);
  for(Vec& p : soup.points)
    p = 50. * p + Vec{ 10, 20, 30 };
  const Mesh input = to_surface_mesh<K::Point_3>(soup);
  // The normalisation: centroid of the vertices, farthest vertex at distance 0.5.
  Vec center{ 0, 0, 0 };
  for(const Vec& p : soup.points)
    center = center + (1. / double(soup.points.size())) * p;
  double radius = 0;
  for(const Vec& p : soup.points)
    radius = (std::max)(radius, (p - center).norm());

  Mesh nine = input, ten = input;
  const auto np = CGAL::parameters::convergence_threshold(0);
  const PMP::Developable_approximation_result r9 = PMP::developable_approximation(nine, np.number_of_iterations(9));
  const PMP::Developable_approximation_result r10 = PMP::developable_approximation(ten, np.number_of_iterations(10));
  DA_CHECK_MSG(r9 && r10 && r9.number_of_iterations == 9 && r10.number_of_iterations == 10 && !r10.converged,
               describe(r9) << " / " << describe(r10));
  const double measured = max_distance(points_of(nine), points_of(ten)) * 0.5 / radius;
  DA_CHECK_MSG(std::abs(measured - r10.max_displacement) <= 1e-6 * r10.max_displacement,
               "displacement of the 10th iteration: reported " << r10.max_displacement << ", measured " << measured);
  // The normalisation, so that the displacement can be read in the mesh's units.
  const Vec reported_center{ r10.normalization_center[0], r10.normalization_center[1], r10.normalization_center[2] };
  DA_CHECK_MSG((reported_center - center).norm() <= 1e-12 * center.norm() &&
                 std::abs(r10.normalization_scale - 0.5 / radius) <= 1e-12 * r10.normalization_scale,
               "centre " << reported_center.transpose() << " (expected " << center.transpose() << "), scale "
                         << r10.normalization_scale << " (expected " << 0.5 / radius << ")");
  const double measured_in_mesh_units = max_distance(points_of(nine), points_of(ten));
  DA_CHECK_MSG(std::abs(r10.max_displacement_in_mesh_units() - measured_in_mesh_units) <= 1e-6 * measured_in_mesh_units,
               "displacement in the mesh's units: reported " << r10.max_displacement_in_mesh_units() << ", measured "
                                                             << measured_in_mesh_units);
  // 25 * 0.95^9: the cone angle of the 10th iteration.
  DA_CHECK_MSG(std::abs(r10.final_cone_angle - 25 * std::pow(0.95, 9)) < 1e-12,
               "final cone angle " << r10.final_cone_angle);

  // A threshold above that displacement would stop the paper's test at iteration 10 or before;
  // the test waits for the minimum cone angle (2.5 degrees from iteration 46 on), then stops at
  // the first iteration below the threshold.
  Mesh stops = input;
  const double threshold = 1.0001 * r10.max_displacement;
  std::vector<Iteration> seen;
  const PMP::Developable_approximation_result r = PMP::developable_approximation(
    stops, CGAL::parameters::convergence_threshold(threshold).number_of_iterations(100).visitor(Recorder{ &seen }));
  std::size_t first_below = 0;
  while(first_below < seen.size() &&
        !(seen[first_below].cone_angle <= 2.5 + 1e-12 && seen[first_below].max_displacement < threshold))
    ++first_below;
  DA_CHECK_MSG(r && r.converged && r.number_of_iterations == first_below + 1 && r.number_of_iterations >= 46 &&
                 r.max_displacement < threshold && seen.size() == r.number_of_iterations &&
                 seen.size() >= 10 && seen[9].max_displacement < threshold,
               describe(r) << ", first iteration below the threshold at the minimum cone angle: " << first_below + 1);
}

// A visitor with state, passed with std::ref: the caller's object sees every iteration (passed by
// value, a copy would).
struct Counting_visitor
{
  std::size_t calls = 0;
  double last_cone_angle = 0;
  bool operator()(const Iteration& it)
  {
    ++calls;
    last_cone_angle = it.cone_angle;
    return true;
  }
};

void stateful_visitor()
{
  section("a stateful visitor passed with std::ref");
  Mesh mesh = noisy_cylinder();
  Counting_visitor counter;
  const PMP::Developable_approximation_result r = PMP::developable_approximation(
    mesh, CGAL::parameters::convergence_threshold(0).number_of_iterations(6).visitor(std::ref(counter)));
  DA_CHECK_MSG(r && counter.calls == 6 && counter.last_cone_angle == r.final_cone_angle,
               describe(r) << "; the visitor counted " << counter.calls << " calls, last cone angle "
                           << counter.last_cone_angle << ", result " << r.final_cone_angle);
  Counting_visitor copied;
  PMP::developable_approximation(mesh, CGAL::parameters::number_of_iterations(2).visitor(copied));
  std::cout << "  passed by value, the caller's visitor counted " << copied.calls << " calls (a copy was called)\n";
}

} // namespace

int main()
{
  stateful_visitor();
  compile_time();
  chains_take_effect();
  cgal_parameters();
  fill_reducing_ordering();
  result_fields();
  return exit_code();
}
