#pragma once
// Hertz-Mindlin with the Coulomb limit applied to the force only
// (hertz_mindlin_limit_force; MODELS.md): as HertzMindlinLimitOverlap, but when
// |f_t| > mu_s |f_n| the force is capped at mu_s |f_n| and delta_t is left unchanged.

#include <eunoe/dem/contact/contact_properties.h>
#include <eunoe/dem/particles/vec3.h>

namespace eunoe::dem
{
struct HertzMindlinLimitForce
{
  static constexpr const char *name = "hertz_mindlin_limit_force";
  static inline void compute(const PairProperties &p, double r_eff, double m_eff, double dn,
                             double vn, const Vec3 &vt, Vec3 &hist, double &fn, Vec3 &ft)
  {
    const double sq = std::sqrt(r_eff * dn);
    const double kn = (4.0 / 3.0) * p.young_eff * sq;
    const double kt = 8.0 * p.shear_eff * sq;
    const double q = std::sqrt(m_eff * sq);
    fn = kn * dn + p.damp_n * q * vn;
    const double gt = p.damp_t * q;
    ft = {-kt * hist.x - gt * vt.x, -kt * hist.y - gt * vt.y, -kt * hist.z - gt * vt.z};
    const double limit = p.friction * std::abs(fn);
    const double ft2 = norm2(ft);
    if (ft2 > limit * limit)
      ft = (limit / std::sqrt(ft2)) * ft;
  }
};
} // namespace eunoe::dem
