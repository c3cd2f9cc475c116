// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Folds: the edges inside a piece whose two faces meet at more than the fold angle. A piece is
// made by folding the flat sheet there (paper, sheet metal), so a fold is not a seam; the pattern
// draws it, mountain or valley. The named parameters `allow_folds` and `fold_angle` decide whether
// such creases may stay inside a piece and from which angle a crease is one.

#ifndef CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_PATCHES_FOLD_LINES_H
#define CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_PATCHES_FOLD_LINES_H

#include <CGAL/Polygon_mesh_processing/internal/Developable_common/named_parameter_tags.h>
#include <CGAL/Polygon_mesh_processing/Developable_patches_result.h>
#include <CGAL/Polygon_mesh_processing/internal/Developable_patches/fold_settings.h>
#include <CGAL/Polygon_mesh_processing/internal/Developable_patches/patch_input.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/property_map.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <type_traits>
#include <vector>

namespace CGAL {
namespace Polygon_mesh_processing {
namespace internal {
namespace Developable_patches {

// The angle (degrees) above which an edge must be a seam: a sharp edge (`sharp_angle`, 0 for none)
// and, where folds are not allowed, a crease above the fold angle. 0: no such edge.
inline double crease_seam_angle(double sharp_angle, const Fold_settings& folds)
{
  double angle = sharp_angle > 0 ? sharp_angle : std::numeric_limits<double>::infinity();
  if(!folds.allowed)
    angle = (std::min)(angle, folds.angle);
  return std::isfinite(angle) ? angle : 0.;
}

// The angle between the normals of the faces of side k of face f, in degrees, positive for a
// mountain fold (the edge is convex seen from the side the normals point to), negative for a
// valley; 0 at a border or next to a degenerate face.
inline double signed_dihedral_angle(const Patch_input& input, Index f, int k)
{
  const Index g = input.across[f][k];
  if(g == no_index)
    return 0;
  const auto& t = input.faces[f];
  const auto& s = input.faces[g];
  const Eigen::Vector3d& u = input.points[t[k]];
  const Eigen::Vector3d& v = input.points[t[(k + 1) % 3]];
  Index far = s[0];
  for(Index w : s)
    if(w != t[k] && w != t[(k + 1) % 3])
      far = w;
  const Eigen::Vector3d nf = (v - u).cross(input.points[t[(k + 2) % 3]] - u);
  const Eigen::Vector3d ng = (input.points[s[1]] - input.points[s[0]]).cross(input.points[s[2]] - input.points[s[0]]);
  if(!(nf.norm() > 0) || !(ng.norm() > 0))
    return 0;
  const double angle = std::atan2(nf.cross(ng).norm(), nf.dot(ng)) * 180. / CGAL_PI;
  return nf.dot(input.points[far] - u) < 0 ? angle : -angle;
}

// Per edge, the signed angle of the folds (edges inside a patch, not user seams, whose faces meet
// at more than `fold_angle` degrees), 0 for every other edge.
inline std::vector<double> fold_angles(const Patch_input& input, const std::vector<Index>& patch_of, double fold_angle)
{
  std::vector<double> angles(input.number_of_edges, 0.);
  for(Index f = 0; f < input.number_of_faces(); ++f)
    for(int k = 0; k < 3; ++k)
    {
      const Index g = input.across[f][k];
      if(g == no_index || g < f || patch_of[g] != patch_of[f] || input.side_is_cut(f, k))
        continue;
      const double angle = signed_dihedral_angle(input, f, k);
      if(std::abs(angle) > fold_angle)
        angles[input.edge_of[f][k]] = angle;
    }
  return angles;
}

// Whether no edge between two of `faces` (one patch) is a crease above `limit` degrees (0: none).
inline bool creases_within(const Patch_input& input, const std::vector<Index>& patch_of, const std::vector<Index>& faces,
                           double limit)
{
  if(!(limit > 0))
    return true;
  for(Index f : faces)
    for(int k = 0; k < 3; ++k)
    {
      const Index g = input.across[f][k];
      if(g != no_index && patch_of[g] == patch_of[f] && !input.side_is_cut(f, k) &&
         std::abs(signed_dihedral_angle(input, f, k)) > limit)
        return false;
    }
  return true;
}

// The totals of the folds into `result` and its per-patch reports (their `number_of_fold_edges`).
inline void summarize_folds(const Patch_input& input, const std::vector<Index>& patch_of,
                            const std::vector<double>& angles, Developable_patches_result& result)
{
  result.number_of_fold_edges = result.number_of_mountain_fold_edges = 0;
  result.fold_length = result.max_fold_angle = 0;
  for(Developable_patch_report& r : result.patches)
    r.number_of_fold_edges = 0;
  for(Index f = 0; f < input.number_of_faces(); ++f)
    for(int k = 0; k < 3; ++k)
    {
      const Index e = input.edge_of[f][k];
      const Index g = input.across[f][k];
      if(angles[e] == 0 || g < f)
        continue;
      ++result.number_of_fold_edges;
      result.number_of_mountain_fold_edges += angles[e] > 0;
      result.fold_length += input.edge_length[e];
      result.max_fold_angle = (std::max)(result.max_fold_angle, std::abs(angles[e]));
      if(patch_of[f] < result.patches.size())
        ++result.patches[patch_of[f]].number_of_fold_edges;
    }
}

// Writes the signed fold angle of every edge into the named parameter `edge_fold_angle_map`, if
// given.
template <typename NamedParameters, typename Descriptors>
void write_fold_angles(const NamedParameters& np, const Descriptors& descriptors, const std::vector<double>& angles)
{
  typedef typename std::decay<decltype(descriptors.edges[0])>::type Edge;
  typedef typename CGAL::internal_np::Lookup_named_param_def<Developable_common::internal_np::edge_fold_angle_map_t,
                                                             NamedParameters, Constant_property_map<Edge, double> >::type
    Fold_angle_map;
  Fold_angle_map map = parameters::choose_parameter<Fold_angle_map>(
    parameters::get_parameter(np, Developable_common::internal_np::edge_fold_angle_map));
  for(std::size_t e = 0; e < descriptors.edges.size(); ++e)
    put(map, descriptors.edges[e], angles[e]);
}

} // namespace Developable_patches
} // namespace internal
} // namespace Polygon_mesh_processing
} // namespace CGAL

#endif // CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_PATCHES_FOLD_LINES_H
