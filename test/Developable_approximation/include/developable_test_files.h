// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// What the tests that write files ask of them: whether a file is there (a refused call must leave
// none), and its bytes (to compare two writes, or to look for a "nan").

#ifndef DEVELOPABLE_TEST_FILES_H
#define DEVELOPABLE_TEST_FILES_H

#include <fstream>
#include <iterator>
#include <string>

namespace developable_test {

inline bool file_exists(const std::string& name) { return std::ifstream(name).good(); }

// The bytes of the file `name`, or "" if it cannot be read.
inline std::string file_contents(const std::string& name)
{
  std::ifstream in(name, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

} // namespace developable_test

#endif // DEVELOPABLE_TEST_FILES_H
