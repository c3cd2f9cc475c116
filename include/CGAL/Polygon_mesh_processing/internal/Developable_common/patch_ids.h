// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The patches a user's face patch map describes (the one segment_developable_patches() fills),
// read once for the functions that take one (the pieces, the cut pattern, the assembly map, the
// picture of a result): the id of every face,
// checked to lie in [0, number of faces), and the faces of each patch.

#ifndef CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_COMMON_PATCH_IDS_H
#define CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_COMMON_PATCH_IDS_H

#include <CGAL/Polygon_mesh_processing/internal/Developable_common/indexed_triangle_mesh.h>

#include <algorithm>
#include <cstddef>
#include <string>
#include <vector>

namespace CGAL {
namespace Polygon_mesh_processing {
namespace internal {
namespace Developable_common {

struct Patches_of_faces
{
  std::vector<Index> patch_of;             // per face, in face-index order
  std::vector<std::vector<Index> > faces;  // per patch id, in increasing order
};

// Reads the id of each face of `faces_in_order` from `face_patch_map`. Returns false, with
// `error` naming the first face whose id is out of range, if an id is not in [0, number of faces).
template <typename FaceDescriptors, typename FacePatchMap>
bool read_patch_ids(const FaceDescriptors& faces_in_order, const FacePatchMap& face_patch_map,
                    Patches_of_faces& patches, std::string& error)
{
  const std::size_t nf = faces_in_order.size();
  patches.patch_of.resize(nf);
  std::size_t number_of_patches = 0;
  for(std::size_t f = 0; f < nf; ++f)
  {
    const long long id = static_cast<long long>(get(face_patch_map, faces_in_order[f]));
    if(id < 0 || std::size_t(id) >= nf)
    {
      error = "the face at index " + std::to_string(f) + " has patch id " + std::to_string(id) +
              ", which is not in [0, " + std::to_string(nf) + ") (the number of faces)";
      return false;
    }
    patches.patch_of[f] = Index(id);
    number_of_patches = (std::max)(number_of_patches, std::size_t(id) + 1);
  }
  patches.faces.assign(number_of_patches, std::vector<Index>());
  for(std::size_t f = 0; f < nf; ++f)
    patches.faces[patches.patch_of[f]].push_back(Index(f));
  return true;
}

} // namespace Developable_common
} // namespace internal
} // namespace Polygon_mesh_processing
} // namespace CGAL

#endif // CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_COMMON_PATCH_IDS_H
