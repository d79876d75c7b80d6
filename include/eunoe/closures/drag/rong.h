#pragma once
// Rong, Dong and Yu (2013) drag, thesis Eq. 6.25, 6.26, 6.28 with MODELS.md's correction:
//   beta = 1/2 C_D0 rho_f (pi d^2 / 4) |u - v| eps^(2 - chi),
//   chi  = 2.65 (eps + 1) - (5.3 - 3.5 eps) eps^2 exp(-(1.5 - log10 Re_p)^2 / 2).
// (Eq. 6.28 drops the "2 -", Eq. 5.10 the exp.)

#include <eunoe/closures/drag/dalla_valle.h>

#include <cmath>

namespace eunoe::closures
{
/// Rong's exponent chi(eps, Re_p).
inline double rong_exponent(const double eps, const double re) noexcept
{
  const double x = 1.5 - std::log10(re);
  return 2.65 * (eps + 1.0) - (5.3 - 3.5 * eps) * eps * eps * std::exp(-0.5 * x * x);
}

struct RongDrag
{
  static constexpr const char *name = "rong";
  static double beta(const double eps, const double slip, const double d,
                     const double rho_f, const double mu)
  {
    return dalla_valle_voidage_beta(drag_void_fraction(eps, name), slip, d, rho_f, mu,
                                    [](double e, double re) noexcept
                                    { return rong_exponent(e, re); });
  }
};
} // namespace eunoe::closures
