#pragma once
// Helpers of the DEM tests: a case from a parameter text, a check that prints and fails.

#include <eunoe/core/parameter_file.h>
#include <eunoe/dem/dem_solver.h>

#include <deal.II/base/mpi.h>

#include <cmath>
#include <cstdlib>
#include <iostream>
#include <string>

namespace eunoe::dem::testing
{
inline int failures = 0;

/// Prints "name: measured vs expected (tolerance)" and records a failure if outside.
inline void check_close(const std::string &what, double measured, double expected,
                        double rel_tol)
{
  const double rel = std::abs(measured - expected) / std::max(std::abs(expected), 1e-300);
  const bool ok = rel <= rel_tol;
  std::cout << (ok ? "ok   " : "FAIL ") << what << ": " << measured << " vs " << expected
            << " (relative difference " << rel << ", tolerance " << rel_tol << ")"
            << std::endl;
  if (!ok)
    ++failures;
}

inline void check(const std::string &what, bool ok)
{
  std::cout << (ok ? "ok   " : "FAIL ") << what << std::endl;
  if (!ok)
    ++failures;
}

inline int report()
{
  std::cout << (failures == 0 ? "all checks passed" : std::to_string(failures) + " FAILED")
            << std::endl;
  return failures == 0 ? 0 : 1;
}

/// Parameters of a case given as parameter-file text (Lethe syntax).
inline DEMParameters parameters_from(const std::string &text, const std::string &name)
{
  dealii::ParameterHandler prm;
  DEMParameters::declare_parameters(prm);
  core::parse_parameter_string(prm, text, name);
  DEMParameters p;
  p.parse_parameters(prm, name);
  return p;
}

/// A material block for one particle type (Y, nu, e, mu, mu_r) and the same for walls.
inline std::string material_block(double diameter, double density, double Y, double e,
                                  double mu, double mur, unsigned long number,
                                  double gx = 0, double gy = 0, double gz = 0)
{
  auto s = [](double v)
  {
    char b[64];
    std::snprintf(b, sizeof(b), "%.17g", v);
    return std::string(b);
  };
  return "subsection lagrangian physical properties\n"
         "  set gx = " +
         s(gx) + "\n  set gy = " + s(gy) + "\n  set gz = " + s(gz) +
         "\n  set number of particle types = 1\n"
         "  subsection particle type 0\n"
         "    set diameter = " +
         s(diameter) +
         "\n"
         "    set number = " +
         std::to_string(number) +
         "\n"
         "    set density particles = " +
         s(density) +
         "\n"
         "    set young modulus particles = " +
         s(Y) +
         "\n"
         "    set poisson ratio particles = 0.3\n"
         "    set restitution coefficient particles = " +
         s(e) +
         "\n"
         "    set friction coefficient particles = " +
         s(mu) +
         "\n"
         "    set rolling friction particles = " +
         s(mur) +
         "\n"
         "  end\n"
         "  set young modulus wall = " +
         s(Y) +
         "\n"
         "  set poisson ratio wall = 0.3\n"
         "  set restitution coefficient wall = " +
         s(e) +
         "\n"
         "  set friction coefficient wall = " +
         s(mu) +
         "\n"
         "  set rolling friction wall = " +
         s(mur) +
         "\n"
         "end\n";
}

/// A directory given by the environment (ctest sets it); fails clearly otherwise.
inline std::string env_dir(const char *name)
{
  const char *v = std::getenv(name);
  if (!v)
  {
    std::cerr << "FAIL environment variable " << name << " is not set (run through ctest)"
              << std::endl;
    std::exit(1);
  }
  return v;
}

inline std::string num(double v)
{
  char b[64];
  std::snprintf(b, sizeof(b), "%.17g", v);
  return b;
}
} // namespace eunoe::dem::testing
