#pragma once
// Shared by the closures and bed-expansion tests: print what was measured, count what
// failed; main() returns the count so that ctest fails on any unmet tolerance.
#include <cmath>
#include <cstdio>
#include <string>

namespace eunoe_test
{
inline int failures = 0;

/// |got - want| <= rel |want|; prints both and the relative deviation.
inline bool check_relative(const std::string &what, const double got, const double want,
                           const double rel)
{
  const double dev = std::abs(got - want) / std::abs(want);
  const bool ok = dev <= rel;
  std::printf("%-4s %-58s got %.10g  expected %.10g  rel.dev %.2e (tol %.1e)\n",
              ok ? "ok" : "FAIL", what.c_str(), got, want, dev, rel);
  failures += ok ? 0 : 1;
  return ok;
}

/// A condition, with the numbers that decide it already in @p what.
inline bool check_true(const std::string &what, const bool ok)
{
  std::printf("%-4s %s\n", ok ? "ok" : "FAIL", what.c_str());
  failures += ok ? 0 : 1;
  return ok;
}
} // namespace eunoe_test
