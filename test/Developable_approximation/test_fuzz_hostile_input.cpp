// Randomised hostile input: random small meshes (triangle soups made into meshes the way a user
// would, with CGAL's soup repair and orientation, and generated meshes with noise, collapsed
// vertices, isolated vertices, offsets, scales and the odd NaN) and random parameters (some out
// of range). For every case:
// - nothing crashes or throws;
// - out-of-range parameters give INVALID_PARAMETER, a NaN coordinate NON_FINITE_COORDINATES;
// - a refused or failed run leaves the mesh bit-identical;
// - a successful run leaves finite points, the same connectivity and isolated vertices in place.
//
//   test_fuzz_hostile_input [CASES [SEED]]     (ctest: 2000 cases, seed 1)

#include "developable_test_meshes.h"
#include "hostile_meshes.h"

#include <cstdlib>
#include <map>

typedef developable_test::Hostile_kernel K;
typedef developable_test::Hostile_mesh Mesh;
typedef Mesh::Vertex_index Vertex;
using namespace developable_test;
typedef PMP::Developable_approximation_status Status;
namespace np = CGAL::parameters;

namespace {

using Fuzzer = developable_test::Fuzzer;

// Random parameters; `valid` tells whether all are in range.
struct Parameters
{
  long long iterations;
  double minimum, initial, decay, radius, falloff, position, fairing;
  bool valid;

  explicit Parameters(Fuzzer& z)
  {
    const bool wild = z.chance(0.25);
    iterations = wild && z.chance(0.2) ? -1 : (long long)(z.below(6));
    initial = wild ? z.uniform(-10, 200) : z.uniform(5, 60);
    minimum = wild ? z.uniform(-10, 200) : z.uniform(1, initial);
    decay = wild ? z.uniform(-0.2, 1.2) : z.uniform(0.5, 1);
    radius = wild ? z.uniform(-0.1, 1) : z.uniform(0.02, 0.5);
    falloff = wild ? z.uniform(-1, 4) : z.uniform(0.5, 4);
    position = wild ? z.uniform(-1e-3, 1e-2) : z.uniform(1e-5, 1e-2);
    fairing = wild ? z.uniform(-1e-5, 1e-3) : z.uniform(0, 1e-3);
    valid = iterations >= 0 && minimum > 0 && minimum <= 180 && initial > 0 && initial <= 180 &&
            minimum <= initial && decay > 0 && decay <= 1 && radius > 0 && falloff > 0 && position > 0 &&
            fairing >= 0;
  }
};

} // namespace

int main(int argc, char** argv)
{
  const std::size_t cases = argc > 1 ? std::strtoull(argv[1], nullptr, 10) : 2000;
  const std::uint64_t seed = argc > 2 ? std::strtoull(argv[2], nullptr, 10) : 1;
  section("fuzzing: " + std::to_string(cases) + " cases, seed " + std::to_string(seed));
  Fuzzer z(seed);
  std::map<std::string, std::size_t> statuses;
  std::size_t broken = 0, processed_with_isolated_vertices = 0;
  for(std::size_t c = 0; c < cases; ++c)
  {
    Mesh mesh = z.chance(0.5) ? z.soup_mesh() : z.generated_mesh();
    z.transform(mesh);
    // Vertices of no face, some far away: they must keep their points.
    const bool with_isolated_vertices = !is_empty(mesh) && z.chance(0.1);
    if(with_isolated_vertices)
      for(std::size_t k = 1 + z.below(3); k > 0; --k)
      {
        const double far = z.chance(0.3) ? 1e300 : 1.;
        mesh.add_vertex(K::Point_3(far * z.uniform(-1, 1), z.uniform(-1, 1), z.uniform(-1, 1)));
      }
    bool has_nan = false;
    if(!is_empty(mesh) && z.chance(0.05))
    {
      mesh.point(Vertex(Mesh::size_type(z.below(num_vertices(mesh))))) = K::Point_3(0, std::nan(""), 0);
      has_nan = true;
    }
    const Parameters p(z);
    auto constrained = mesh.add_property_map<Vertex, bool>("v:constrained", false).first;
    const double fraction = z.chance(0.3) ? z.uniform(0, 1) : 0.;
    for(Vertex v : vertices(mesh))
      constrained[v] = z.chance(fraction);

    const std::vector<Vec> before = points_of(mesh);
    const std::vector<std::array<std::size_t, 3>> connectivity = faces_of(mesh);
    PMP::Developable_approximation_result result;
    try
    {
      result = PMP::developable_approximation(
        mesh, np::minimum_cone_angle(p.minimum).initial_cone_angle(p.initial).cone_angle_decay(p.decay)
                .neighborhood_radius(p.radius).weight_falloff(p.falloff).position_weight(p.position)
                .fairing_weight(p.fairing).number_of_iterations(p.iterations).convergence_threshold(0)
                .vertex_is_constrained_map(constrained));
    }
    catch(const std::exception& e)
    {
      DA_CHECK_MSG(false, "case " << c << " threw: " << e.what());
      ++broken;
      continue;
    }
    ++statuses[PMP::to_string(result.status)];
    processed_with_isolated_vertices += with_isolated_vertices && result ? 1 : 0;
    const std::vector<Vec> after = points_of(mesh);
    bool ok = true;
    if(!p.valid)
      ok = result.status == Status::INVALID_PARAMETER;
    else if(has_nan)
      ok = result.status == Status::NON_FINITE_COORDINATES;
    if(!result)
      ok = ok && bitwise_equal(before, after);
    else
    {
      ok = ok && faces_of(mesh) == connectivity;
      for(const Vec& q : after)
        ok = ok && q.allFinite();
      for(Vertex v : vertices(mesh))
        ok = ok && (halfedge(v, mesh) != Mesh::null_halfedge() || before[v.idx()] == after[v.idx()]);
    }
    if(!ok)
    {
      ++broken;
      DA_CHECK_MSG(false, "case " << c << ": " << num_vertices(mesh) << " vertices, " << num_faces(mesh)
                                   << " faces, parameters " << (p.valid ? "valid" : "invalid") << ": "
                                   << describe(result));
    }
  }
  std::cout << "  statuses:";
  for(const auto& s : statuses)
    std::cout << " " << s.first << " " << s.second << ";";
  std::cout << "\n  processed with isolated vertices: " << processed_with_isolated_vertices << "\n";
  DA_CHECK_EQ(broken, std::size_t(0));
  // The corpus reaches the interesting outcomes, not only refusals.
  DA_CHECK_GT(statuses["success"], cases / 4);
  return exit_code();
}
