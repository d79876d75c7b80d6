#pragma once
// The Hertz-Mindlin forces before the Coulomb limit (MODELS.md, thesis Table 2.1), shared
// by HertzMindlinLimitOverlap and HertzMindlinLimitForce, which differ only in how they
// apply the limit:
//   k_n = 4/3 Y* sqrt(R* dn), k_t = 8 G* sqrt(R* dn),
//   gamma_{n,t} = -2 sqrt(5/6) beta sqrt(S_{n,t} m*), S_n = 2 Y* sqrt(R* dn), S_t = k_t,
//   f_n = k_n dn + gamma_n v_n   (magnitude, repulsive along -n on particle i),
//   f_t = -k_t delta_t - gamma_t v_t.

#include <eunoe/dem/contact/contact_properties.h>
#include <eunoe/dem/particles/vec3.h>

#include <cmath>

namespace eunoe::dem
{
/// Returns k_t; sets @p fn and the trial tangential force @p ft.
inline double hertz_mindlin_trial_forces(const PairProperties &p, double r_eff,
                                         double m_eff, double dn, double vn, const Vec3 &vt,
                                         const Vec3 &hist, double &fn, Vec3 &ft)
{
  const double sq = std::sqrt(r_eff * dn);
  const double kn = (4.0 / 3.0) * p.young_eff * sq;
  const double kt = 8.0 * p.shear_eff * sq;
  // sqrt(S m*) = sqrt(2 Y* m*) (R* dn)^(1/4): damp_n, damp_t hold the constant part.
  const double q = std::sqrt(m_eff * sq);
  fn = kn * dn + p.damp_n * q * vn;
  const double gt = p.damp_t * q;
  ft = {-kt * hist.x - gt * vt.x, -kt * hist.y - gt * vt.y, -kt * hist.z - gt * vt.z};
  return kt;
}
} // namespace eunoe::dem
