// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The refinement of a segmentation: vertex positions that make every vertex inside a patch flat
// (angle defect within a bound), each vertex within a distance of its reference position.
//
// The unknowns are offsets t_v along the vertex normals: they bend the surface, where a move in
// the tangent plane mostly slides the mesh along it (Zhao et al. move all three coordinates), and
// one unknown per vertex keeps the system a third of the size. Each outer
// step linearises the defects K_v(t) of the inner vertices and solves the damped normal equations
// (Levenberg-Marquardt)
//   (J^T J + lambda L + mu diag(J^T J)) dt = -J^T K,
// L the graph Laplacian, which spreads a correction over neighbours instead of spiking a single
// vertex. The step is kept if the sum of squared defects decreases, no face turns over, and after
// each vertex is brought back within its distance bound; else mu grows and the step is solved
// again. Only the inner vertices have residuals: a vertex on a seam or border is free to keep its
// curvature, which is what a seam is for.

#ifndef CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_PATCHES_PATCH_REFINEMENT_H
#define CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_PATCHES_PATCH_REFINEMENT_H

#include <CGAL/Polygon_mesh_processing/internal/Developable_patches/patch_input.h>
#include <CGAL/Polygon_mesh_processing/internal/Developable_patches/refinement_settings.h>

#include <CGAL/Eigen_solver_traits.h>
#include <CGAL/Eigen_sparse_matrix.h>
#include <CGAL/Eigen_vector.h>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <Eigen/SparseCholesky>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <memory>
#include <utility>
#include <vector>

namespace CGAL {
namespace Polygon_mesh_processing {
namespace internal {
namespace Developable_patches {

class Patch_refinement
{
  typedef CGAL::Eigen_solver_traits<Eigen::SimplicialLDLT<CGAL::Eigen_sparse_matrix<double>::EigenType> > Solver;

public:
  // `patch_of` gives the patch of each face (ids below `number_of_patches`), `reference` the point
  // each vertex is measured from, `is_fixed` the vertices that must not move.
  Patch_refinement(const Patch_input& input, const std::vector<Index>& patch_of, std::size_t number_of_patches,
                   const std::vector<Eigen::Vector3d>& reference, const std::vector<char>& is_fixed,
                   const Refinement_settings& settings)
    : m_input(input), m_number_of_patches(number_of_patches), m_reference(reference),
      m_settings(settings)
  {
    const std::size_t nv = input.points.size(), nf = input.faces.size();
    m_corner_offset.assign(nv + 1, 0);
    for(const auto& t : input.faces)
      for(Index v : t)
        ++m_corner_offset[v + 1];
    for(std::size_t v = 0; v < nv; ++v)
      m_corner_offset[v + 1] += m_corner_offset[v];
    m_corners.resize(3 * nf);
    std::vector<Index> next(m_corner_offset.begin(), m_corner_offset.end() - 1);
    for(Index f = 0; f < nf; ++f)
      for(int k = 0; k < 3; ++k)
        m_corners[next[input.faces[f][k]]++] = 3 * f + k;

    // Inner: an interior vertex whose umbrella is one closed wedge (no user seam) of one patch.
    m_inner_patch.assign(nv, no_index);
    for(Index v = 0; v < nv; ++v)
    {
      if(!input.can_be_interior[v] || m_corner_offset[v] == m_corner_offset[v + 1])
        continue;
      const Index first = m_corners[m_corner_offset[v]];
      const Index patch = patch_of[first / 3];
      bool inner = true;
      for(Index c = m_corner_offset[v]; c < m_corner_offset[v + 1] && inner; ++c)
        inner = patch_of[m_corners[c] / 3] == patch && input.wedge_is_closed[input.corner_wedge[m_corners[c] / 3][m_corners[c] % 3]];
      if(inner)
        m_inner_patch[v] = patch;
    }

    // The unknowns: the vertices that may move and either are inner or touch an inner vertex
    // (others have no residual and would only be held by the damping).
    std::vector<char> touches(nv, 0);
    for(Index f = 0; f < nf; ++f)
    {
      const auto& t = input.faces[f];
      if(m_inner_patch[t[0]] != no_index || m_inner_patch[t[1]] != no_index || m_inner_patch[t[2]] != no_index)
        touches[t[0]] = touches[t[1]] = touches[t[2]] = 1;
    }
    m_unknown.assign(nv, no_index);
    for(Index v = 0; v < nv; ++v)
      if(touches[v] && !is_fixed[v])
      {
        m_unknown[v] = Index(m_moving.size());
        m_moving.push_back(v);
      }
    // Only the defects of the inner vertices with a moving vertex in their star can change, and
    // only the faces at a moving vertex: the steps work on those, so that refining a few patches
    // of a large mesh costs what those patches cost.
    for(Index f = 0; f < nf; ++f)
    {
      const auto& t = input.faces[f];
      if(m_unknown[t[0]] != no_index || m_unknown[t[1]] != no_index || m_unknown[t[2]] != no_index)
        m_moving_faces.push_back(f);
    }
    std::vector<char> is_residual(nv, 0);
    for(Index f : m_moving_faces)
      for(Index v : input.faces[f])
        is_residual[v] = m_inner_patch[v] != no_index;
    for(Index v = 0; v < nv; ++v)
      if(is_residual[v])
        m_residuals.push_back(v);
    m_edges.clear();
    for(Index f = 0; f < nf; ++f)
      for(int k = 0; k < 3; ++k)
      {
        const Index a = input.faces[f][k], b = input.faces[f][(k + 1) % 3];
        if((input.across[f][k] == no_index || a < b) && m_unknown[a] != no_index && m_unknown[b] != no_index)
          m_edges.emplace_back(m_unknown[a], m_unknown[b]);
      }
    double total = 0;
    for(double l : input.edge_length)
      total += l;
    m_length_scale = input.edge_length.empty() ? 1. : total / double(input.edge_length.size());
    if(!(m_length_scale > 0))
      m_length_scale = 1.;
  }

  void run(Refinement_outcome& out)
  {
    std::vector<Eigen::Vector3d> points = m_input.points;
    const std::size_t nv = points.size();
    // A vertex that starts farther than d from its reference may stay where it is, not go farther.
    m_allowed.assign(nv, 0.);
    for(std::size_t v = 0; v < nv; ++v)
      m_allowed[v] = (std::max)(m_settings.maximum_deviation, (points[v] - m_reference[v]).norm());

    double max_defect = 0;
    double objective = squared_defects(points, &max_defect);
    // The inner vertices measured: all, or only those whose defect can change.
    std::vector<Index> measured;
    if(m_settings.measure_moving_part_only)
      measured = m_residuals;
    else
      for(Index v = 0; v < nv; ++v)
        if(m_inner_patch[v] != no_index)
          measured.push_back(v);
    out.initial_max_inner_defect = 0;
    out.initial_max_inner_defect_of_patch.assign(m_number_of_patches, 0.);
    for(Index v : measured)
    {
      const double k = std::abs(angle_defect(points, v));
      out.initial_max_inner_defect = (std::max)(out.initial_max_inner_defect, k);
      double& of_patch = out.initial_max_inner_defect_of_patch[m_inner_patch[v]];
      of_patch = (std::max)(of_patch, k);
    }
    // Stop below half the bound: the margin absorbs the rounding of the user's point type.
    const double target = 0.5 * m_settings.maximum_angle_defect;
    double mu = 1e-2;
    std::vector<Eigen::Vector3d> trial;
    std::size_t it = 0;
    for(; it < m_settings.maximum_iterations && max_defect > target && !m_moving.empty(); ++it)
    {
      bool accepted = false;
      for(int attempt = 0; attempt < 8 && !accepted; ++attempt)
      {
        if(step(points, mu, trial))
        {
          double trial_max = 0;
          const double trial_objective = squared_defects(trial, &trial_max);
          if(trial_objective < objective)
          {
            points.swap(trial);
            objective = trial_objective;
            max_defect = trial_max;
            mu = (std::max)(1e-8, mu / 3);
            accepted = true;
            continue;
          }
        }
        mu *= 4;
      }
      if(!accepted)
        break; // no step lowers the defects within the bounds: converged as far as they allow
    }

    out.iterations = it;
    out.max_inner_defect = 0;
    out.inner_vertices = out.inner_vertices_above_bound = out.vertices_at_deviation_bound = 0;
    out.max_inner_defect_of_patch.assign(m_number_of_patches, 0.);
    for(Index v : measured)
    {
      const double k = std::abs(angle_defect(points, v));
      ++out.inner_vertices;
      out.inner_vertices_above_bound += k > m_settings.maximum_angle_defect;
      out.max_inner_defect = (std::max)(out.max_inner_defect, k);
      double& of_patch = out.max_inner_defect_of_patch[m_inner_patch[v]];
      of_patch = (std::max)(of_patch, k);
    }
    out.max_deviation = 0;
    for(Index v : (m_settings.measure_moving_part_only ? m_moving : all_vertices(nv)))
    {
      const double dist = (points[v] - m_reference[v]).norm();
      out.max_deviation = (std::max)(out.max_deviation, dist);
      out.vertices_at_deviation_bound += m_unknown[v] != no_index && dist >= m_allowed[v] * (1 - 1e-6) && dist > 0;
    }
    out.points.swap(points);
  }

  static std::vector<Index> all_vertices(std::size_t n)
  {
    std::vector<Index> all(n);
    for(std::size_t v = 0; v < n; ++v)
      all[v] = Index(v);
    return all;
  }

  double angle_defect(const std::vector<Eigen::Vector3d>& p, Index v) const
  {
    double sum = 0;
    for(Index c = m_corner_offset[v]; c < m_corner_offset[v + 1]; ++c)
    {
      const auto& t = m_input.faces[m_corners[c] / 3];
      const int k = m_corners[c] % 3;
      const Eigen::Vector3d u = p[t[(k + 1) % 3]] - p[t[k]], w = p[t[(k + 2) % 3]] - p[t[k]];
      sum += std::atan2(u.cross(w).norm(), u.dot(w));
    }
    return 2 * CGAL_PI - sum;
  }

private:
  double squared_defects(const std::vector<Eigen::Vector3d>& p, double* max_abs) const
  {
    double sum = 0, largest = 0;
    for(Index v : m_residuals)
    {
      const double k = angle_defect(p, v);
      sum += k * k;
      largest = (std::max)(largest, std::abs(k));
    }
    *max_abs = largest;
    return sum;
  }

  // Area-weighted vertex normals (of the moving vertices; the others get partial sums).
  std::vector<Eigen::Vector3d> normals(const std::vector<Eigen::Vector3d>& p) const
  {
    std::vector<Eigen::Vector3d> n(p.size(), Eigen::Vector3d::Zero());
    for(Index f : m_moving_faces)
    {
      const auto& t = m_input.faces[f];
      const Eigen::Vector3d area_normal = (p[t[1]] - p[t[0]]).cross(p[t[2]] - p[t[0]]);
      for(Index v : t)
        n[v] += area_normal;
    }
    for(Eigen::Vector3d& x : n)
    {
      const double l = x.norm();
      x = l > 0 ? Eigen::Vector3d(x / l) : Eigen::Vector3d::Zero();
    }
    return n;
  }

  // One damped Gauss-Newton step from `p` into `q`; false if the system cannot be solved, a face
  // turns over or a value is not finite.
  bool step(const std::vector<Eigen::Vector3d>& p, double mu, std::vector<Eigen::Vector3d>& q)
  {
    const std::size_t n = m_moving.size();
    const std::vector<Eigen::Vector3d> normal = normals(p);
    // Rows of J (scaled: the unknown is t / h, h the mean edge length, so that the system does not
    // depend on the mesh's unit).
    std::vector<Eigen::Triplet<double> > triplets;
    triplets.reserve(m_triplet_count);
    Eigen::VectorXd rhs = Eigen::VectorXd::Zero(Eigen::Index(n));
    Eigen::VectorXd diagonal = Eigen::VectorXd::Zero(Eigen::Index(n));
    std::vector<std::pair<Index, double> > row;
    for(Index v : m_residuals)
    {
      row.clear();
      double sum = 0;
      for(Index c = m_corner_offset[v]; c < m_corner_offset[v + 1]; ++c)
      {
        const auto& t = m_input.faces[m_corners[c] / 3];
        const int k = m_corners[c] % 3;
        const Index ia = t[k], ib = t[(k + 1) % 3], ic = t[(k + 2) % 3];
        const Eigen::Vector3d u = p[ib] - p[ia], w = p[ic] - p[ia];
        const Eigen::Vector3d cross = u.cross(w);
        const double cross_length = cross.norm();
        sum += std::atan2(cross_length, u.dot(w));
        // The gradient of the angle at a: -(n x u)/|u|^2 at b, (n x w)/|w|^2 at c, minus both at a
        // (zero at a degenerate corner, whose entries stay so that the pattern does not change).
        const bool degenerate = !(cross_length > 0);
        const Eigen::Vector3d face_normal = degenerate ? Eigen::Vector3d::Zero() : Eigen::Vector3d(cross / cross_length);
        const Eigen::Vector3d gb = degenerate ? Eigen::Vector3d::Zero() : Eigen::Vector3d(-face_normal.cross(u) / u.squaredNorm());
        const Eigen::Vector3d gc = degenerate ? Eigen::Vector3d::Zero() : Eigen::Vector3d(face_normal.cross(w) / w.squaredNorm());
        const Eigen::Vector3d ga = -(gb + gc);
        // K = 2 pi - sum of angles: dK = -d(angle).
        const Index corner[3] = { ia, ib, ic };
        const Eigen::Vector3d* gradient[3] = { &ga, &gb, &gc };
        for(int j = 0; j < 3; ++j)
          if(m_unknown[corner[j]] != no_index)
            row.emplace_back(m_unknown[corner[j]], -gradient[j]->dot(normal[corner[j]]) * m_length_scale);
      }
      const double defect = 2 * CGAL_PI - sum;
      std::sort(row.begin(), row.end());
      std::size_t m = 0;
      for(std::size_t i = 0; i < row.size(); ++i)
        if(m > 0 && row[m - 1].first == row[i].first)
          row[m - 1].second += row[i].second;
        else
          row[m++] = row[i];
      row.resize(m);
      for(const auto& x : row)
      {
        rhs[x.first] -= x.second * defect;
        diagonal[x.first] += x.second * x.second;
        for(const auto& y : row)
          if(y.first <= x.first)
            triplets.emplace_back(x.first, y.first, x.second * y.second);
      }
    }
    // Relative to the mean diagonal of J^T J, so that the smoothing neither dominates where the
    // defects are spread thin (a spherical cap) nor vanishes where they are concentrated.
    const double mean_diagonal = n > 0 ? diagonal.sum() / double(n) : 0.;
    const double laplacian_weight = 1e-2 * mean_diagonal / 6;
    for(const auto& e : m_edges)
    {
      const Index a = (std::max)(e.first, e.second), b = (std::min)(e.first, e.second);
      triplets.emplace_back(a, a, laplacian_weight);
      triplets.emplace_back(b, b, laplacian_weight);
      triplets.emplace_back(a, b, -laplacian_weight);
    }
    for(Index i = 0; i < n; ++i)
      triplets.emplace_back(i, i, mu * (diagonal[i] + 1e-6) + 1e-12);

    m_triplet_count = triplets.size();

    // The concept's square constructor (CGAL 5.5's (rows, columns) one reads a member before it sets it).
    std::unique_ptr<CGAL::Eigen_sparse_matrix<double> > matrix(new CGAL::Eigen_sparse_matrix<double>(static_cast<int>(n)));
    for(const auto& t : triplets)
      matrix->set_coef(std::size_t(t.row()), std::size_t(t.col()), t.value(), true);
    // The solver reads the lower triangle only; the matrix is symmetric. Every step has the same
    // pattern: the first is factored through the traits, the next reuse its ordering and symbolic
    // analysis (the ordering took a third of the time of a merging).
    if(!m_first_matrix)
    {
      double denominator = 1;
      m_first_matrix = std::move(matrix);
      if(!m_solver.factor(*m_first_matrix, denominator))
        return false;
    }
    else
    {
      m_solver.solver().factorize(matrix->eigen_object());
      if(m_solver.solver().info() != Eigen::Success)
        return false;
    }
    Solver::Vector b(static_cast<int>(n)), x(static_cast<int>(n));
    for(Index i = 0; i < n; ++i)
      b[i] = rhs[i];
    if(!m_solver.linear_solver(b, x))
      return false;

    q = p;
    for(Index i = 0; i < n; ++i)
    {
      const Index v = m_moving[i];
      if(!std::isfinite(x[i]))
        return false;
      q[v] += (x[i] * m_length_scale) * normal[v];
      const Eigen::Vector3d away = q[v] - m_reference[v];
      const double dist = away.norm();
      if(dist > m_allowed[v])
        q[v] = m_reference[v] + away * (m_allowed[v] / dist);
    }
    // No face may turn over (the flat pieces would flip) or collapse.
    for(Index f : m_moving_faces)
    {
      const auto& t = m_input.faces[f];
      const Eigen::Vector3d before = (p[t[1]] - p[t[0]]).cross(p[t[2]] - p[t[0]]);
      const Eigen::Vector3d after = (q[t[1]] - q[t[0]]).cross(q[t[2]] - q[t[0]]);
      if(before.squaredNorm() > 0 && !(after.dot(before) > 0.25 * before.squaredNorm()))
        return false;
    }
    return true;
  }

  const Patch_input& m_input;
  std::size_t m_number_of_patches;
  const std::vector<Eigen::Vector3d>& m_reference;
  Refinement_settings m_settings;
  std::vector<Index> m_corner_offset, m_corners; // the corners at each vertex
  std::vector<Index> m_inner_patch;              // the patch of an inner vertex, else no_index
  std::vector<Index> m_unknown, m_moving;        // vertex -> unknown, unknown -> vertex
  std::vector<Index> m_moving_faces;             // the faces at a moving vertex
  std::vector<Index> m_residuals;                // the inner vertices whose defect can change
  std::vector<std::pair<Index, Index> > m_edges; // between two unknowns
  double m_length_scale = 1;
  std::vector<double> m_allowed;                 // the distance each vertex may keep from its reference
  Solver m_solver;                               // factored at every step, analysed once
  std::unique_ptr<CGAL::Eigen_sparse_matrix<double> > m_first_matrix; // the one the traits factored
  std::size_t m_triplet_count = 0;
};

} // namespace Developable_patches
} // namespace internal
} // namespace Polygon_mesh_processing
} // namespace CGAL

#endif // CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_PATCHES_PATCH_REFINEMENT_H
