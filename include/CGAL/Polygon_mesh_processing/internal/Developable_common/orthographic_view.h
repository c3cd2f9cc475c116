// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// An orthographic view of a mesh, as the pictures of the package draw it (the assembly map's
// views, the picture of a result): a viewing direction and the page's right and up, and a view
// placed on a page, which maps a mesh point to page coordinates (u, v, w): u to the right and v
// down, in millimetres from the page's top-left corner (as SVG's), and w the depth along the
// viewing direction, in millimetres too (larger is farther from the viewer).

#ifndef CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_COMMON_ORTHOGRAPHIC_VIEW_H
#define CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_COMMON_ORTHOGRAPHIC_VIEW_H

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <string>

namespace CGAL {
namespace Polygon_mesh_processing {
namespace internal {
namespace Developable_common {

struct Orthographic_view
{
  std::string name;
  Eigen::Vector3d direction; // from the viewer into the scene
  Eigen::Vector3d right, up; // the page's right and up, in the mesh's frame
  bool oblique = false;
};

// A view looking along `direction`, `up_hint` up on the page (projected), right-handed.
inline Orthographic_view make_view(const std::string& name, const Eigen::Vector3d& direction, const Eigen::Vector3d& up_hint,
                          bool oblique)
{
  Orthographic_view view;
  view.name = name;
  view.direction = direction.normalized();
  view.right = view.direction.cross(up_hint).normalized();
  view.up = view.right.cross(view.direction);
  view.oblique = oblique;
  return view;
}

// A view placed on the page: its drawing area (left, top, width, height in mm), the scale from
// mesh units to mm, and the mesh point drawn at the centre of the area.
struct View_frame
{
  Orthographic_view view;
  double left = 0, top = 0, width = 0, height = 0;
  double scale = 1;
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();

  Eigen::Vector3d to_page(const Eigen::Vector3d& p) const
  {
    const Eigen::Vector3d d = p - centre;
    return Eigen::Vector3d(left + 0.5 * width + scale * view.right.dot(d), top + 0.5 * height - scale * view.up.dot(d),
                           scale * view.direction.dot(d));
  }
};

} // namespace Developable_common
} // namespace internal
} // namespace Polygon_mesh_processing
} // namespace CGAL

#endif // CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_COMMON_ORTHOGRAPHIC_VIEW_H
