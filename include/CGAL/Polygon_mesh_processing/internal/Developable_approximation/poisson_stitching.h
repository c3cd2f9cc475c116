// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The global step (paper, section 3.2): rotate every triangle onto its target normal and stitch
// the triangles back together by solving eq. 8,
//   (L + lambda_pos M + lambda_fair L^T L) V' = B + lambda_pos M V,
// for the free vertices, with L, M and the cotangent weights of the *initial* mesh, so that the
// matrix is factored once and each iteration costs one right-hand side and three back-solves.

#ifndef CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_APPROXIMATION_POISSON_STITCHING_H
#define CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_APPROXIMATION_POISSON_STITCHING_H

#include <CGAL/Polygon_mesh_processing/internal/Developable_approximation/face_geometry.h>
#include <CGAL/Polygon_mesh_processing/internal/Developable_approximation/indexed_mesh.h>
#include <CGAL/Polygon_mesh_processing/internal/Developable_approximation/ldlt_column_solve.h>
#include <CGAL/Polygon_mesh_processing/internal/Developable_approximation/parallel_loop.h>
#include <CGAL/Polygon_mesh_processing/internal/Developable_approximation/settings.h>

#include <CGAL/Eigen_solver_traits.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/version.h>
#include <CGAL/Weights/utils.h>
#if CGAL_VERSION_NR < 1060000000
#include <CGAL/Weights/internal/utils.h>
#endif

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/parallel_for.h>
#include <tbb/parallel_invoke.h>
#endif

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <type_traits>
#include <vector>

namespace CGAL {
namespace Polygon_mesh_processing {
namespace internal {
namespace Developable_approximation {

// cot of the angle at q in triangle (p, q, r), with CGAL's clamping of the cosine to
// [-0.999, 0.999] so that a nearly degenerate triangle cannot produce a huge weight; 0 when an
// edge at q has zero length (the angle is undefined; CGAL would divide by zero).
inline double clamped_cotangent(const Eigen::Vector3d& p, const Eigen::Vector3d& q, const Eigen::Vector3d& r)
{
  if(p == q || r == q)
    return 0;
  typedef CGAL::Simple_cartesian<double> K;
  const K::Point_3 pp(p.x(), p.y(), p.z()), qq(q.x(), q.y(), q.z()), rr(r.x(), r.y(), r.z());
#if CGAL_VERSION_NR < 1060000000
  return CGAL::Weights::internal::cotangent_3_clamped(K(), pp, qq, rr);
#else
  return CGAL::Weights::cotangent_3_clamped(pp, qq, rr, K());
#endif
}

// The half cotangent weights of a face make the quadratic form sum_k w_k |v_i - v_j|^2 (over its
// three edges) positive semi-definite if and only if their sum and the sum of their pairwise
// products are non-negative. Exact cotangents always do (the products sum to 1/4); clamped ones
// of a needle or a zero-area face may not, and one such face can make the whole system
// indefinite. Then the negative weights are set to 0, which leaves a sum of squares.
inline void make_positive_semidefinite(std::array<double, 3>& w)
{
  for(double& x : w)
    if(!std::isfinite(x))
      x = 0;
  const double sum = w[0] + w[1] + w[2];
  const double products = w[0] * w[1] + w[1] * w[2] + w[2] * w[0];
  if(sum >= 0 && products >= 0)
    return;
  for(double& x : w)
    x = (std::max)(x, 0.);
}

// The shortest rotation taking the unit normal n onto the unit target t, by Rodrigues' formula
// R = c I + [k]x + k k^T / (1 + c), with c = n . t and k = n x t, and 1 + c = |n + t|^2 / 2, which
// does not cancel when t nears -n. Not Eigen's Quaternion::FromTwoVectors: for opposite vectors
// it finds an axis with a JacobiSVD, whose instantiation made a user's translation unit take 6 %
// longer to compile and 29 % more memory (53.0 s and 1.63 GB against 50.0 s and 1.27 GB, GCC 12,
// -O3); a whole run's CPU time is the same within 1 %. When t is within 1e-3 rad of -n the axis
// is ill-defined, and R is a half turn about an axis a perpendicular to n (2 a a^T - I, which
// takes n to -n) followed by the shortest rotation from -n to t. The local step never asks for
// that (a target is n projected onto a plane, so n . t >= 0). A degenerate face (zero normal) is
// not rotated.
inline Eigen::Matrix3d shortest_rotation(const Eigen::Vector3d& n, const Eigen::Vector3d& t)
{
  if(!(n.squaredNorm() > 0 && t.squaredNorm() > 0))
    return Eigen::Matrix3d::Identity();
  const double one_plus_c = 0.5 * (n + t).squaredNorm();
  if(one_plus_c < 5e-7)
  {
    const Eigen::Vector3d a = n.unitOrthogonal();
    const Eigen::Matrix3d half_turn = 2 * a * a.transpose() - Eigen::Matrix3d::Identity();
    return shortest_rotation(-n, t) * half_turn;
  }
  const Eigen::Vector3d k = n.cross(t);
  Eigen::Matrix3d cross_matrix;
  cross_matrix << 0, -k.z(), k.y(),
                  k.z(), 0, -k.x(),
                  -k.y(), k.x(), 0;
  return n.dot(t) * Eigen::Matrix3d::Identity() + cross_matrix + (k * k.transpose()) / one_plus_c;
}

// Whether concurrent linear_solver() calls on one factorisation are safe.
template <typename SparseSolver>
struct Has_reentrant_solve : std::false_type {};
template <typename Matrix, int UpLo, typename Ordering>
struct Has_reentrant_solve<CGAL::Eigen_solver_traits<Eigen::SimplicialLDLT<Matrix, UpLo, Ordering> > >
  : std::true_type {};
template <typename Matrix, int UpLo, typename Ordering>
struct Has_reentrant_solve<CGAL::Eigen_solver_traits<Eigen::SimplicialLLT<Matrix, UpLo, Ordering> > >
  : std::true_type {};

// Whether the solver is Eigen's SimplicialLDLT, whose factor solve_columns() reads directly.
template <typename SparseSolver>
struct Is_simplicial_ldlt : std::false_type {};
template <typename Matrix, int UpLo, typename Ordering>
struct Is_simplicial_ldlt<CGAL::Eigen_solver_traits<Eigen::SimplicialLDLT<Matrix, UpLo, Ordering> > >
  : std::true_type {};

// `SparseSolver` is a model of `SparseLinearAlgebraWithFactorTraits_d`.
template <typename SparseSolver>
class Poisson_stitching
{
  typedef typename SparseSolver::Matrix Solver_matrix;
  typedef typename SparseSolver::Vector Solver_vector;
  typedef Eigen::SparseMatrix<double> Sparse;
  static constexpr Index fixed = Index(-1);

public:
  Poisson_stitching(const Indexed_mesh& mesh, const Settings& settings, const SparseSolver& solver)
    : m_mesh(mesh), m_settings(settings), m_solver(solver)
  {}

  Poisson_stitching(const Poisson_stitching&) = delete; // the solver points into m_matrix
  Poisson_stitching& operator=(const Poisson_stitching&) = delete;

  // Assembles and factors the system matrix of the initial mesh. Returns false if the solver
  // cannot factor it.
  bool factor()
  {
    const Sparse laplacian = cotangent_laplacian();
    apply_mass_floor();
    Sparse system = laplacian + Sparse(m_settings.fairing_weight * (laplacian.transpose() * laplacian));
    for(std::size_t v = 0; v < m_mass.size(); ++v)
      system.coeffRef(v, v) += (m_settings.position_weight + m_settings.input_position_weight) * m_mass[v];
    restrict_to_free_vertices(system);
    const std::size_t n = m_free_vertices.size();
    if(n == 0)
      return true;
    allocate_right_hand_sides(n);
    return m_solver.factor(*m_matrix, m_denominator) && m_denominator != 0 &&
           std::isfinite(m_denominator);
  }

  // Rotates each face of `current` (whose normals are in `geometry`) onto `targets` by the
  // shortest rotation and solves eq. 8 for `next`. The data term pulls toward `current` (V of
  // Algorithm 1, the previous iterate), as the paper writes it, and, with input_position_weight,
  // toward the input as well. With the barycentric mass of a mesh of unit diameter, the paper's
  // lambda_pos M is about 1e-7 of the cotangent weights: its term only regularises.
  // Returns false if a solve fails or yields a non-finite coordinate.
  template <typename ConcurrencyTag>
  bool solve(const std::vector<Eigen::Vector3d>& current,
             const Face_geometry& geometry,
             const std::vector<Eigen::Vector3d>& targets,
             std::vector<Eigen::Vector3d>& next)
  {
    const std::size_t nf = m_mesh.faces.size();
    next = current;
    const std::size_t n = m_free_vertices.size();
    if(n == 0)
      return true;

    // B of eq. 8: the divergence of the rotated edges, w_ij R_f (v_i - v_j) added at i and
    // subtracted at j. Each face's three terms first, then each vertex gathers the terms of its
    // faces in the order of its row of vertex_faces: parallel, and the sums do not depend on the
    // number of threads.
    m_rotated_edges.resize(nf);
    parallel_loop<ConcurrencyTag>(nf, 2048, [&](std::size_t begin, std::size_t end) {
      for(std::size_t f = begin; f < end; ++f)
      {
        const Eigen::Matrix3d rotation = shortest_rotation(geometry.normal(f), targets[f]);
        const Triangle& t = m_mesh.faces[f];
        for(int k = 0; k < 3; ++k)
          m_rotated_edges[f][k] = m_half_cotangents[f][k] * (rotation * (current[t[(k + 1) % 3]] - current[t[(k + 2) % 3]]));
      }
    });

    const std::vector<Eigen::Vector3d>& input = m_mesh.points;
    const double to_current = m_settings.position_weight, to_input = m_settings.input_position_weight;
    const Compressed_rows& around = m_mesh.vertex_faces;
    parallel_loop<ConcurrencyTag>(n, 2048, [&](std::size_t begin, std::size_t end) {
      for(std::size_t r = begin; r < end; ++r)
      {
        const Index v = m_free_vertices[r];
        Eigen::Vector3d b = Eigen::Vector3d::Zero();
        for(Index k = around.offsets[v]; k != around.offsets[v + 1]; ++k)
        {
          const Index f = around.entries[k];
          const Triangle& t = m_mesh.faces[f];
          const int c = t[0] == v ? 0 : (t[1] == v ? 1 : 2);
          // v is the first end of the edge opposite corner c+2 and the second of that opposite c+1.
          b += m_rotated_edges[f][(c + 2) % 3] - m_rotated_edges[f][(c + 1) % 3];
        }
        b += to_current * m_mass[v] * current[v] - m_constrained_terms[r];
        if(to_input != 0)
          b += to_input * m_mass[v] * input[v];
        for(int c = 0; c < 3; ++c)
          m_rhs[c][r] = b[c];
      }
    });
    if(!solve_three<ConcurrencyTag>())
      return false;

    for(std::size_t r = 0; r < n; ++r)
    {
      const Eigen::Vector3d p =
        Eigen::Vector3d(m_solution[0][r], m_solution[1][r], m_solution[2][r]) / m_denominator;
      if(!std::isfinite(p.x()) || !std::isfinite(p.y()) || !std::isfinite(p.z()))
        return false;
      next[m_free_vertices[r]] = p;
    }
    return true;
  }

  // The solver that factor() factored (the set-up benchmark reads its factor).
  const SparseSolver& solver() const { return m_solver; }

private:
  // The steps of factor().

  // L of the input mesh from the half cotangent weight of each edge of each face (w_ij of eq. 4:
  // entry k of a face belongs to the edge opposite corner k), and the barycentric masses.
  Sparse cotangent_laplacian()
  {
    const std::vector<Eigen::Vector3d>& x = m_mesh.points;
    const std::size_t nf = m_mesh.faces.size();
    m_half_cotangents.resize(nf);
    std::vector<Eigen::Triplet<double>> entries;
    entries.reserve(12 * nf);
    m_mass.assign(x.size(), 0.);
    for(std::size_t f = 0; f < nf; ++f)
    {
      const Triangle& t = m_mesh.faces[f];
      for(int k = 0; k < 3; ++k)
      {
        const Index a = t[k], i = t[(k + 1) % 3], j = t[(k + 2) % 3];
        m_half_cotangents[f][k] = 0.5 * clamped_cotangent(x[i], x[a], x[j]);
      }
      make_positive_semidefinite(m_half_cotangents[f]);
      for(int k = 0; k < 3; ++k)
      {
        const Index i = t[(k + 1) % 3], j = t[(k + 2) % 3];
        const double w = m_half_cotangents[f][k];
        entries.emplace_back(i, i, w);
        entries.emplace_back(j, j, w);
        entries.emplace_back(i, j, -w);
        entries.emplace_back(j, i, -w);
      }
      // Barycentric mass matrix: a third of each incident face's area.
      const double area = 0.5 * (x[t[1]] - x[t[0]]).cross(x[t[2]] - x[t[0]]).norm();
      for(Index v : t)
        m_mass[v] += area / 3.;
    }
    Sparse laplacian(x.size(), x.size());
    laplacian.setFromTriplets(entries.begin(), entries.end());
    return laplacian;
  }

  // Every vertex gets a mass, however small: with each face's form positive semi-definite, the
  // system is then positive definite, also where faces of zero area leave a vertex (or a whole
  // component) without mass. The floor, 1e-12 of the mean mass, changes no ordinary vertex.
  // The mean is over the vertices of faces, so that isolated vertices (held fixed) change nothing.
  void apply_mass_floor()
  {
    double total_mass = 0;
    std::size_t vertices_of_faces = 0;
    for(std::size_t v = 0; v < m_mass.size(); ++v)
    {
      total_mass += m_mass[v];
      vertices_of_faces += m_mesh.vertex_faces.offsets[v + 1] != m_mesh.vertex_faces.offsets[v];
    }
    const double mass_floor = 1e-12 * (total_mass > 0 ? total_mass / double(vertices_of_faces) : 1.);
    for(double& m : m_mass)
      m = (std::max)(m, mass_floor);
  }

  // The unknowns are the free vertices. A constrained vertex's column moves to the right-hand
  // side, as a constant since constrained vertices never move.
  void restrict_to_free_vertices(const Sparse& system)
  {
    const std::vector<Eigen::Vector3d>& x = m_mesh.points;
    m_free_index.assign(x.size(), fixed);
    m_free_vertices.clear();
    for(std::size_t v = 0; v < x.size(); ++v)
      if(!m_mesh.is_constrained[v])
      {
        m_free_index[v] = static_cast<Index>(m_free_vertices.size());
        m_free_vertices.push_back(static_cast<Index>(v));
      }
    const std::size_t n = m_free_vertices.size();
    m_constrained_terms.assign(n, Eigen::Vector3d::Zero());
    if(n == 0)
      return;
    // The square constructor of the concept: CGAL 5.5's Eigen_sparse_matrix(rows, columns)
    // reads a member before it sets it (UndefinedBehaviorSanitizer reports it).
    m_matrix.reset(new Solver_matrix(static_cast<int>(n)));
    for(int col = 0; col < system.outerSize(); ++col)
      for(Sparse::InnerIterator it(system, col); it; ++it)
      {
        const Index r = m_free_index[it.row()], c = m_free_index[it.col()];
        if(r == fixed)
          continue;
        if(c == fixed)
          m_constrained_terms[r] += it.value() * x[it.col()];
        else
          m_matrix->set_coef(r, c, it.value(), true);
      }
  }

  // Built in place: the vector type of the concept need not be assignable (CGAL 5.5's
  // Eigen_vector is not).
  void allocate_right_hand_sides(std::size_t n)
  {
    m_rhs.clear();
    m_solution.clear();
    m_rhs.reserve(3);
    m_solution.reserve(3);
    for(int c = 0; c < 3; ++c)
    {
      m_rhs.emplace_back(n);
      m_solution.emplace_back(n);
    }
  }

  template <typename ConcurrencyTag>
  bool solve_three()
  {
    return solve_three<ConcurrencyTag>(Is_simplicial_ldlt<SparseSolver>());
  }

  // Eigen's SimplicialLDLT (the default): the columns in one pass over the factor, which costs
  // about what one column alone does (the loads of L are the cost). With threads, x and y in one
  // pass and z in another, concurrently. Measured against three calls of Eigen's solve()
  // (2026-12-16): the global step 1.4x (bunny_small) to 1.7x (bunny) faster sequentially, 5-8 %
  // of a whole run; 1.12-1.18x with two threads. The figures are Eigen's own either way (tested).
  template <typename ConcurrencyTag>
  bool solve_three(std::true_type)
  {
    const auto& ldlt = m_solver.solver();
    auto b = [&](int c) -> const double* { return m_rhs[c].data(); };
    auto x = [&](int c) { return m_solution[c].data(); };
#ifdef CGAL_LINKED_WITH_TBB
    if(runs_in_parallel<ConcurrencyTag>())
    {
      bool ok[2] = { false, false };
      tbb::parallel_invoke(
        [&] { ok[0] = solve_columns<2>(ldlt, { b(0), b(1) }, { x(0), x(1) }, m_work[0]); },
        [&] { ok[1] = solve_columns<1>(ldlt, { b(2) }, { x(2) }, m_work[1]); });
      return ok[0] && ok[1];
    }
#endif
    return solve_columns<3>(ldlt, { b(0), b(1), b(2) }, { x(0), x(1), x(2) }, m_work[0]);
  }

  // Any other model of the concept: three back-substitutions, concurrently for the solvers known
  // to solve without writing to shared state (Eigen's direct sparse Cholesky factorisations),
  // serially otherwise, since the concept promises no re-entrancy.
  template <typename ConcurrencyTag>
  bool solve_three(std::false_type)
  {
#ifdef CGAL_LINKED_WITH_TBB
    if(runs_in_parallel<ConcurrencyTag>() && Has_reentrant_solve<SparseSolver>::value)
    {
      bool ok[3] = { false, false, false };
      tbb::parallel_for(0, 3, [&](int c) { ok[c] = m_solver.linear_solver(m_rhs[c], m_solution[c]); });
      return ok[0] && ok[1] && ok[2];
    }
#endif
    for(int c = 0; c < 3; ++c)
      if(!m_solver.linear_solver(m_rhs[c], m_solution[c]))
        return false;
    return true;
  }

  const Indexed_mesh& m_mesh;
  const Settings& m_settings;
  SparseSolver m_solver;
  std::unique_ptr<Solver_matrix> m_matrix; // must outlive the factorization, which may point into it

  std::vector<std::array<double, 3>> m_half_cotangents;
  std::vector<double> m_mass;
  std::vector<Index> m_free_index;
  std::vector<Index> m_free_vertices;
  std::vector<Eigen::Vector3d> m_constrained_terms;
  // A solver of the concept returns D*X for the solution X (`factor(A, D)`).
  double m_denominator = 1;

  // Per-iteration buffers, allocated once.
  std::vector<std::array<Eigen::Vector3d, 3> > m_rotated_edges; // per face, per edge as m_half_cotangents
  std::vector<Solver_vector> m_rhs;
  std::vector<Solver_vector> m_solution;
  std::vector<double> m_work[2]; // of solve_columns(), one per concurrent pass
};

} // namespace Developable_approximation
} // namespace internal
} // namespace Polygon_mesh_processing
} // namespace CGAL

#endif // CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_APPROXIMATION_POISSON_STITCHING_H
