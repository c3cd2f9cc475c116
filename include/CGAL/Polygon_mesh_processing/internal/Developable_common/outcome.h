// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// How the package's functions report a refusal: every public result has a `status` (an enum
// whose value SUCCESS means the work was done) and a `message`, a sentence for the user.

#ifndef CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_COMMON_OUTCOME_H
#define CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_COMMON_OUTCOME_H

#include <string>

namespace CGAL {
namespace Polygon_mesh_processing {
namespace internal {
namespace Developable_common {

// Sets the status and message of `result`; returns false, so that a check reads
// `return refuse(result, Status::X, "why");`.
template <typename Result>
bool refuse(Result& result, decltype(Result::status) status, const std::string& message)
{
  result.status = status;
  result.message = message;
  return false;
}

} // namespace Developable_common
} // namespace internal
} // namespace Polygon_mesh_processing
} // namespace CGAL

#endif // CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_COMMON_OUTCOME_H
