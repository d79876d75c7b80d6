#pragma once
// The particle Reynolds number shared by every drag law of the library, thesis Eq. 6.23
// (MODELS.md, "Fluid-particle forces"): Re_p = eps rho_f d |u - v| / mu. It is built on
// the superficial slip eps |u - v|, so that eps -> 1 gives the single-sphere number.
// Also the two guards every law applies to its arguments (MODELS.md, "Coupling"): the
// void fraction is used as min(eps, 1) and eps <= 0 is refused; laws whose beta tends
// to a finite limit at zero slip only through C_D ~ 1/Re_p floor Re_p.

#include <sstream>
#include <stdexcept>
#include <string>

namespace eunoe::closures
{
/// The floor of Re_p (Lethe adds 1e-3 to Re_p; MODELS.md): below it, beta is its value
/// at the floor, so that beta is finite and continuous at zero slip (issue 10, item 11).
/// At the floor Dalla Valle's C_D0 Re_p is 0.83 % above its Stokes limit 4.8^2.
inline constexpr double minimum_particle_reynolds = 1e-3;

/// Throws std::domain_error for a void fraction that no drag law can take.
[[noreturn]] inline void throw_bad_void_fraction(const double eps, const char *law)
{
  std::ostringstream m;
  m << "drag law '" << law << "': void fraction eps = " << eps
    << " at a particle; the laws need eps > 0 (eps > 1 is taken as 1)";
  throw std::domain_error(m.str());
}

/// The void fraction a drag law uses, min(eps, 1) (a smoothed projection can exceed 1
/// near the bed surface); eps <= 0 or NaN is refused (issue 10, item 12).
inline double drag_void_fraction(const double eps, const char *law)
{
  if (!(eps > 0.0))
    throw_bad_void_fraction(eps, law);
  return eps < 1.0 ? eps : 1.0;
}

/// Re_p = eps rho_f d |u - v| / mu (thesis Eq. 6.23).
inline double particle_reynolds(const double eps, const double slip, const double d,
                                const double rho_f, const double mu) noexcept
{
  return eps * rho_f * d * slip / mu;
}

/// Projected area pi d^2 / 4 of a sphere.
inline double sphere_cross_section(const double d) noexcept
{
  return 0.25 * 3.14159265358979323846 * d * d;
}

/// Volume pi d^3 / 6 of a sphere.
inline double sphere_volume(const double d) noexcept
{
  return 3.14159265358979323846 * d * d * d / 6.0;
}
} // namespace eunoe::closures
