#pragma once
// Hertz-Mindlin with the Coulomb limit applied to the tangential overlap
// (hertz_mindlin_limit_overlap; MODELS.md, thesis Eq. 2.10-2.11): when
// |f_t| > mu_s |f_n|, delta_t is rescaled so that the spring alone gives exactly
// mu_s |f_n|, and f_t = -k_t delta_t. Forces before the limit: hertz_mindlin.h.

#include <eunoe/dem/contact/hertz_mindlin.h>

namespace eunoe::dem
{
struct HertzMindlinLimitOverlap
{
  static constexpr const char *name = "hertz_mindlin_limit_overlap";
  /// @p hist: tangential overlap, already rotated into the tangent plane and advanced by
  /// v_t dt; may be modified (sliding). Outputs the normal force magnitude @p fn and
  /// the tangential force @p ft on particle i.
  static inline void compute(const PairProperties &p, double r_eff, double m_eff, double dn,
                             double vn, const Vec3 &vt, Vec3 &hist, double &fn, Vec3 &ft)
  {
    const double kt = hertz_mindlin_trial_forces(p, r_eff, m_eff, dn, vn, vt, hist, fn, ft);
    const double limit = p.friction * std::abs(fn);
    const double ft2 = norm2(ft);
    if (ft2 > limit * limit)
    {
      ft = (limit / std::sqrt(ft2)) * ft;
      const double inv_kt = 1.0 / kt;
      hist = {-ft.x * inv_kt, -ft.y * inv_kt, -ft.z * inv_kt};
    }
  }
};
} // namespace eunoe::dem
