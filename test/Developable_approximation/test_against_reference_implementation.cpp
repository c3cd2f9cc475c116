// The optimised package against the test-only oracle of include/reference_developable_approximation.h
// (the paper's formulas written out plainly):
// - the neighbourhoods N_f that the search finds are the oracle's, for every face, several cone
//   angles, on generated meshes and on a CAD mesh with sharp edges (where the
//   search must step across vertices); a face may differ only if it lies within rounding distance
//   of the radius or of the cone angle;
// - the batched Jacobi eigen-solver of the fit finds the smallest eigenvector of each matrix,
//   whichever other matrices share its batch, and the one-pass solve with Eigen's LDLT factor
//   gives Eigen's own solution to the last bit;
// - the weight of eq. 2 that the package evaluates by a polynomial is the formula's to 1e-12, for
//   cone angles from 2.5 to 180 degrees and falloffs from 0.5 to 4;
// - the target normals of the local step agree to 1e-9 radians;
// - after full runs (100 iterations, the paper's defaults, with and without constrained vertices)
//   the vertex positions agree to 1e-8 of the mesh size. Given a file name as its argument, the
//   program writes the positions of these runs into it, to the last bit: CTest compares them
//   between this build and the one without AVX, which must compute the same figures.

#include "developable_test_meshes.h"
#include "reference_developable_approximation.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <CGAL/Polygon_mesh_processing/internal/Developable_approximation/ldlt_column_solve.h>
#include <CGAL/Polygon_mesh_processing/internal/Developable_approximation/symmetric_eigen_batch.h>

#include <Eigen/Eigenvalues>
#include <Eigen/SparseCholesky>

#include <filesystem>
#include <fstream>
#include <random>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
using namespace developable_test;
namespace ref = developable_reference;

namespace {

std::vector<ref::Tri> triangles_of(const Mesh& m)
{
  std::vector<ref::Tri> out;
  for(auto f : faces(m))
  {
    ref::Tri t;
    int k = 0;
    for(auto v : vertices_around_face(halfedge(f, m), m))
      t[k++] = int(v.idx());
    out.push_back(t);
  }
  return out;
}

// The package's indexed mesh and local step, on the same input as the oracle.
struct Package_local_step
{
  DA::Indexed_mesh mesh;
  DA::Face_geometry geometry;
  DA::Settings settings;
  std::vector<Vec> user_points; // the normalised points, in the order of vertices(m)

  explicit Package_local_step(const Mesh& m)
  {
    std::vector<Mesh::Vertex_index> vertex_of;
    mesh = DA::make_indexed_mesh(m, get(CGAL::vertex_point, m),
                                 CGAL::Static_boolean_property_map<Mesh::Vertex_index, false>(), K(), vertex_of);
    geometry.compute<CGAL::Sequential_tag>(mesh.points, mesh.faces);
    user_points.resize(vertex_of.size());
    for(std::size_t i = 0; i < vertex_of.size(); ++i)
      user_points[vertex_of[i].idx()] = mesh.points[i];
  }
};

void weights_match_the_formula()
{
  section("weight of eq. 2: polynomial against exp(-(acos(d) / (omega sigma))^2)");
  for(double degrees : { 2.5, 10., 25., 45., 90., 180. })
    for(double sigma : { 0.5, 1., 2., 4. })
    {
      const double omega = degrees * pi / 180;
      const DA::Cone_weight weight(omega, sigma);
      double largest_error = 0;
      int differences_of_fixed_degree = 0; // the form the local step uses must give the same figures
      const double low = std::cos(omega);
      weight.with_fixed_degree([&](const auto& fixed) {
        for(int j = 0; j <= 10000; ++j)
        {
          const double d = low + (1 - low) * j / 10000.;
          const double formula = std::exp(-std::pow(std::acos(d) / (omega * sigma), 2));
          largest_error = (std::max)(largest_error, std::abs(weight(d) - formula));
          differences_of_fixed_degree += fixed(d) != weight(d) ? 1 : 0;
        }
      });
      DA_CHECK_MSG(largest_error <= 1e-12, "omega " << degrees << ", sigma " << sigma << ": degree "
                                                    << weight.degree() << ", largest error " << largest_error);
      DA_CHECK_EQ(differences_of_fixed_degree, 0);
    }
}

void eigen_batch_matches_eigen()
{
  section("smallest eigenvectors: batched Jacobi rotations against Eigen's SelfAdjointEigenSolver");
  typedef DA::Symmetric_eigen_batch Batch;
  std::mt19937 random(7);
  std::uniform_real_distribution<double> entry(-1, 1);
  // Random symmetric matrices (harder than the fit's: eigenvalues of both signs, rotations far
  // from the identity, some needing more than the fixed sweeps) and nearly rank-1 positive ones
  // like the fit's.
  std::vector<Batch::Matrix> matrices;
  for(int i = 0; i < 2000; ++i)
  {
    Batch::Matrix a;
    if(i % 2 == 0)
      for(double& x : a)
        x = entry(random);
    else
    {
      Vec n(entry(random), entry(random), entry(random));
      n.normalize();
      Eigen::Matrix3d m = n * n.transpose();
      for(int k = 0; k < 30; ++k)
      {
        const Vec g = (n + 0.05 * Vec(entry(random), 0.1 * entry(random), entry(random))).normalized();
        m += std::exp(-k / 10.) * g * g.transpose();
      }
      a = { m(0, 0), m(0, 1), m(0, 2), m(1, 1), m(1, 2), m(2, 2) };
    }
    matrices.push_back(a);
  }
  auto solve = [&](std::size_t shift) { // matrix i in lane (i + shift) % width of some batch
    std::vector<Vec> e(matrices.size());
    const std::size_t w = Batch::width;
    Batch batch;
    for(std::size_t first = 0; first < matrices.size() + w; first += w)
    {
      batch.clear();
      for(std::size_t lane = 0; lane < w; ++lane)
        if(first + lane >= shift && first + lane - shift < matrices.size())
          batch.set(lane, matrices[first + lane - shift]);
      batch.solve();
      for(std::size_t lane = 0; lane < w; ++lane)
        if(first + lane >= shift && first + lane - shift < matrices.size())
          e[first + lane - shift] = batch.smallest_eigenvector(lane);
    }
    return e;
  };
  const std::vector<Vec> e0 = solve(0), e3 = solve(3);
  std::size_t lane_dependent = 0;
  double worst_residual = 0, worst_angle = 0;
  for(std::size_t i = 0; i < matrices.size(); ++i)
  {
    const Batch::Matrix& a = matrices[i];
    Eigen::Matrix3d m;
    m << a[0], a[1], a[2], a[1], a[3], a[4], a[2], a[4], a[5];
    lane_dependent += e0[i] == e3[i] ? 0 : 1;
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(m);
    const double norm = eigen.eigenvalues().cwiseAbs().maxCoeff();
    worst_residual = (std::max)(worst_residual, (m * e0[i] - eigen.eigenvalues()[0] * e0[i]).norm() / norm);
    // The eigenvector itself is defined when the two smallest eigenvalues are apart.
    if(eigen.eigenvalues()[1] - eigen.eigenvalues()[0] > 1e-3 * norm)
    {
      const Vec expected = eigen.eigenvectors().col(0);
      worst_angle = (std::max)(worst_angle, std::atan2(e0[i].cross(expected).norm(), std::abs(e0[i].dot(expected))));
    }
  }
  std::cout << "  " << matrices.size() << " matrices: largest residual " << worst_residual
            << " of the norm, largest angle to Eigen's eigenvector " << worst_angle << "\n";
  DA_CHECK_EQ(lane_dependent, std::size_t(0));
  DA_CHECK_LT(worst_residual, 1e-14);
  DA_CHECK_LT(worst_angle, 1e-11);
}

void column_solve_matches_eigen()
{
  section("one-pass solve of three right-hand sides against Eigen's SimplicialLDLT::solve");
  // The system of the global step on a grid: Laplacian, bi-Laplacian fairing, mass.
  const int side = 30, n = side * side;
  std::vector<Eigen::Triplet<double>> entries;
  for(int i = 0; i < side; ++i)
    for(int j = 0; j < side; ++j)
    {
      const int v = i * side + j;
      entries.emplace_back(v, v, 1e-3);
      for(int u : { (i + 1 < side) ? v + side : -1, (j + 1 < side) ? v + 1 : -1 })
        if(u >= 0)
        {
          const double w = 1 + 0.5 * std::sin(v + u);
          entries.emplace_back(v, v, w);
          entries.emplace_back(u, u, w);
          entries.emplace_back(v, u, -w);
          entries.emplace_back(u, v, -w);
        }
    }
  Eigen::SparseMatrix<double> laplacian(n, n);
  laplacian.setFromTriplets(entries.begin(), entries.end());
  const Eigen::SparseMatrix<double> system = laplacian + Eigen::SparseMatrix<double>(1e-2 * (laplacian * laplacian));
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(system);
  DA_CHECK(ldlt.info() == Eigen::Success);
  std::mt19937 random(3);
  std::uniform_real_distribution<double> value(-1, 1);
  Eigen::MatrixXd b(n, 3), x3(n, 3), x1(n, 3);
  for(int i = 0; i < n; ++i)
    for(int c = 0; c < 3; ++c)
      b(i, c) = value(random);
  std::vector<double> work;
  DA_CHECK((DA::solve_columns<3>(ldlt, { b.col(0).data(), b.col(1).data(), b.col(2).data() },
                                 { x3.col(0).data(), x3.col(1).data(), x3.col(2).data() }, work)));
  for(int c = 0; c < 3; ++c)
    DA_CHECK((DA::solve_columns<1>(ldlt, { b.col(c).data() }, { x1.col(c).data() }, work)));
  std::size_t differ = 0;
  for(int c = 0; c < 3; ++c)
  {
    const Eigen::VectorXd expected = ldlt.solve(b.col(c));
    for(int i = 0; i < n; ++i)
      differ += (x3(i, c) != expected[i] ? 1 : 0) + (x1(i, c) != expected[i] ? 1 : 0);
  }
  DA_CHECK_EQ(differ, std::size_t(0));
  DA_CHECK_LT((system * x3 - b).norm() / b.norm(), 1e-10); // and it is a solution
}

// The faces of N_f (internal indices) as the package's search finds them.
std::vector<DA::Index> package_neighborhood(const DA::Indexed_mesh& mesh, const DA::Neighborhood_search& search,
                                            std::size_t f, const DA::Face_geometry& geometry,
                                            DA::Neighborhood_search::Scratch& scratch)
{
  std::vector<DA::Index> found;
  if(geometry.normal(f).squaredNorm() == 0)
    return found;
  search.search(f, geometry, scratch);
  scratch.for_each_block([&](DA::Index p, DA::Face_mask in) {
    for(; in; in &= in - 1)
      found.push_back(mesh.block_offsets[p] + DA::lowest_face(in));
  });
  return found;
}

void neighborhoods_match(const std::string& name, const Mesh& m)
{
  Package_local_step package(m);
  DA::Gauss_image_thinning thinning(package.mesh, package.settings);
  DA::Neighborhood_search search(package.mesh, package.settings.neighborhood_radius);
  DA::Neighborhood_search::Scratch scratch(package.mesh);

  // The oracle on the same normalised points (in the user's order), with faces adjacent through a
  // shared vertex, as the package's search steps.
  const std::vector<ref::Tri> tris = triangles_of(m);
  const ref::Faces_geometry g = ref::geometry(package.user_points, tris);
  const std::vector<std::vector<int>> adjacency = ref::face_adjacency(tris, package.mesh.points.size(), true);
  const double r = package.settings.neighborhood_radius;

  for(double degrees : { 25., 10., 2.5 })
  {
    section(name + ", omega " + std::to_string(degrees));
    const double omega = degrees * pi / 180;
    std::size_t faces_compared = 0, total = 0, unexplained = 0, near_threshold = 0;
    std::vector<Vec> targets;
    thinning.collect_neighborhoods<CGAL::Parallel_if_available_tag>(package.geometry, omega);
    thinning.fit_normals<CGAL::Parallel_if_available_tag>(package.geometry, targets);
    search.prepare<CGAL::Sequential_tag>(package.geometry, omega);
    double max_angle = 0;
    for(std::size_t f = 0; f < package.mesh.faces.size(); ++f)
    {
      const int user_f = int(package.mesh.user_face[f]);
      std::vector<int> ours;
      for(DA::Index h : package_neighborhood(package.mesh, search, f, package.geometry, scratch))
        ours.push_back(int(package.mesh.user_face[h]));
      std::sort(ours.begin(), ours.end());
      const std::vector<int> oracle = ref::neighborhood(user_f, g, adjacency, r, omega);
      std::vector<int> differ;
      std::set_symmetric_difference(ours.begin(), ours.end(), oracle.begin(), oracle.end(), std::back_inserter(differ));
      for(int h : differ)
      {
        const double d2 = (g.barycenters[h] - g.barycenters[user_f]).squaredNorm() - r * r;
        const double dc = g.normals[user_f].dot(g.normals[h]) - std::cos(omega);
        if(std::abs(d2) < 1e-12 || std::abs(dc) < 1e-12)
          ++near_threshold;
        else
          ++unexplained;
      }
      ++faces_compared;
      total += oracle.size();
      const Vec expected = ref::target_normal(user_f, oracle, g, omega, package.settings.weight_falloff);
      max_angle = (std::max)(max_angle, std::atan2(targets[f].cross(expected).norm(), targets[f].dot(expected)));
    }
    std::cout << "  " << faces_compared << " faces, mean |N_f| " << double(total) / double(faces_compared)
              << ", faces near a threshold that differ: " << near_threshold << "\n";
    DA_CHECK_EQ(unexplained, std::size_t(0));
    DA_CHECK_GT(double(total) / double(faces_compared), 1.5); // the comparison is not vacuous
    DA_CHECK_LT(max_angle, 1e-9);
  }
}

void full_run_matches(const std::string& name, const Mesh& input, bool constrain_border, std::ostream* points_out)
{
  section("full run, " + name + (constrain_border ? ", border constrained" : ""));
  Mesh m = input;
  auto constrained = m.add_property_map<Mesh::Vertex_index, bool>("v:constrained", false).first;
  std::vector<char> flags(num_vertices(m), 0);
  if(constrain_border)
    for(auto v : vertices(m))
      if(is_border(v, m))
      {
        constrained[v] = true;
        flags[v.idx()] = 1;
      }
  const std::vector<Vec> before = points_of(m);
  const PMP::Developable_approximation_result result = PMP::developable_approximation(
    m, CGAL::parameters::convergence_threshold(0).vertex_is_constrained_map(constrained));
  DA_CHECK_MSG(result && result.number_of_iterations == 100, describe(result));

  ref::Parameters p;
  const std::vector<Vec> expected = ref::run(before, triangles_of(input), flags, p);
  double size = 0;
  for(const Vec& q : before)
    size = (std::max)(size, (q - before.front()).norm());
  const std::vector<Vec> after = points_of(m);
  std::cout << "  moved by up to " << max_distance(before, after) / size << " of the size; differs from the oracle by "
            << max_distance(after, expected) / size << "\n";
  DA_CHECK_GT(max_distance(before, after) / size, 1e-3); // the run did something
  DA_CHECK_LT(max_distance(after, expected) / size, 1e-8);
  if(points_out)
  {
    *points_out << name << (constrain_border ? ", border constrained" : "") << "\n" << std::hexfloat;
    for(const Vec& q : after)
      *points_out << q.x() << " " << q.y() << " " << q.z() << "\n";
  }
}

} // namespace

int main(int argc, char* argv[])
{
  std::ofstream points_file;
  if(argc > 1)
    points_file.open(argv[1]);
  std::ostream* points_out = argc > 1 ? &points_file : nullptr;
  weights_match_the_formula();
  eigen_batch_matches_eigen();
  column_solve_matches_eigen();
  const Mesh cylinder = to_surface_mesh<K::Point_3>(add_noise(make_cylinder(32, 16), 0.01));
  const Mesh blob = to_surface_mesh<K::Point_3>(make_blob(3));
  neighborhoods_match("noisy cylinder", cylinder);
  neighborhoods_match("blob", blob);
  Mesh fandisk;
  DA_CHECK(CGAL::IO::read_polygon_mesh(demo_mesh_path("fandisk.off"), fandisk));
  neighborhoods_match("fandisk.off (CGAL demo data)", fandisk);
  full_run_matches("noisy cylinder", cylinder, false, points_out);
  full_run_matches("noisy cylinder", cylinder, true, points_out);
  full_run_matches("blob", blob, false, points_out);
  DA_CHECK(!points_out || points_file.good());
  return exit_code();
}
