// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Per-face normals and barycentres of an iterate: what both the local step (the search
// and the fit) and the global step (the rotations) read.

#ifndef CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_APPROXIMATION_FACE_GEOMETRY_H
#define CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_APPROXIMATION_FACE_GEOMETRY_H

#include <CGAL/Polygon_mesh_processing/internal/Developable_approximation/indexed_mesh.h>
#include <CGAL/Polygon_mesh_processing/internal/Developable_approximation/parallel_loop.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <algorithm>
#include <vector>

namespace CGAL {
namespace Polygon_mesh_processing {
namespace internal {
namespace Developable_approximation {

// Per-face geometry of the current iterate, recomputed once per iteration. Normal and barycentre
// of a face sit side by side: the search reads both for every candidate face.
struct Face_geometry
{
  struct Sample
  {
    Eigen::Vector3d normal;     // unit, or zero for a degenerate face (see compute())
    Eigen::Vector3d barycenter;
  };
  std::vector<Sample> samples;

  const Eigen::Vector3d& normal(std::size_t f) const { return samples[f].normal; }

  template <typename ConcurrencyTag>
  void compute(const std::vector<Eigen::Vector3d>& points, const std::vector<Triangle>& faces)
  {
    samples.resize(faces.size());
    parallel_loop<ConcurrencyTag>(faces.size(), 4096, [&](std::size_t begin, std::size_t end) {
      for(std::size_t f = begin; f < end; ++f)
      {
        const Eigen::Vector3d& a = points[faces[f][0]];
        const Eigen::Vector3d& b = points[faces[f][1]];
        const Eigen::Vector3d& c = points[faces[f][2]];
        const Eigen::Vector3d cross = (b - a).cross(c - a);
        const double norm = cross.norm();
        // A face whose area is at rounding level of its edges' (collinear or repeated corners)
        // has no meaningful normal: the cross product's direction is noise. It gets none.
        const double longest = (std::max)({ (b - a).squaredNorm(), (c - b).squaredNorm(), (a - c).squaredNorm() });
        samples[f].normal = norm > 1e-12 * longest ? Eigen::Vector3d(cross / norm) : Eigen::Vector3d::Zero();
        samples[f].barycenter = (a + b + c) / 3.;
      }
    });
  }
};

} // namespace Developable_approximation
} // namespace internal
} // namespace Polygon_mesh_processing
} // namespace CGAL

#endif // CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_APPROXIMATION_FACE_GEOMETRY_H
