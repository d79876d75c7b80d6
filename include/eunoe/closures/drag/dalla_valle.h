#pragma once
// Dalla Valle (1948) single-sphere drag, thesis Eq. 5.8 / 6.26:
//   C_D0 = (0.63 + 4.8 / sqrt(Re_p))^2,  beta = 1/2 C_D0 rho_f (pi d^2 / 4) |u - v|.
// It is the isolated-particle law on which Di Felice and Rong build (their eps -> 1
// limit) and the law that predicts the terminal velocity of a particle.

#include <eunoe/closures/drag/particle_reynolds.h>

#include <cmath>

namespace eunoe::closures
{
/// Dalla Valle drag coefficient C_D0(Re), Eq. 5.8.
inline double dalla_valle_drag_coefficient(const double re) noexcept
{
  const double a = 0.63 + 4.8 / std::sqrt(re);
  return a * a;
}

/// beta of the laws built on Dalla Valle with the voidage function eps^(2 - chi)
/// (MODELS.md: Di Felice, Rong; Dalla Valle itself is chi = 2). @p chi(eps, Re_p) is the
/// law's exponent.
template <class Exponent>
inline double dalla_valle_voidage_beta(const double eps, const double slip, const double d,
                                       const double rho_f, const double mu,
                                       const Exponent &chi) noexcept
{
  if (slip <= 0.0)
    return 0.0;
  const double re = particle_reynolds(eps, slip, d, rho_f, mu);
  return 0.5 * dalla_valle_drag_coefficient(re) * rho_f * sphere_cross_section(d) * slip *
         std::pow(eps, 2.0 - chi(eps, re));
}

/// The Dalla Valle law as a drag law: beta of one particle, F_d = beta (u - v). It uses
/// the Re_p of Eq. 6.23 and no voidage function (G = 1).
struct DallaValleDrag
{
  static constexpr const char *name = "dallavalle";
  static double beta(const double eps, const double slip, const double d,
                     const double rho_f, const double mu) noexcept
  {
    return dalla_valle_voidage_beta(eps, slip, d, rho_f, mu,
                                    [](double, double) noexcept { return 2.0; });
  }
};
} // namespace eunoe::closures
