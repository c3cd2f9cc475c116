// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The local step (paper, section 3.1): for every face, collect its neighbourhood N_f by a
// breadth-first search bounded by the radius r and the cone angle omega (eq. 1), fit a plane
// through the origin to the weighted normals of N_f (eq. 2, weighted PCA) and project the face
// normal onto it.

#ifndef CGAL_PMP_INTERNAL_DEVELOPABLE_APPROXIMATION_GAUSS_IMAGE_THINNING_H
#define CGAL_PMP_INTERNAL_DEVELOPABLE_APPROXIMATION_GAUSS_IMAGE_THINNING_H

#include <CGAL/Polygon_mesh_processing/internal/Developable_approximation/cone_weight.h>
#include <CGAL/Polygon_mesh_processing/internal/Developable_approximation/face_geometry.h>
#include <CGAL/Polygon_mesh_processing/internal/Developable_approximation/indexed_mesh.h>
#include <CGAL/Polygon_mesh_processing/internal/Developable_approximation/parallel_loop.h>

#include <CGAL/tags.h>

#include <Eigen/Core>
#include <Eigen/Eigenvalues>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/enumerable_thread_specific.h>
#endif

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <optional>
#include <type_traits>
#include <vector>

namespace CGAL {
namespace Polygon_mesh_processing {
namespace internal {
namespace Developable_approximation {

// Computes the target normals n'_f of all faces, in two passes that the iteration report times
// separately: the neighbourhood collection, which sums the weighted scatter matrix A_f of eq. 2
// while it finds the faces of N_f (so N_f is never stored), and the fit, which projects n_f onto
// the plane of A_f's two largest eigenvectors. Owns the per-thread scratch of the search, so a run
// allocates it once and the per-face work allocates nothing.
//
// The search finds N_f of eq. 1: the faces connected to f through faces that share a vertex
// (default) or an edge, whose barycentre is within r of f's and whose normal is within omega of
// n_f. Stepping through edges reaches nearly all of it at three look-ups per face; the faces that
// only a shared vertex reaches are found by scanning the faces around a vertex only where an edge
// step failed: if g shares vertex v with a face of N_f, walk around v from that face towards g;
// either every face on the way passes the tests (then edge steps reach g), or the walk meets a face
// that fails them across an edge at v, and v is scanned. A vertex whose faces do not form one fan
// (non-manifold) is always scanned. So the set is exactly that of a search through vertices; the
// tests compare it, face by face, with a plain search. On the bunny at omega = 25 degrees this
// costs 4.5 face tests per face of N_f, two thirds of them through edges.
//
// The faces are also grouped into small patches (Indexed_mesh): a patch whose bounding sphere and
// normal cone are inside, or outside, both bounds of eq. 1 for the seed is taken, or rejected, as
// a whole without testing its faces. On a CAD part with large smooth regions (CGAL's blade.off)
// this makes the search 1.2x faster; on a scan, whose normals vary from face to face, most
// patches are mixed and the check costs about 5 %.
//
// Choices where the paper is silent (measured by the benchmark `developable_approximation_choices`,
// 100 iterations, paper defaults otherwise):
// - Adjacency of the search (`Settings::adjacency`). Default: faces that share a *vertex*, as the
//   authors' code does. Both criteria of eq. 1 compare a candidate with the seed face f, so the two
//   adjacencies differ only where N_f is cut by the cone test: stepping across vertices reaches
//   faces that the edge-connected search loses behind one rejected face. On fandisk the 90th
//   percentile of |angle defect| ends 5x lower (5.2e-4 against 2.5e-3) and on the coarse cylinder
//   13x lower (3.6e-4 against 4.6e-3), for the same Hausdorff distance. It costs about 1.6x the
//   time of the shared-edge search (bunny, omega = 25 degrees, one thread: 0.38 s against 0.23 s
//   for the neighbourhoods of all faces).
// - Weights (`Settings::area_weighted_fit`). Default: eq. 2 alone, as the paper writes it.
//   Weighting by face area as well changed the median |angle defect| by less than 2x either way
//   on the test meshes, with no consistent winner, so the paper's form stays.
class Gauss_image_thinning
{
public:
  Gauss_image_thinning(const Indexed_mesh& mesh, const Settings& settings)
    : m_mesh(mesh), m_settings(settings),
      m_serial_scratch(mesh),
      m_scatters(mesh.faces.size()),
      m_neighborhood_sizes(mesh.faces.size(), 0),
      m_patch_bounds(mesh.number_of_patches())
#ifdef CGAL_LINKED_WITH_TBB
    , m_thread_scratch(Scratch(mesh))
#endif
  {}

  // First pass: the search and the weighted sums of every face. Returns the total number of faces
  // in all neighbourhoods. The result does not depend on the number of threads: faces are
  // independent and the total is an integer sum.
  template <typename ConcurrencyTag>
  std::size_t collect_neighborhoods(const Face_geometry& geometry, double cone_angle)
  {
    const std::size_t nf = geometry.samples.size();
    CGAL_precondition(nf == m_neighborhood_sizes.size());
    m_last_query = prepare_query<ConcurrencyTag>(geometry, cone_angle);
    const Query& query = *m_last_query;
    for_each_face<ConcurrencyTag>(nf, [&](std::size_t f, Scratch& s) {
      m_neighborhood_sizes[f] = accumulate(f, geometry, query, s, m_scatters[f]);
    });
    std::size_t total = 0;
    for(Index n : m_neighborhood_sizes)
      total += n;
    return total;
  }

  // Second pass: fills `targets` (one unit normal per face; a degenerate face keeps its zero
  // normal) from the sums of the first pass.
  template <typename ConcurrencyTag>
  void fit_normals(const Face_geometry& geometry, std::vector<Eigen::Vector3d>& targets)
  {
    const std::size_t nf = geometry.samples.size();
    targets.resize(nf);
    for_each_face<ConcurrencyTag>(nf, [&](std::size_t f, Scratch&) {
      targets[f] = fit(geometry.normal(f), m_scatters[f]);
    });
  }

  // The faces of N_f (internal indices) as the search of the last collect_neighborhoods() found
  // them, for the tests; `geometry` must be the one given to it.
  std::vector<Index> neighborhood(std::size_t f, const Face_geometry& geometry)
  {
    CGAL_precondition(m_last_query.has_value());
    std::vector<Index> found;
    if(geometry.normal(f).squaredNorm() == 0)
      return found;
    Scratch& s = m_serial_scratch;
    search(f, geometry, *m_last_query, s);
    found.assign(s.faces.begin(), s.faces.begin() + s.number_of_faces);
    for(std::size_t i = 0; i < s.number_of_patches; ++i)
      for(Index h = m_mesh.patch_offsets[s.patches[i]]; h != m_mesh.patch_offsets[s.patches[i] + 1]; ++h)
        found.push_back(h);
    return found;
  }

private:
  typedef std::array<double, 6> Scatter; // xx, xy, xz, yy, yz, zz of the symmetric A_f

  // Bounds of a patch in the current iterate, turned into thresholds for eq. 1: with c and rho
  // the centre and radius of a sphere around its barycentres, a and beta the axis and half-angle
  // of a cone around its normals, every face of the patch passes eq. 1 for the seed f if
  // |c - b_f| <= r - rho and angle(n_f, a) <= omega - beta (triangle inequalities), and every face
  // fails it if |c - b_f| > r + rho or angle(n_f, a) > omega + beta. A margin of 1e-9 (relative)
  // keeps these whole-patch decisions equal to the face-by-face tests despite rounding.
  struct Patch_bounds
  {
    Eigen::Vector3d center;
    Eigen::Vector3d axis;
    double inside_squared_distance;  // < 0: never inside
    double outside_squared_distance;
    double inside_cosine;  // > 1: never inside
    double outside_cosine; // < -1: never outside
  };

  struct Query
  {
    double squared_radius;
    double cos_cone_angle;
    Cone_weight weight;
  };

  // Computes the patch bounds of the iterate `g`, and returns the thresholds of eq. 1 and the
  // weight of eq. 2 for the cone angle.
  template <typename ConcurrencyTag>
  Query prepare_query(const Face_geometry& g, double cone_angle)
  {
    const double r = m_settings.neighborhood_radius;
    const double margin = 1e-9;
    const double pi = 3.14159265358979323846;
    parallel_loop<ConcurrencyTag>(m_patch_bounds.size(), 1024, [&](std::size_t begin, std::size_t end) {
      for(std::size_t p = begin; p < end; ++p)
      {
        const Index first = m_mesh.patch_offsets[p], last = m_mesh.patch_offsets[p + 1];
        Patch_bounds& b = m_patch_bounds[p];
        b.center.setZero();
        b.axis.setZero();
        bool degenerate = false;
        for(Index f = first; f != last; ++f)
        {
          b.center += g.samples[f].barycenter;
          b.axis += g.samples[f].normal;
          degenerate = degenerate || g.samples[f].normal.squaredNorm() == 0;
        }
        b.center /= double(last - first);
        const double axis_length = b.axis.norm();
        double rho = 0, cos_beta = 1;
        if(axis_length > 0)
          b.axis /= axis_length;
        for(Index f = first; f != last; ++f)
        {
          rho = (std::max)(rho, (g.samples[f].barycenter - b.center).norm());
          cos_beta = (std::min)(cos_beta, b.axis.dot(g.samples[f].normal));
        }
        if(axis_length == 0)
          cos_beta = -1;
        const double beta = std::acos((std::max)(-1., (std::min)(1., cos_beta))) + margin;
        const double inside = r * (1 - margin) - rho * (1 + margin);
        b.inside_squared_distance = inside > 0 && !degenerate ? inside * inside : -1;
        const double outside = r * (1 + margin) + rho * (1 + margin);
        b.outside_squared_distance = outside * outside;
        b.inside_cosine = beta < cone_angle && !degenerate ? std::cos(cone_angle - beta) + margin : 2;
        b.outside_cosine = cone_angle + beta < pi ? std::cos(cone_angle + beta) - margin : -2;
      }
    });
    return Query{ r * r, std::cos(cone_angle), Cone_weight(cone_angle, m_settings.weight_falloff) };
  }

  // Per seed, a face is marked accepted (in N_f) or rejected (fails eq. 1), and a patch inside,
  // outside or mixed, with marks that grow from seed to seed, so nothing is cleared between seeds;
  // a vertex is marked once scanned.
  struct Scratch
  {
    explicit Scratch(const Indexed_mesh& m)
      : face_marks(m.faces.size(), 0), patch_marks(m.number_of_patches(), 0), vertex_marks(m.points.size(), 0),
        faces(m.faces.size() + 1), patches(m.number_of_patches() + 1)
    {}
    std::vector<std::uint32_t> face_marks;
    std::vector<std::uint32_t> patch_marks;
    std::vector<std::uint32_t> vertex_marks;
    std::uint32_t seed_mark = 0; // this seed's marks: seed_mark + one of the offsets below
    enum { ACCEPTED = 0, REJECTED = 1, MIXED = 2 };
    // N_f: faces[0 .. number_of_faces) accepted one by one, and the whole patches
    // patches[0 .. number_of_patches). Sized for everything, so a push need not check.
    std::vector<Index> faces;
    std::size_t number_of_faces = 0;
    std::vector<Index> patches;
    std::size_t number_of_patches = 0;

    void next_seed()
    {
      seed_mark += 4;
      if(seed_mark == 0 || seed_mark + MIXED < seed_mark) // wrapped around: forget all marks
      {
        std::fill(face_marks.begin(), face_marks.end(), 0);
        std::fill(patch_marks.begin(), patch_marks.end(), 0);
        std::fill(vertex_marks.begin(), vertex_marks.end(), 0);
        seed_mark = 4;
      }
    }
  };

  template <typename ConcurrencyTag, typename PerFace>
  void for_each_face(std::size_t nf, const PerFace& per_face)
  {
    // Faces are in Hilbert order, so a chunk of consecutive seeds searches one region of the mesh
    // and finds its data in cache.
    parallel_loop<ConcurrencyTag>(nf, 512, [&](std::size_t begin, std::size_t end) {
#ifdef CGAL_LINKED_WITH_TBB
      Scratch& s = runs_in_parallel<ConcurrencyTag>() ? m_thread_scratch.local() : m_serial_scratch;
#else
      Scratch& s = m_serial_scratch;
#endif
      for(std::size_t f = begin; f != end; ++f)
        per_face(f, s);
    });
  }

  // Fills the scratch with N_f (the seed first, one by one or in its patch).
  void search(std::size_t seed, const Face_geometry& g, const Query& q, Scratch& s) const
  {
    const Face_geometry::Sample& seed_sample = g.samples[seed];
    const Eigen::Vector3d& n_f = seed_sample.normal;
    const Eigen::Vector3d& b_f = seed_sample.barycenter;
    s.next_seed();
    const std::uint32_t accepted = s.seed_mark + Scratch::ACCEPTED, rejected = s.seed_mark + Scratch::REJECTED,
                        mixed = s.seed_mark + Scratch::MIXED;
    Index* found_faces = s.faces.data();
    Index* found_patches = s.patches.data();
    std::size_t number_of_faces = 0, number_of_patches = 0;

    // eq. 1 for a face h next to N_f, both bounds against the seed face f: first for its whole
    // patch, then, if the patch is mixed, for h alone (branch-free: whether a face is new and
    // whether it passes are hard to predict). A degenerate face (zero normal) fails the cone test
    // for omega < 90 degrees and is excluded explicitly for wider cones. Returns whether h is in N_f.
    auto consider = [&](Index h) {
      const Index p = m_mesh.patch_of[h];
      std::uint32_t patch_mark = s.patch_marks[p];
      if(patch_mark < s.seed_mark) // not seen for this seed yet
      {
        const Patch_bounds& b = m_patch_bounds[p];
        const double d2 = (b.center - b_f).squaredNorm();
        const double c = n_f.dot(b.axis);
        if(d2 <= b.inside_squared_distance && c >= b.inside_cosine)
        {
          patch_mark = accepted;
          found_patches[number_of_patches++] = p;
        }
        else
          patch_mark = d2 > b.outside_squared_distance || c < b.outside_cosine ? rejected : mixed;
        s.patch_marks[p] = patch_mark;
      }
      if(patch_mark != mixed)
        return patch_mark == accepted;
      const std::uint32_t mark = s.face_marks[h];
      const Face_geometry::Sample& candidate = g.samples[h];
      bool in = ((candidate.barycenter - b_f).squaredNorm() <= q.squared_radius) &
                (n_f.dot(candidate.normal) >= q.cos_cone_angle);
      if(q.cos_cone_angle <= 0) // a zero normal passes the cone test only then
        in = in && candidate.normal.squaredNorm() > 0;
      const bool fresh = mark < s.seed_mark;
      const std::uint32_t new_mark = fresh ? (in ? accepted : rejected) : mark;
      s.face_marks[h] = new_mark;
      found_faces[number_of_faces] = h;
      number_of_faces += std::size_t(fresh & in);
      return new_mark == accepted;
    };
    const bool through_vertices = m_settings.adjacency == Face_adjacency::SHARED_VERTEX;
    auto scan_vertex = [&](Index v) {
      if(s.vertex_marks[v] == s.seed_mark)
        return;
      s.vertex_marks[v] = s.seed_mark;
      const Compressed_rows& around = m_mesh.vertex_faces;
      for(Index k = around.offsets[v]; k != around.offsets[v + 1]; ++k)
        consider(around.entries[k]);
    };

    // The seed passes eq. 1 by definition (even if rounding says n_f . n_f < cos omega).
    consider(static_cast<Index>(seed));
    if(s.patch_marks[m_mesh.patch_of[seed]] != accepted)
    {
      s.patch_marks[m_mesh.patch_of[seed]] = mixed;
      s.face_marks[seed] = accepted;
      number_of_faces = 0;
      found_faces[number_of_faces++] = static_cast<Index>(seed);
    }

    std::size_t face_head = 0, patch_head = 0;
    while(face_head < number_of_faces || patch_head < number_of_patches)
    {
      if(patch_head < number_of_patches)
      {
        // A patch inside N_f: only the edges that leave it can lead further.
        const Index p = found_patches[patch_head++];
        for(Index k = m_mesh.link_offsets[p]; k != m_mesh.link_offsets[p + 1]; ++k)
        {
          const Indexed_mesh::Link& link = m_mesh.links[k];
          if(!consider(link.neighbor) && through_vertices)
          {
            scan_vertex(link.ends[0]);
            scan_vertex(link.ends[1]);
          }
        }
        if(through_vertices)
          for(Index k = m_mesh.patch_split_fans.offsets[p]; k != m_mesh.patch_split_fans.offsets[p + 1]; ++k)
            scan_vertex(m_mesh.patch_split_fans.entries[k]);
        continue;
      }
      const Index f = found_faces[face_head++];
      const Triangle& t = m_mesh.faces[f];
      const std::array<Index, 3>& across = m_mesh.across[f];
      for(int k = 0; k < 3; ++k)
        if(across[k] != no_face && !consider(across[k]) && through_vertices)
        {
          scan_vertex(t[k]);
          scan_vertex(t[(k + 1) % 3]);
        }
      if(through_vertices)
        for(Index v : t)
          if(m_mesh.has_split_fan[v])
            scan_vertex(v);
    }
    s.number_of_faces = number_of_faces;
    s.number_of_patches = number_of_patches;
  }

  // The search of one face, then A_f = sum over N_f of w_g n_g n_g^T.
  Index accumulate(std::size_t seed, const Face_geometry& g, const Query& q, Scratch& s, Scatter& a) const
  {
    const Eigen::Vector3d& n_f = g.normal(seed);
    a.fill(0.);
    if(n_f.squaredNorm() == 0) // degenerate now: it has no normal to fit
      return 0;
    search(seed, g, q, s);
    // The six distinct entries, summed as scalars (cheaper than a generic rank-one update).
    double xx = 0, xy = 0, xz = 0, yy = 0, yz = 0, zz = 0;
    auto add = [&](Index f) {
      const Eigen::Vector3d& n_g = g.normal(f);
      // eq. 2: w_g = exp(-(angle(n_f, n_g) / (omega sigma))^2)
      double w = q.weight(n_f.dot(n_g));
      if(m_settings.area_weighted_fit)
        w *= g.areas[f];
      const double wx = w * n_g.x(), wy = w * n_g.y(), wz = w * n_g.z();
      xx += wx * n_g.x(); xy += wx * n_g.y(); xz += wx * n_g.z();
      yy += wy * n_g.y(); yz += wy * n_g.z(); zz += wz * n_g.z();
    };
    std::size_t size = s.number_of_faces;
    for(std::size_t i = 0; i < s.number_of_faces; ++i)
      add(s.faces[i]);
    for(std::size_t i = 0; i < s.number_of_patches; ++i)
    {
      const Index first = m_mesh.patch_offsets[s.patches[i]], last = m_mesh.patch_offsets[s.patches[i] + 1];
      for(Index f = first; f != last; ++f)
        add(f);
      size += last - first;
    }
    a = { xx, xy, xz, yy, yz, zz };
    return static_cast<Index>(size);
  }

  // The plane through the origin closest to the weighted normals is spanned by the two largest
  // eigenvectors of A_f; projecting onto it removes the component along the smallest one.
  static Eigen::Vector3d fit(const Eigen::Vector3d& n_f, const Scatter& a)
  {
    if(n_f.squaredNorm() == 0)
      return n_f;
    Eigen::Matrix3d scatter;
    scatter << a[0], a[1], a[2],
               a[1], a[3], a[4],
               a[2], a[4], a[5];
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(scatter, Eigen::ComputeEigenvectors);
    const Eigen::Vector3d e = eigen.eigenvectors().col(0);
    const Eigen::Vector3d projected = n_f - n_f.dot(e) * e;
    const double norm = projected.norm();
    // n_f carries weight 1 in A_f, so it is never the smallest eigenvector unless A_f is
    // isotropic; keep n_f then rather than normalising noise.
    return norm > 1e-12 ? Eigen::Vector3d(projected / norm) : n_f;
  }

  const Indexed_mesh& m_mesh;
  const Settings& m_settings;
  // Scratch lives as long as the run, so a thread allocates its marks once, not per iteration.
  Scratch m_serial_scratch;
  std::vector<Scatter> m_scatters;
  std::vector<Index> m_neighborhood_sizes; // per face, summed serially so the total is exact
  std::vector<Patch_bounds> m_patch_bounds; // of the current iterate
  std::optional<Query> m_last_query;
#ifdef CGAL_LINKED_WITH_TBB
  tbb::enumerable_thread_specific<Scratch> m_thread_scratch;
#endif
};

} // namespace Developable_approximation
} // namespace internal
} // namespace Polygon_mesh_processing
} // namespace CGAL

#endif // CGAL_PMP_INTERNAL_DEVELOPABLE_APPROXIMATION_GAUSS_IMAGE_THINNING_H
