// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// What the package's cairo writers (the cut pattern's PDF, the PNG picture of a result) share: a
// surface and its context that are destroyed on every path out, and the callback that collects
// the bytes cairo writes, so that the file is committed at once (file_commit.h) or not at all.
// Included only where cairo is (CGAL_DEVELOPABLE_APPROXIMATION_WITH_CAIRO).

#ifndef CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_COMMON_CAIRO_DOCUMENT_H
#define CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_COMMON_CAIRO_DOCUMENT_H

#include <cairo.h>

#include <string>

namespace CGAL {
namespace Polygon_mesh_processing {
namespace internal {
namespace Developable_common {

// Collects the bytes cairo writes. Called from C: an exception must not pass.
inline cairo_status_t append_bytes(void* closure, const unsigned char* data, unsigned int length)
{
  try
  {
    static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
    return CAIRO_STATUS_SUCCESS;
  }
  catch(...)
  {
    return CAIRO_STATUS_WRITE_ERROR;
  }
}

// The surface and its context, destroyed on every path out.
struct Cairo_document
{
  cairo_surface_t* surface = nullptr;
  cairo_t* cr = nullptr;
  Cairo_document() = default;
  Cairo_document(const Cairo_document&) = delete;
  Cairo_document& operator=(const Cairo_document&) = delete;
  ~Cairo_document()
  {
    if(cr != nullptr)
      cairo_destroy(cr);
    if(surface != nullptr)
      cairo_surface_destroy(surface);
  }
};

} // namespace Developable_common
} // namespace internal
} // namespace Polygon_mesh_processing
} // namespace CGAL

#endif // CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_COMMON_CAIRO_DOCUMENT_H
