// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// As-rigid-as-possible refinement of a flat layout (Liu et al. 2008, the local-global ARAP
// parameterisation): alternately the best rotation of each triangle onto its 3D shape, and the
// layout that best fits all rotated triangles (one prefactored sparse solve per coordinate).
//
// Why not CGAL's ARAP_parameterizer_3: on the patches of a mesh after developable_approximation()
// its linear system could not be solved (ERROR_CANNOT_SOLVE_LINEAR_SYSTEM) for many of the
// larger fandisk patches, from the unclamped cotangent weights of thin triangles; and it starts
// from an LSCM layout, where the isometric layout is already nearly right. Here the weights are
// clamped to [0.01, 100] (positive: the pinned system is symmetric positive definite, so the
// factorisation cannot fail), and the iteration starts from the isometric layout.

#ifndef CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_PATCHES_RIGID_LAYOUT_REFINEMENT_H
#define CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_PATCHES_RIGID_LAYOUT_REFINEMENT_H

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

namespace CGAL {
namespace Polygon_mesh_processing {
namespace internal {
namespace Developable_patches {

// Each triangle in its own plane (x along its first edge), and the half cotangent weight of the
// angle opposite each of its sides (side k from corner k to k+1), clamped to [0.01, 100].
struct Flat_triangles
{
  std::vector<std::array<Eigen::Vector2d, 3> > corners;
  std::vector<std::array<double, 3> > weight;
};

template <typename Triangles>
Flat_triangles flatten_triangles(const std::vector<Eigen::Vector3d>& points, const Triangles& triangles)
{
  Flat_triangles flat;
  const std::size_t nt = triangles.size();
  flat.corners.resize(nt);
  flat.weight.resize(nt);
  for(std::size_t t = 0; t < nt; ++t)
  {
    const Eigen::Vector3d& a = points[triangles[t][0]];
    const Eigen::Vector3d& b = points[triangles[t][1]];
    const Eigen::Vector3d& c = points[triangles[t][2]];
    const Eigen::Vector3d ab = b - a, ac = c - a;
    const double l = ab.norm();
    const double along = l > 0 ? ab.dot(ac) / l : 0, across = l > 0 ? ab.cross(ac).norm() / l : 0;
    flat.corners[t] = { Eigen::Vector2d(0, 0), Eigen::Vector2d(l, 0), Eigen::Vector2d(along, across) };
    for(int k = 0; k < 3; ++k)
    {
      const Eigen::Vector2d u = flat.corners[t][k] - flat.corners[t][(k + 2) % 3];
      const Eigen::Vector2d w = flat.corners[t][(k + 1) % 3] - flat.corners[t][(k + 2) % 3];
      const double cross = std::abs(u.x() * w.y() - u.y() * w.x());
      const double cotangent = cross > 0 ? u.dot(w) / cross : 100.;
      flat.weight[t][k] = 0.5 * (std::min)(100., (std::max)(0.01, cotangent));
    }
  }
  return flat;
}

// The Laplacian of the n local vertices without vertex 0 (pinned): unknowns 1 .. n-1.
template <typename Triangles>
Eigen::SparseMatrix<double> pinned_laplacian(int n, const Triangles& triangles, const Flat_triangles& flat)
{
  std::vector<Eigen::Triplet<double> > entries;
  entries.reserve(triangles.size() * 12);
  for(std::size_t t = 0; t < triangles.size(); ++t)
    for(int k = 0; k < 3; ++k)
    {
      const int i = int(triangles[t][k]), j = int(triangles[t][(k + 1) % 3]);
      const double w = flat.weight[t][k];
      if(i > 0)
        entries.emplace_back(i - 1, i - 1, w);
      if(j > 0)
        entries.emplace_back(j - 1, j - 1, w);
      if(i > 0 && j > 0)
      {
        entries.emplace_back(i - 1, j - 1, -w);
        entries.emplace_back(j - 1, i - 1, -w);
      }
    }
  Eigen::SparseMatrix<double> laplacian(n - 1, n - 1);
  laplacian.setFromTriplets(entries.begin(), entries.end());
  return laplacian;
}

// Local step: the rotation that best maps each flat triangle onto its current layout.
template <typename Triangles>
void best_rotations(const Triangles& triangles, const Flat_triangles& flat, const std::vector<Eigen::Vector2d>& current,
                    std::vector<Eigen::Matrix2d>& rotation)
{
  for(std::size_t t = 0; t < triangles.size(); ++t)
  {
    Eigen::Matrix2d s = Eigen::Matrix2d::Zero();
    for(int k = 0; k < 3; ++k)
    {
      const Eigen::Vector2d e_uv = current[triangles[t][(k + 1) % 3]] - current[triangles[t][k]];
      const Eigen::Vector2d e_flat = flat.corners[t][(k + 1) % 3] - flat.corners[t][k];
      s += flat.weight[t][k] * e_uv * e_flat.transpose();
    }
    // argmax over rotations R of trace(R^T s): the angle atan2(s10 - s01, s00 + s11).
    const double angle = std::atan2(s(1, 0) - s(0, 1), s(0, 0) + s(1, 1));
    const double co = std::cos(angle), si = std::sin(angle);
    rotation[t] << co, -si, si, co;
  }
}

// Global step, right-hand side: the layout whose edges best fit the rotated triangles' edges, with
// vertex 0 held at `pinned`.
template <typename Triangles>
void rotated_edge_divergence(const Triangles& triangles, const Flat_triangles& flat,
                             const std::vector<Eigen::Matrix2d>& rotation, const Eigen::Vector2d& pinned,
                             Eigen::VectorXd& rhs_u, Eigen::VectorXd& rhs_v)
{
  rhs_u.setZero();
  rhs_v.setZero();
  for(std::size_t t = 0; t < triangles.size(); ++t)
    for(int k = 0; k < 3; ++k)
    {
      const int i = int(triangles[t][k]), j = int(triangles[t][(k + 1) % 3]);
      const double w = flat.weight[t][k];
      const Eigen::Vector2d target = w * (rotation[t] * (flat.corners[t][(k + 1) % 3] - flat.corners[t][k])); // u_j - u_i
      if(j > 0)
      {
        rhs_u[j - 1] += target.x();
        rhs_v[j - 1] += target.y();
        if(i == 0)
        {
          rhs_u[j - 1] += w * pinned.x();
          rhs_v[j - 1] += w * pinned.y();
        }
      }
      if(i > 0)
      {
        rhs_u[i - 1] -= target.x();
        rhs_v[i - 1] -= target.y();
        if(j == 0)
        {
          rhs_u[i - 1] += w * pinned.x();
          rhs_v[i - 1] += w * pinned.y();
        }
      }
    }
}

// `points` are the 3D positions of the local vertices, `triangles` their faces (local indices),
// `uv` the starting layout, refined in place. Vertex 0 stays where it is. Every 10 iterations,
// stops if good_enough(layout). Returns false if the factorisation fails or the result is not
// finite (then `uv` is unchanged).
template <typename Triangles, typename GoodEnough>
bool refine_rigidly(const std::vector<Eigen::Vector3d>& points, const Triangles& triangles,
                    std::vector<Eigen::Vector2d>& uv, int iterations, const GoodEnough& good_enough)
{
  const int n = int(points.size());
  if(n < 3 || triangles.size() == 0)
    return true;
  const Flat_triangles flat = flatten_triangles(points, triangles);
  const Eigen::SparseMatrix<double> laplacian = pinned_laplacian(n, triangles, flat);
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double> > solver(laplacian);
  if(solver.info() != Eigen::Success)
    return false;

  std::vector<Eigen::Vector2d> current = uv;
  std::vector<Eigen::Matrix2d> rotation(triangles.size());
  Eigen::VectorXd rhs_u(n - 1), rhs_v(n - 1);
  for(int iteration = 0; iteration < iterations; ++iteration)
  {
    best_rotations(triangles, flat, current, rotation);
    rotated_edge_divergence(triangles, flat, rotation, current[0], rhs_u, rhs_v);
    const Eigen::VectorXd u = solver.solve(rhs_u), v = solver.solve(rhs_v);
    if(!u.allFinite() || !v.allFinite())
      return false;
    for(int i = 1; i < n; ++i)
      current[i] = Eigen::Vector2d(u[i - 1], v[i - 1]);
    if((iteration + 1) % 10 == 0 && good_enough(current))
      break;
  }
  uv.swap(current);
  return true;
}

} // namespace Developable_patches
} // namespace internal
} // namespace Polygon_mesh_processing
} // namespace CGAL

#endif // CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_PATCHES_RIGID_LAYOUT_REFINEMENT_H
