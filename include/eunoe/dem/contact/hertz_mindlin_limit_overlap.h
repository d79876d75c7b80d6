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
    // Branch-free (selects), so that the pair kernel's loop vectorises: a factor of
    // exactly 1 leaves f_t unchanged when it does not slide.
    const bool slides = ft2 > limit * limit;
    const double s = slides ? limit / std::sqrt(ft2) : 1.0;
    ft = {s * ft.x, s * ft.y, s * ft.z};
    const double inv_kt = 1.0 / kt;
    hist.x = slides ? -ft.x * inv_kt : hist.x;
    hist.y = slides ? -ft.y * inv_kt : hist.y;
    hist.z = slides ? -ft.z * inv_kt : hist.z;
  }
};
} // namespace eunoe::dem
