#pragma once
// The particle Reynolds number shared by every drag law of the library, thesis Eq. 6.23
// (MODELS.md, "Fluid-particle forces"): Re_p = eps rho_f d |u - v| / mu. It is built on
// the superficial slip eps |u - v|, so that eps -> 1 gives the single-sphere number.

namespace eunoe::closures
{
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
