#pragma once
// Hertz-Mindlin with the Coulomb limit applied to the tangential overlap
// (hertz_mindlin_limit_overlap; MODELS.md, thesis Eq. 2.10-2.11):
//   k_n = 4/3 Y* sqrt(R* dn), k_t = 8 G* sqrt(R* dn),
//   gamma_{n,t} = -2 sqrt(5/6) beta sqrt(S_{n,t} m*), S_n = 2 Y* sqrt(R* dn), S_t = k_t,
//   f_n = k_n dn + gamma_n v_n   (magnitude, repulsive along -n on particle i),
//   f_t = -k_t delta_t - gamma_t v_t;
// when |f_t| > mu_s |f_n|, delta_t is rescaled so that the spring alone gives
// exactly mu_s |f_n|, and f_t = -k_t delta_t.

#include <eunoe/dem/contact/contact_properties.h>
#include <eunoe/dem/particles/vec3.h>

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
    {
      const double s = limit / std::sqrt(ft2);
      ft = s * ft;
      const double inv_kt = 1.0 / kt;
      hist = {-ft.x * inv_kt, -ft.y * inv_kt, -ft.z * inv_kt};
    }
  }
};
} // namespace eunoe::dem
