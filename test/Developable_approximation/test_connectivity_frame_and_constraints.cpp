// Properties:
// - only vertex positions change: the numbers of elements, the vertices of every face (in
//   order), user properties are kept, and no temporary property is left on the mesh;
// - the result does not depend on the frame: translating and scaling the input translates and
//   scales the output;
// - constrained vertices keep their exact coordinates while the others move.

#include "developable_test_meshes.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
typedef Mesh::Vertex_index Vertex;
typedef Mesh::Face_index Face;
using namespace developable_test;

namespace {

const double noise = 0.015;

auto parameters(int iterations = 30)
{
  return CGAL::parameters::initial_cone_angle(45).convergence_threshold(0).number_of_iterations(iterations);
}

std::vector<std::vector<std::size_t>> face_vertices(const Mesh& mesh)
{
  std::vector<std::vector<std::size_t>> out;
  for(Face f : faces(mesh))
  {
    out.emplace_back();
    for(Vertex v : vertices_around_face(halfedge(f, mesh), mesh))
      out.back().push_back(std::size_t(v));
  }
  return out;
}

void connectivity_and_properties()
{
  section("connectivity and properties of a noisy cylinder (30 iterations)");
  Mesh mesh = to_surface_mesh<K::Point_3>(add_noise(make_cylinder(48, 24), noise));
  Mesh::Property_map<Vertex, int> tag = mesh.add_property_map<Vertex, int>("v:tag", -1).first;
  Mesh::Property_map<Face, double> weight = mesh.add_property_map<Face, double>("f:weight", 0.).first;
  for(Vertex v : vertices(mesh))
    tag[v] = int(std::size_t(v) * 7 % 13);
  for(Face f : faces(mesh))
    weight[f] = 0.5 * double(std::size_t(f));

  const std::size_t nv = num_vertices(mesh), nf = num_faces(mesh), ne = num_edges(mesh);
  const std::vector<std::vector<std::size_t>> incidences = face_vertices(mesh);
  const std::vector<std::string> vertex_properties = mesh.properties<Vertex>();
  const std::vector<std::string> face_properties = mesh.properties<Face>();
  const std::vector<Vec> input = points_of(mesh);

  const PMP::Developable_approximation_result result = PMP::developable_approximation(mesh, parameters());
  DA_CHECK_MSG(bool(result), describe(result));

  DA_CHECK_EQ(num_vertices(mesh), nv);
  DA_CHECK_EQ(num_faces(mesh), nf);
  DA_CHECK_EQ(num_edges(mesh), ne);
  DA_CHECK(face_vertices(mesh) == incidences);
  DA_CHECK(mesh.is_valid(false));
  bool tags_kept = true, weights_kept = true;
  for(Vertex v : vertices(mesh))
    tags_kept = tags_kept && tag[v] == int(std::size_t(v) * 7 % 13);
  for(Face f : faces(mesh))
    weights_kept = weights_kept && weight[f] == 0.5 * double(std::size_t(f));
  DA_CHECK(tags_kept);
  DA_CHECK(weights_kept);
  // The dense indices the function uses are dynamic properties, removed when it returns.
  DA_CHECK(mesh.properties<Vertex>() == vertex_properties);
  DA_CHECK(mesh.properties<Face>() == face_properties);
  // ... and it did deform the mesh (measured: largest displacement 0.0288).
  DA_CHECK_GT(max_distance(input, points_of(mesh)), noise / 5);
}

void frame_independence()
{
  section("frame independence: input scaled by 1000 and translated by (1000, -500, 250)");
  const Soup soup = add_noise(make_cylinder(48, 24), noise);
  const double scale = 1000;
  const Vec shift{ 1000, -500, 250 };
  Soup transformed = soup;
  for(Vec& p : transformed.points)
    p = scale * p + shift;

  Mesh mesh = to_surface_mesh<K::Point_3>(soup), big = to_surface_mesh<K::Point_3>(transformed);
  const PMP::Developable_approximation_result r1 = PMP::developable_approximation(mesh, parameters());
  const PMP::Developable_approximation_result r2 = PMP::developable_approximation(big, parameters());
  DA_CHECK_MSG(r1 && r2, describe(r1) << " / " << describe(r2));

  std::vector<Vec> expected = points_of(mesh);
  for(Vec& p : expected)
    p = scale * p + shift;
  // Relative to the size of the transformed mesh (about 2 * 1000). Measured: 5.4e-10.
  const double error = max_distance(expected, points_of(big)) / (2 * scale);
  DA_CHECK_LT(error, 1e-6);
  // The displacements are reported in the normalised frame, so they agree too.
  DA_CHECK_LT(std::abs(r1.max_displacement - r2.max_displacement), 1e-9); // measured 2.9e-12
  DA_CHECK_EQ(r1.number_of_iterations, r2.number_of_iterations);
}

void constrained_vertices()
{
  section("constrained vertices: the border and every 10th interior vertex of a noisy cylinder");
  Mesh mesh = to_surface_mesh<K::Point_3>(add_noise(make_cylinder(48, 24), noise));
  Mesh::Property_map<Vertex, bool> fixed = mesh.add_property_map<Vertex, bool>("v:fixed", false).first;
  std::size_t number_fixed = 0, interior = 0;
  for(Vertex v : vertices(mesh))
  {
    const bool border = bool(CGAL::is_border(v, mesh));
    fixed[v] = border || (interior++ % 10 == 0);
    number_fixed += fixed[v] ? 1 : 0;
  }
  std::cout << "  " << number_fixed << " of " << num_vertices(mesh) << " vertices constrained\n";
  const std::vector<Vec> input = points_of(mesh);
  const PMP::Angle_defect_statistics before = defect_statistics(mesh);

  const PMP::Developable_approximation_result result =
    PMP::developable_approximation(mesh, parameters(50).vertex_is_constrained_map(fixed));
  DA_CHECK_MSG(bool(result), describe(result));

  const std::vector<Vec> output = points_of(mesh);
  bool constrained_kept = true;
  std::size_t moved = 0;
  double max_free_motion = 0;
  for(Vertex v : vertices(mesh))
  {
    const std::size_t i = std::size_t(v);
    if(fixed[v])
      constrained_kept = constrained_kept && bitwise_equal({ input[i] }, { output[i] });
    else
    {
      const double d = (output[i] - input[i]).norm();
      moved += d > 0 ? 1 : 0;
      max_free_motion = (std::max)(max_free_motion, d);
    }
  }
  DA_CHECK(constrained_kept);
  DA_CHECK_EQ(moved, num_vertices(mesh) - number_fixed);
  DA_CHECK_GT(max_free_motion, noise / 5); // measured 0.0308

  // The free vertices still remove most of the noise (measured: mean |defect| / 20.7; around the
  // pinned vertices the defect cannot vanish).
  const PMP::Angle_defect_statistics after = defect_statistics(mesh);
  std::cout << "  |angle defect| before: " << before << "\n  |angle defect| after:  " << after << "\n";
  DA_CHECK_GE(before.mean / after.mean, 3.);
}

} // namespace

int main()
{
  connectivity_and_properties();
  frame_independence();
  constrained_vertices();
  return exit_code();
}
