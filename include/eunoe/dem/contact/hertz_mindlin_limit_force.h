#pragma once
// Hertz-Mindlin with the Coulomb limit applied to the force only
// (hertz_mindlin_limit_force; MODELS.md): when |f_t| > mu_s |f_n| the force is capped at
// mu_s |f_n| and delta_t is left unchanged. Forces before the limit: hertz_mindlin.h.

#include <eunoe/dem/contact/hertz_mindlin.h>

namespace eunoe::dem
{
struct HertzMindlinLimitForce
{
  static constexpr const char *name = "hertz_mindlin_limit_force";
  static inline void compute(const PairProperties &p, double r_eff, double m_eff, double dn,
                             double vn, const Vec3 &vt, Vec3 &hist, double &fn, Vec3 &ft)
  {
    hertz_mindlin_trial_forces(p, r_eff, m_eff, dn, vn, vt, hist, fn, ft);
    const double limit = p.friction * std::abs(fn);
    const double ft2 = norm2(ft);
    // Branch-free (a factor of exactly 1 when it does not slide): see the other laws.
    const double s = ft2 > limit * limit ? limit / std::sqrt(ft2) : 1.0;
    ft = {s * ft.x, s * ft.y, s * ft.z};
  }
};
} // namespace eunoe::dem
