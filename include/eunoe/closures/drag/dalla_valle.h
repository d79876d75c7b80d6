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
/// law's exponent; @p eps is already in (0, 1] (drag_void_fraction). Written with
/// rho_f |u - v| = Re_p mu / (eps d), so that C_D0 Re_p, finite as Re_p -> 0, appears:
/// with Re_p floored (minimum_particle_reynolds) beta is continuous at zero slip, where
/// it tends to 1/2 4.8^2 pi mu d / (4 eps) eps^(2 - chi).
template <class Exponent>
inline double dalla_valle_voidage_beta(const double eps, const double slip, const double d,
                                       const double rho_f, const double mu,
                                       const Exponent &chi) noexcept
{
  const double re_p = particle_reynolds(eps, slip, d, rho_f, mu);
  const double re = re_p > minimum_particle_reynolds ? re_p : minimum_particle_reynolds;
  return 0.5 * dalla_valle_drag_coefficient(re) * re * mu / (eps * d) *
         sphere_cross_section(d) * std::pow(eps, 2.0 - chi(eps, re));
}

/// The Dalla Valle law as a drag law: beta of one particle, F_d = beta (u - v). It uses
/// the Re_p of Eq. 6.23 and no voidage function (G = 1).
struct DallaValleDrag
{
  static constexpr const char *name = "dallavalle";
  static double beta(const double eps, const double slip, const double d,
                     const double rho_f, const double mu)
  {
    return dalla_valle_voidage_beta(drag_void_fraction(eps, name), slip, d, rho_f, mu,
                                    [](double, double) noexcept { return 2.0; });
  }
};
} // namespace eunoe::closures
