// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file NNSTestCheck.h
 * @brief The failure count of the VTK-style C++ tests (one test per process): Check prints
 * what failed and counts it, Result prints the count and gives the exit status.
 */
#ifndef NNSTestCheck_h
#define NNSTestCheck_h

#include <cstdio>
#include <cstdlib>
#include <string>

namespace nnstest
{
inline int& Failures()
{
  static int failures = 0;
  return failures;
}

inline void Check(bool condition, const std::string& what)
{
  if (!condition)
  {
    std::printf("FAILED: %s\n", what.c_str());
    ++Failures();
  }
}

inline int Result()
{
  std::printf("%d failure(s)\n", Failures());
  return Failures() == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
}

#endif
