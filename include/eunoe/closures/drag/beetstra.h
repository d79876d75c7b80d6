#pragma once
// Beetstra, van der Hoef and Kuipers (2007), monodisperse correlation, thesis Eq. 6.29-6.30
// with MODELS.md's correction (sqrt(phi), not sqrt(eps)), phi = 1 - eps:
//   F = 10 phi / eps^2 + eps^2 (1 + 1.5 sqrt(phi))
//       + 0.413 Re_p / (24 eps^2) (1/eps + 3 eps phi + 8.4 Re_p^-0.343)
//                                  / (1 + 10^(3 phi) Re_p^(-(1 + 4 phi)/2)),
//   F_d = 3 pi mu d eps (u - v) F,   i.e.   beta = 3 pi mu d eps F.
// F is normalised by the Stokes drag on the superficial slip, so F -> 1 for eps -> 1,
// Re_p -> 0.

#include <eunoe/closures/drag/particle_reynolds.h>

#include <cmath>

namespace eunoe::closures
{
/// Beetstra's normalised drag F(eps, Re_p).
inline double beetstra_normalised_drag(const double eps, const double re) noexcept
{
  const double phi = 1.0 - eps;
  const double e2 = eps * eps;
  const double low = 10.0 * phi / e2 + e2 * (1.0 + 1.5 * std::sqrt(phi));
  if (re <= 0.0)
    return low;
  const double num = 1.0 / eps + 3.0 * eps * phi + 8.4 * std::pow(re, -0.343);
  const double den =
      1.0 + std::pow(10.0, 3.0 * phi) * std::pow(re, -0.5 * (1.0 + 4.0 * phi));
  return low + 0.413 * re / (24.0 * e2) * num / den;
}

struct BeetstraDrag
{
  static constexpr const char *name = "beetstra";
  // F is finite at Re_p = 0 (its Re_p terms vanish), so Re_p is not floored here; eps is
  // min(eps, 1) (sqrt(1 - eps) would be NaN above 1).
  static double beta(const double eps, const double slip, const double d,
                     const double rho_f, const double mu)
  {
    const double e = drag_void_fraction(eps, name);
    const double re = particle_reynolds(e, slip, d, rho_f, mu);
    return 3.0 * 3.14159265358979323846 * mu * d * e * beetstra_normalised_drag(e, re);
  }
};
} // namespace eunoe::closures
