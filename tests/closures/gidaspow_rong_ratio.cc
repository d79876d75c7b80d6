// The Gidaspow/Rong ratio of drag coefficients over the alginate and alumina ranges of
// thesis Figs. 6.13-6.14 (on average about 1.7 and 1.9, thesis 6.6).
//
// The figures plot C_D^Gidaspow / C_D^Rong against eps_f and Re_p/eps_f. Their axis
// limits are not in the text; the grid below spans the fluidized states of each bed:
// eps_f from 0.4 (packed, eps_mf = 0.415) to 0.99, and Re_p/eps_f = rho_f d |u-v| / mu
// from 1 to Re_0 = rho_f U_0 d / mu (slip from rest to the terminal velocity); 60 x 60
// points, uniform. Fluid of Table 6.4, particles of Table 6.2.
//
// The thesis's C_D^Gidaspow is that of its Eq. 6.21 as printed, written out below: its
// Ergun branch is the Ergun pressure-drop form (the library's model-A beta divided by
// eps, checked here as an identity) and its Wen-Yu branch has no eps^-2.65. With the
// library's standard (MODELS.md) form the ratio is lower; both are printed.
#include <eunoe/closures/drag/drag_model.h>
#include <eunoe/closures/drag/gidaspow.h>
#include <eunoe/closures/drag/rong.h>

#include "check.h"

#include <cmath>

using eunoe_test::check_relative;
using eunoe_test::check_true;

namespace
{
// Thesis Eq. 6.21-6.23 as printed, per particle (times V_p / (1 - eps)).
double gidaspow_thesis_eq_6_21(const double eps, const double slip, const double d,
                               const double rho, const double mu)
{
  const double vp = M_PI * d * d * d / 6.0;
  double beta_v;
  if (eps < 0.8)
    beta_v = 150.0 * (1 - eps) * (1 - eps) * mu / ((eps * d) * (eps * d)) +
             1.75 * rho * slip * (1 - eps) / (d * eps);
  else
  {
    const double re = eps * rho * slip * d / mu;
    const double cd = re < 1000.0 ? 24.0 / re * (1.0 + 0.15 * std::pow(re, 0.687)) : 0.44;
    beta_v = 0.75 * cd * rho * (1 - eps) * slip / d;
  }
  return beta_v * vp / (1 - eps);
}
} // namespace

int main()
{
  using namespace eunoe::closures;
  const double rho = 996.78, mu = 8.352e-4; // Table 6.4
  struct Case
  {
    const char *name;
    double d, u0, thesis_mean;
  };
  const Case cases[] = {{"alginate (2.66 mm)", 2.66e-3, 0.0303, 1.7},
                        {"alumina (3.09 mm)", 3.09e-3, 0.4802, 1.9}};
  for (const Case &c : cases)
  {
    const double re0 = rho * c.u0 * c.d / mu;
    const int n = 60;
    double sum_thesis = 0, sum_model_a = 0, worst_identity = 0;
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j)
      {
        const double eps = 0.4 + (0.99 - 0.4) * i / (n - 1);
        const double re_over_eps = 1.0 + (re0 - 1.0) * j / (n - 1);
        const double slip = re_over_eps * mu / (rho * c.d);
        const double rong = RongDrag::beta(eps, slip, c.d, rho, mu);
        const double gid = GidaspowDrag::beta(eps, slip, c.d, rho, mu);
        const double thesis = gidaspow_thesis_eq_6_21(eps, slip, c.d, rho, mu);
        sum_thesis += thesis / rong;
        sum_model_a += gid / rong;
        if (eps < 0.8)
          worst_identity = std::max(worst_identity, std::abs(gid / eps - thesis) / thesis);
      }
    const double mean_thesis = sum_thesis / (n * n), mean_a = sum_model_a / (n * n);
    std::printf("%s: Re_0 = %.1f; mean C_D^Gidaspow/C_D^Rong = %.3f (thesis Eq. 6.21), "
                "%.3f (standard model-A form); thesis: about %.1f\n",
                c.name, re0, mean_thesis, mean_a, c.thesis_mean);
    check_true(std::string(c.name) +
                   ": Ergun branch of Eq. 6.21 = library beta / eps (max " +
                   std::to_string(worst_identity) + ")",
               worst_identity < 1e-12);
    check_true(std::string(c.name) + ": mean ratio " + std::to_string(mean_thesis) +
                   " within 0.1 of the thesis's " + std::to_string(c.thesis_mean),
               std::abs(mean_thesis - c.thesis_mean) <= 0.1);
  }
  std::printf("%d failure(s)\n", eunoe_test::failures);
  return eunoe_test::failures;
}
