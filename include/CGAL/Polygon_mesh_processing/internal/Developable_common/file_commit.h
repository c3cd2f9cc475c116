// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Writes a whole file at once, or not at all: the contents go to FILENAME.part beside the target,
// which is then renamed over FILENAME. A reader never sees half a file, a failure leaves no file
// behind, and an existing FILENAME is replaced on every platform (std::filesystem::rename replaces
// an existing file, where std::rename does not on Windows).

#ifndef CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_COMMON_FILE_COMMIT_H
#define CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_COMMON_FILE_COMMIT_H

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <system_error>

namespace CGAL {
namespace Polygon_mesh_processing {
namespace internal {
namespace Developable_common {

// Writes `contents` to `filename` as described above. Returns false and sets `error` to a
// sentence naming the file and the reason when it cannot.
inline bool commit_file(const std::string& filename, const std::string& contents, std::string& error)
{
  namespace fs = std::filesystem;
  const std::string part = filename + ".part";
  auto fail = [&](const std::string& reason) {
    error = "cannot write '" + filename + "': " + reason;
    return false;
  };
  auto reason_of = [](int code) { return code == 0 ? std::string() : " (" + std::string(std::strerror(code)) + ")"; };

  // Removes the temporary file unless the rename has consumed it, also when an exception passes.
  struct Remove_unless_renamed
  {
    const std::string& path;
    bool created = false, renamed = false;
    ~Remove_unless_renamed()
    {
      std::error_code ignored;
      if(created && !renamed)
        fs::remove(path, ignored);
    }
  } guard{ part };

  errno = 0; // so that a stale errno is not reported as the reason
  {
    std::ofstream out(part, std::ios::out | std::ios::binary | std::ios::trunc);
    if(!out)
      return fail("cannot create the temporary file '" + part + "'" + reason_of(errno));
    guard.created = true;
    out.write(contents.data(), static_cast<std::streamsize>(contents.size()));
    out.close();
    if(!out)
      return fail("writing the temporary file '" + part + "' failed" + reason_of(errno));
  }
  std::error_code renaming;
  fs::rename(part, filename, renaming);
  if(renaming)
    return fail("cannot rename '" + part + "' to it (" + renaming.message() + ")");
  guard.renamed = true;
  return true;
}

} // namespace Developable_common
} // namespace internal
} // namespace Polygon_mesh_processing
} // namespace CGAL

#endif // CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_COMMON_FILE_COMMIT_H
