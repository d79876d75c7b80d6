#pragma once
// Di Felice (1994) drag, thesis Eq. 6.25-6.27 with MODELS.md's corrections:
//   beta = 1/2 C_D0 rho_f (pi d^2 / 4) |u - v| eps^(2 - chi),
//   chi  = 3.7 - 0.65 exp(-(1.5 - log10 Re_p)^2 / 2).
// Eq. 5.9 of the thesis drops the exp; Eq. 6.28 drops the "2 -" (MODELS.md).

#include <eunoe/closures/drag/dalla_valle.h>

#include <cmath>

namespace eunoe::closures
{
/// Di Felice's exponent chi(Re_p).
inline double di_felice_exponent(const double re) noexcept
{
  const double x = 1.5 - std::log10(re);
  return 3.7 - 0.65 * std::exp(-0.5 * x * x);
}

struct DiFeliceDrag
{
  static constexpr const char *name = "difelice";
  static double beta(const double eps, const double slip, const double d,
                     const double rho_f, const double mu)
  {
    return dalla_valle_voidage_beta(drag_void_fraction(eps, name), slip, d, rho_f, mu,
                                    [](double, double re) noexcept
                                    { return di_felice_exponent(re); });
  }
};
} // namespace eunoe::closures
