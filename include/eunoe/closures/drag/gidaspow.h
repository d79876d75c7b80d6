#pragma once
// Gidaspow (1994): Ergun (1952) below eps = 0.8, Wen and Yu (1966) above, in its standard
// per-volume form (MODELS.md; the thesis's Eq. 6.21 prints the Ergun pressure-drop form,
// which is this beta divided by eps):
//   eps <  0.8: beta_V = 150 (1-eps)^2 mu / (eps d^2) + 1.75 (1-eps) rho_f |u-v| / d
//   eps >= 0.8: beta_V = 3/4 C_D eps (1-eps) rho_f |u-v| / d  eps^-2.65,
//   C_D = 24/Re_p (1 + 0.15 Re_p^0.687) for Re_p < 1000, 0.44 above (Eq. 6.22, Re_p
//   of 6.23).
// One particle carries beta = beta_V V_p / (1 - eps) (there are (1-eps)/V_p particles per
// unit volume); the factor (1 - eps) is cancelled by hand so that eps -> 1 is regular.
// The Wen-Yu branch is written with rho_f |u - v| = Re_p mu / (eps d) and Re_p floored
// (minimum_particle_reynolds), so that beta is continuous at zero slip, where it tends to
// 3 pi mu d eps^-2.65 (Stokes' drag with the voidage function).

#include <eunoe/closures/drag/particle_reynolds.h>

#include <cmath>

namespace eunoe::closures
{
/// Schiller-Naumann single-sphere drag coefficient of the Wen-Yu branch, Eq. 6.22.
inline double schiller_naumann_drag_coefficient(const double re) noexcept
{
  return re < 1000.0 ? 24.0 / re * (1.0 + 0.15 * std::pow(re, 0.687)) : 0.44;
}

struct GidaspowDrag
{
  static constexpr const char *name = "gidaspow";
  static double beta(const double eps, const double slip, const double d,
                     const double rho_f, const double mu)
  {
    const double e = drag_void_fraction(eps, name);
    const double vp = sphere_volume(d);
    if (e < 0.8)
      return vp * (150.0 * (1.0 - e) * mu / (e * d * d) + 1.75 * rho_f * slip / d);
    const double re_p = particle_reynolds(e, slip, d, rho_f, mu);
    const double re = re_p > minimum_particle_reynolds ? re_p : minimum_particle_reynolds;
    return vp * 0.75 * schiller_naumann_drag_coefficient(re) * re * mu / (d * d) *
           std::pow(e, -2.65);
  }
};
} // namespace eunoe::closures
