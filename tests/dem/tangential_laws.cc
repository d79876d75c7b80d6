// The two Hertz-Mindlin Coulomb laws on one contact state, against MODELS.md written out
// here (issue 10, item 5): R* = 1 mm, m* = 1e-5 kg, dn = 2e-6 m, v_n = 0.05 m/s,
// materials Y = 1e7 Pa, nu = 0.3, e = 0.6, mu_s = 0.3.
//   k_n = 4/3 Y* sqrt(R* dn), k_t = 8 G* sqrt(R* dn),
//   gamma_{n,t} = -2 sqrt(5/6) beta sqrt(S_{n,t} m*), S_n = 2 Y* sqrt(R* dn), S_t = k_t,
//   f_n = k_n dn + gamma_n v_n, f_t = -k_t delta_t - gamma_t v_t.
// 1. Sticking (small delta_t): both laws give this f_t (1e-12) and keep delta_t.
// 2. Sliding (|f_t| > mu_s f_n): both give |f_t| = mu_s f_n along the trial force;
//    hertz_mindlin_limit_overlap sets delta_t = -f_t / k_t (the spring alone gives the
//    limit), hertz_mindlin_limit_force leaves delta_t unchanged (MODELS.md).

#include "dem_test_tools.h"

#include <eunoe/dem/contact/hertz_mindlin_limit_force.h>
#include <eunoe/dem/contact/hertz_mindlin_limit_overlap.h>

using namespace eunoe::dem;
using namespace eunoe::dem::testing;

int main()
{
  Material mat;
  mat.young_modulus = 1e7;
  mat.poisson_ratio = 0.3;
  mat.restitution = 0.6;
  mat.friction = 0.3;
  const PairProperties pp = ContactPropertyTable::combine(mat, mat);
  const double r_eff = 1e-3, m_eff = 1e-5, dn = 2e-6, vn = 0.05;
  const Vec3 vt = {0.02, -0.01, 0};
  // MODELS.md, independently of hertz_mindlin.h.
  const double nu = 0.3, Y = 1e7;
  const double y_eff = 1.0 / (2 * (1 - nu * nu) / Y);
  const double g_eff = 1.0 / (2 * 2 * (2 - nu) * (1 + nu) / Y);
  const double beta =
      std::log(0.6) / std::sqrt(std::log(0.6) * std::log(0.6) + M_PI * M_PI);
  const double kn = 4.0 / 3.0 * y_eff * std::sqrt(r_eff * dn);
  const double kt = 8 * g_eff * std::sqrt(r_eff * dn);
  const double gn = -2 * std::sqrt(5.0 / 6.0) * beta *
                    std::sqrt(2 * y_eff * std::sqrt(r_eff * dn) * m_eff);
  const double gt = -2 * std::sqrt(5.0 / 6.0) * beta * std::sqrt(kt * m_eff);
  const double fn_expected = kn * dn + gn * vn;
  auto trial = [&](const Vec3 &h) { return (-kt) * h - gt * vt; };
  for (const bool sliding : {false, true})
  {
    // Sticking: |k_t delta_t| ~ 0.1 mu f_n; sliding: ~ 3 mu f_n.
    const double scale = (sliding ? 3.0 : 0.1) * mat.friction * fn_expected / kt;
    const Vec3 h0 = {0.6 * scale, 0.8 * scale, 0};
    const Vec3 ft_trial = trial(h0);
    const std::string tag = sliding ? "sliding" : "sticking";
    check(tag + ": trial force " + (sliding ? "above" : "below") + " the Coulomb limit",
          (norm(ft_trial) > mat.friction * fn_expected) == sliding);
    Vec3 h_overlap = h0, h_force = h0, ft_overlap, ft_force;
    double fn_overlap, fn_force;
    HertzMindlinLimitOverlap::compute(pp, r_eff, m_eff, dn, vn, vt, h_overlap, fn_overlap,
                                      ft_overlap);
    HertzMindlinLimitForce::compute(pp, r_eff, m_eff, dn, vn, vt, h_force, fn_force,
                                    ft_force);
    check_close(tag + ": f_n, limit overlap (N)", fn_overlap, fn_expected, 1e-12);
    check_close(tag + ": f_n, limit force (N)", fn_force, fn_expected, 1e-12);
    const Vec3 ft_expected =
        sliding ? (mat.friction * fn_expected / norm(ft_trial)) * ft_trial : ft_trial;
    check_close(tag + ": f_t, limit overlap: |f_t - expected| / |expected| (vs 0)",
                norm(ft_overlap - ft_expected) / norm(ft_expected) + 1, 1, 1e-12);
    check_close(tag + ": f_t, limit force: |f_t - expected| / |expected| (vs 0)",
                norm(ft_force - ft_expected) / norm(ft_expected) + 1, 1, 1e-12);
    const Vec3 h_overlap_expected = sliding ? (-1.0 / kt) * ft_expected : h0;
    check_close(tag + ": delta_t, limit overlap: |delta_t - expected| / |expected| (vs 0)",
                norm(h_overlap - h_overlap_expected) / norm(h_overlap_expected) + 1, 1,
                1e-12);
    check(tag + ": delta_t, limit force: unchanged", norm(h_force - h0) == 0.0);
  }
  return report();
}
