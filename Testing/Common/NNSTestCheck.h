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
#include <functional>
#include <string>
#include <vector>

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

/// What must be done before the test returns (a shared render window released while the
/// OpenGL library is still whole: OSMesa's state is gone by the time static objects are
/// destroyed at exit), done by Result().
inline std::vector<std::function<void()>>& AtEnd()
{
  static std::vector<std::function<void()>> actions;
  return actions;
}

inline int Result()
{
  for (auto& action : AtEnd())
  {
    action();
  }
  AtEnd().clear();
  std::printf("%d failure(s)\n", Failures());
  return Failures() == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
}

#endif
