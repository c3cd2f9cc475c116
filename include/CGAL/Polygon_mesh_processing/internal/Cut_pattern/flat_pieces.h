// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Reads the flat pieces back from the mesh, through the pieces' own types: the patches of the
// user's face patch map (Developable_common/patch_ids.h), the outline of each
// (Developable_patches/patch_outline.h, as unfold_developable_patches() traces it), and along the
// outline the user's flat position of each corner (the halfedge map filled by
// unfold_developable_patches()), with, for each side, the mesh edge it comes from and the patch
// on the other side. That edge is what pairs the two sides of a seam, so that both get the same
// mark. The pieces' numbers, in an order to assemble them (assembly_order.h). And the folds inside each piece, found as the pieces functions find them
// (Developable_patches/fold_lines.h), with the flat positions of their ends.

#ifndef CGAL_POLYGON_MESH_PROCESSING_INTERNAL_CUT_PATTERN_FLAT_PIECES_H
#define CGAL_POLYGON_MESH_PROCESSING_INTERNAL_CUT_PATTERN_FLAT_PIECES_H

#include <CGAL/Polygon_mesh_processing/Cut_pattern_result.h>
#include <CGAL/Polygon_mesh_processing/internal/Cut_pattern/assembly_order.h>
#include <CGAL/Polygon_mesh_processing/internal/Cut_pattern/cut_pattern_data.h>
#include <CGAL/Polygon_mesh_processing/internal/Developable_common/outcome.h>
#include <CGAL/Polygon_mesh_processing/internal/Developable_patches/fold_lines.h>
#include <CGAL/Polygon_mesh_processing/internal/Developable_common/patch_ids.h>
#include <CGAL/Polygon_mesh_processing/internal/Developable_patches/patch_input.h>
#include <CGAL/Polygon_mesh_processing/internal/Developable_patches/patch_outline.h>

#include <boost/graph/graph_traits.hpp>

#include <cmath>
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

namespace CGAL {
namespace Polygon_mesh_processing {
namespace internal {
namespace Cut_pattern {

constexpr std::size_t no_patch = (std::numeric_limits<std::size_t>::max)();

// A fold edge inside a piece: its flat ends (in the piece's frame) and its mesh vertices, and its
// signed angle in degrees (positive: mountain).
struct Flat_fold
{
  Point_2d a, b;
  std::size_t vertex_a = 0, vertex_b = 0;
  double angle = 0;
};

struct Flat_piece
{
  std::size_t patch = 0;
  std::size_t number = 0;                 // its number on the pattern, from 1 (assembly_order.h)
  Polyline_2d outline;                    // closed, counterclockwise
  std::vector<std::size_t> side_edge;     // per outline side i (from vertex i to i+1): the mesh edge
  std::vector<std::size_t> side_neighbor; // per side: the patch across it, or no_patch on the mesh border
  std::vector<Flat_fold> folds;
  double area_3d = 0;
};

// Fills one Flat_piece per patch id that has faces, in patch order, from a valid triangle mesh.
// `scale` converts mesh units to pattern units; the edges inside a piece whose faces' normals differ
// by more than `fold_angle` degrees are its folds (none if `fold_angle` is 0). Returns false, with the status and message of
// `result` set, if a patch id is out of range (INVALID_PARAMETER), or a patch is not a
// topological disk or has a flat position that is not finite (INVALID_PIECE).
template <typename TriangleMesh, typename FacePatchMap, typename HalfedgeUVMap, typename SeamMap,
          typename VertexPointMap, typename GeomTraits>
bool extract_flat_pieces(const TriangleMesh& tmesh, const FacePatchMap& face_patch_map, const HalfedgeUVMap& uv,
                         const SeamMap& seams, const VertexPointMap& vpm, const GeomTraits& gt, double scale,
                         double fold_angle, std::vector<Flat_piece>& pieces, Cut_pattern_result& result)
{
  namespace patches_impl = Developable_patches;
  using Developable_common::refuse;

  std::vector<typename boost::graph_traits<TriangleMesh>::face_descriptor> faces_in_order;
  for(auto f : faces(tmesh))
    faces_in_order.push_back(f);
  patches_impl::Patch_input input;
  Developable_common::Mesh_descriptors<TriangleMesh> descriptors;
  patches_impl::make_patch_input(tmesh, vpm, gt, faces_in_order, seams, input, descriptors);
  Developable_common::Patches_of_faces patches;
  std::string error;
  if(!Developable_common::read_patch_ids(descriptors.faces, face_patch_map, patches, error))
    return refuse(result, Cut_pattern_status::INVALID_PARAMETER, error);

  const std::vector<double> fold_angles =
    fold_angle > 0 ? patches_impl::fold_angles(input, patches.patch_of, fold_angle) : std::vector<double>();
  const auto flat_point = [&](std::size_t f, int k) {
    const auto q = get(uv, descriptors.corner_halfedges[f][k]);
    const Point_2d point = { { scale * CGAL::to_double(q.x()), scale * CGAL::to_double(q.y()) } };
    return point;
  };

  const std::vector<std::size_t> numbers = assembly_numbers(input, patches.patch_of, patches.faces.size());
  pieces.clear();
  patches_impl::Local_patch local;
  patches_impl::Patch_outline outline;
  for(std::size_t p = 0; p < patches.faces.size(); ++p)
  {
    if(patches.faces[p].empty())
      continue;
    patches_impl::number_locally(input, patches.faces[p], local);
    patches_impl::trace_outline(input, local, outline);
    if(!outline.is_disk)
      return refuse(result, Cut_pattern_status::INVALID_PIECE,
                    "patch " + std::to_string(p) +
                      " is not a topological disk, so it has no outline to cut (unfold_developable_patches() "
                      "reports is_disk; a closed surface must be cut by seams)");
    Flat_piece piece;
    piece.patch = p;
    piece.number = numbers[p];
    piece.area_3d = scale * scale * outline.area;
    for(const patches_impl::Outline_side& side : outline.sides)
    {
      const auto f = local.faces[side.face];
      const Point_2d point = flat_point(f, side.side);
      if(!std::isfinite(point[0]) || !std::isfinite(point[1]))
        return refuse(result, Cut_pattern_status::INVALID_PIECE,
                      "patch " + std::to_string(p) + " has a flat position that is not finite");
      piece.outline.push_back(point);
      piece.side_edge.push_back(input.edge_of[f][side.side]);
      const auto across = input.across[f][side.side];
      piece.side_neighbor.push_back(across == Developable_common::no_index ? no_patch
                                                                           : std::size_t(patches.patch_of[across]));
    }
    // Each fold edge once, from the face that sees it first (fold_angles() is 0 off the folds).
    for(const auto f : patches.faces[p])
      for(int k = 0; k < 3 && !fold_angles.empty(); ++k)
      {
        const auto g = input.across[f][k];
        if(fold_angles[input.edge_of[f][k]] == 0 || g == Developable_common::no_index || g < f)
          continue;
        Flat_fold fold;
        fold.a = flat_point(f, k);
        fold.b = flat_point(f, (k + 1) % 3);
        fold.vertex_a = input.faces[f][k];
        fold.vertex_b = input.faces[f][(k + 1) % 3];
        fold.angle = fold_angles[input.edge_of[f][k]];
        if(!std::isfinite(fold.a[0]) || !std::isfinite(fold.a[1]) || !std::isfinite(fold.b[0]) || !std::isfinite(fold.b[1]))
          return refuse(result, Cut_pattern_status::INVALID_PIECE,
                        "patch " + std::to_string(p) + " has a flat position that is not finite");
        piece.folds.push_back(fold);
      }
    pieces.push_back(std::move(piece));
  }
  return true;
}

} // namespace Cut_pattern
} // namespace internal
} // namespace Polygon_mesh_processing
} // namespace CGAL

#endif // CGAL_POLYGON_MESH_PROCESSING_INTERNAL_CUT_PATTERN_FLAT_PIECES_H
