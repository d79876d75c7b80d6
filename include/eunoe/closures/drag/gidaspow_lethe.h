#pragma once
// Gidaspow as the thesis ran it (Lethe's implementation; MODELS.md): the standard law of
// gidaspow.h divided by eps in both branches,
//   beta_lethe = beta_gidaspow / eps.
// Below eps = 0.8 this is the thesis's Eq. 6.21 as printed (the Ergun pressure-drop form);
// above it Lethe carries eps^-3.65 where Eq. 6.21 prints no voidage function at all. With
// the pressure force applied separately (model A) the standard form is the consistent
// one; this one counts the drag 1/eps too strong. It is here so that the thesis's Fig.
// 6.12 can be rerun with the law it used (issue 12, run 3).

#include <eunoe/closures/drag/gidaspow.h>

namespace eunoe::closures
{
struct GidaspowLetheDrag
{
  static constexpr const char *name = "gidaspow_lethe";
  static double beta(const double eps, const double slip, const double d,
                     const double rho_f, const double mu)
  {
    // This law's name in the error for eps <= 0; then eps in (0, 1] for both factors.
    const double e = drag_void_fraction(eps, name);
    return GidaspowDrag::beta(e, slip, d, rho_f, mu) / e;
  }
};
} // namespace eunoe::closures
