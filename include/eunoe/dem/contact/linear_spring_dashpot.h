#pragma once
// Linear spring-dashpot (`linear`): constant stiffness chosen so that a collision at the
// characteristic speed v_c = 1 m/s has the Hertz overlap (Lethe's convention):
//   k_n = 16/15 sqrt(R*) Y* (15 m* v_c^2 / (16 sqrt(R*) Y*))^(1/5), k_t = 0.4 k_n,
//   gamma_{n,t} = -2 beta sqrt(m* k_{n,t}); Coulomb limit on the overlap as in
//   HertzMindlinLimitOverlap.

#include <eunoe/dem/contact/contact_properties.h>
#include <eunoe/dem/particles/vec3.h>

namespace eunoe::dem
{
struct LinearSpringDashpot
{
  static constexpr const char *name = "linear";
  static constexpr double characteristic_velocity = 1.0;
  static inline void compute(const PairProperties &p, double r_eff, double m_eff, double dn,
                             double vn, const Vec3 &vt, Vec3 &hist, double &fn, Vec3 &ft)
  {
    const double sr = std::sqrt(r_eff);
    const double kn = (16.0 / 15.0) * sr * p.young_eff *
                      std::pow(15.0 * m_eff * characteristic_velocity *
                                   characteristic_velocity / (16.0 * sr * p.young_eff),
                               0.2);
    const double kt = 0.4 * kn;
    const double gn = -2.0 * p.beta * std::sqrt(m_eff * kn);
    const double gt = -2.0 * p.beta * std::sqrt(m_eff * kt);
    fn = kn * dn + gn * vn;
    ft = {-kt * hist.x - gt * vt.x, -kt * hist.y - gt * vt.y, -kt * hist.z - gt * vt.z};
    const double limit = p.friction * std::abs(fn);
    const double ft2 = norm2(ft);
    // Branch-free (a factor of exactly 1 when it does not slide): see the other laws.
    const bool slides = ft2 > limit * limit;
    const double s = slides ? limit / std::sqrt(ft2) : 1.0;
    ft = {s * ft.x, s * ft.y, s * ft.z};
    const double c = -1.0 / kt;
    hist.x = slides ? c * ft.x : hist.x;
    hist.y = slides ? c * ft.y : hist.y;
    hist.z = slides ? c * ft.z : hist.z;
  }
};
} // namespace eunoe::dem
