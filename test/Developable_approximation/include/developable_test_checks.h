// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The check macros of the tests: every check prints one line with what it compared, and a test
// returns developable_test::exit_code() (assert() is compiled out in Release). Light on purpose:
// a test of one internal piece includes this alone.

#ifndef DEVELOPABLE_TEST_CHECKS_H
#define DEVELOPABLE_TEST_CHECKS_H

#include <cstdlib>
#include <iostream>
#include <sstream>
#include <string>

namespace developable_test {

// ------------------------------------------------------------------------------------------------
// Checks. Every check prints one line; a test returns developable_test::exit_code().

inline int& failure_count()
{
  static int failures = 0;
  return failures;
}

inline bool report(bool ok, const char* file, int line, const std::string& what)
{
  if(ok)
    std::cout << "  ok      " << what << "\n";
  else
  {
    ++failure_count();
    std::cout << "  FAILED  " << what << "  (" << file << ":" << line << ")\n";
  }
  std::cout.flush();
  return ok;
}

inline int exit_code()
{
  if(failure_count() == 0)
  {
    std::cout << "All checks passed.\n";
    return EXIT_SUCCESS;
  }
  std::cout << failure_count() << " check(s) FAILED.\n";
  return EXIT_FAILURE;
}

inline void section(const std::string& name) { std::cout << "[" << name << "]\n"; }

} // namespace developable_test

#define DA_CHECK(condition) \
  developable_test::report(bool(condition), __FILE__, __LINE__, #condition)

// DA_CHECK_MSG(cond, a << b << ...): the streamed message (typically the measured values) is
// printed with the condition.
#define DA_CHECK_MSG(condition, message)                                                         \
  do {                                                                                           \
    std::ostringstream da_message_;                                                              \
    da_message_.precision(6);                                                                    \
    da_message_ << message;                                                                      \
    developable_test::report(bool(condition), __FILE__, __LINE__,                                \
                             std::string(#condition) + "  [" + da_message_.str() + "]");         \
  } while(false)

// A binary comparison that prints both sides.
#define DA_CHECK_CMP(a, op, b)                                                                   \
  do {                                                                                           \
    const auto da_a_ = (a);                                                                      \
    const auto da_b_ = (b);                                                                      \
    std::ostringstream da_message_;                                                              \
    da_message_.precision(6);                                                                    \
    da_message_ << #a " " #op " " #b "  [" << da_a_ << " " #op " " << da_b_ << "]";              \
    developable_test::report(bool(da_a_ op da_b_), __FILE__, __LINE__, da_message_.str());       \
  } while(false)

#define DA_CHECK_LT(a, b) DA_CHECK_CMP(a, <, b)
#define DA_CHECK_LE(a, b) DA_CHECK_CMP(a, <=, b)
#define DA_CHECK_GT(a, b) DA_CHECK_CMP(a, >, b)
#define DA_CHECK_GE(a, b) DA_CHECK_CMP(a, >=, b)
#define DA_CHECK_EQ(a, b) DA_CHECK_CMP(a, ==, b)

#endif // DEVELOPABLE_TEST_CHECKS_H
