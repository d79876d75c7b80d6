// Saffman-Mei lift (thesis Eq. 6.31-6.34):
//  - Re_p -> 0, alpha small: C -> 1 and the force is Saffman's (1965)
//    F = 6.46 mu a^2 |u - v| sqrt(|w| / nu), a = d/2 (6.46/4 = 1.615 ~ 1.61);
//  - direction: a particle lagging a shear flow u = (G y, 0, 0) (w = (0, 0, -G)) is
//    lifted towards the faster fluid, +y;
//  - hand values of C on both branches; the branches meet at Re_p = 40 up to the term
//    (1 - 0.3314 sqrt(alpha)) e^-4, since 0.0524 sqrt(40) = 0.3314;
//  - zero slip or zero vorticity gives zero force.
#include <eunoe/closures/lift/saffman_mei.h>

#include "check.h"

#include <cmath>

using eunoe_test::check_relative;
using eunoe_test::check_true;

int main()
{
  using namespace eunoe::closures;
  const double d = 1e-3, rho = 1000.0, mu = 1e-3, nu = mu / rho;

  // Saffman limit: slip 1e-5 m/s, shear G = 1e-3 1/s: Re_p = 1e-5, alpha = 0.05.
  {
    const double g = 1e-3, s = 1e-5;
    dealii::Tensor<1, 3> slip, w;
    slip[0] = s;
    w[2] = -g;
    const auto f = saffman_mei_force(slip, w, 1.0, d, rho, mu);
    const double a = 0.5 * d;
    const double saffman = 6.46 * mu * a * a * s * std::sqrt(g / nu);
    // C = (1 - 0.3314 sqrt(0.05)) e^-1e-6 + 0.3314 sqrt(0.05) = 0.99999922...
    check_relative("Saffman limit |F| vs 6.46 mu a^2 U sqrt(G/nu)", f.norm(), saffman,
                   5e-3);
    check_true("lagging particle lifted towards faster fluid (+y): F = (" +
                   std::to_string(f[0]) + ", " + std::to_string(f[1]) + ", " +
                   std::to_string(f[2]) + ")",
               f[1] > 0.0 && std::abs(f[0]) < 1e-30 && std::abs(f[2]) < 1e-30);
  }
  // Hand values of Mei's coefficient. alpha = 0.25 (sqrt = 0.5), Re_p = 10:
  //   (1 - 0.1657) e^-1 + 0.1657 = 0.8343 * 0.36787944 + 0.1657 = 0.30692182 + 0.1657
  //   = 0.47262182.
  check_relative("C(alpha=0.25, Re=10)", saffman_mei_coefficient(0.25, 10.0), 0.4726218177,
                 1e-9);
  // alpha = 0.04 (sqrt = 0.2), Re_p = 100: 0.0524 sqrt(4) = 0.1048.
  check_relative("C(alpha=0.04, Re=100)", saffman_mei_coefficient(0.04, 100.0), 0.1048,
                 1e-12);
  // Branches at Re_p = 40, alpha = 0.25: below 0.8343 e^-4 + 0.1657 = 0.8343 * 0.01831564
  // + 0.1657 = 0.18098074,
  // above 0.0524 sqrt(10) = 0.16570335.
  check_relative("C(alpha=0.25, Re=40) low branch", saffman_mei_coefficient(0.25, 40.0),
                 0.1809807375, 1e-9);
  check_relative("C(alpha=0.25, Re=40+) high branch",
                 saffman_mei_coefficient(0.25, 40.0 + 1e-12), 0.0524 * std::sqrt(10.0),
                 1e-9);
  // Force hand value: d = 1 mm, slip (0.01, 0, 0), w = (0, 0, 20): alpha = 1e-3 * 20 /
  // 0.02 = 1, Re_p (eps = 0.5) = 0.5 * 1000 * 1e-3 * 0.01 / 1e-3 = 5;
  // C = 0.6686 e^-0.5 + 0.3314 = 0.6686 * 0.60653066 + 0.3314 = 0.73692640;
  // |F| = 1.61 * 0.73692640 * 1e-6 * sqrt(1) / sqrt(20) * (0.01 * 20) = 5.30681e-8,
  // direction slip x w = (0, -0.2, 0): -y.
  {
    dealii::Tensor<1, 3> slip, w;
    slip[0] = 0.01;
    w[2] = 20.0;
    const auto f = saffman_mei_force(slip, w, 0.5, d, rho, mu);
    const double want = 1.61 * 0.7369263993 * 1e-6 / std::sqrt(20.0) * 0.2;
    check_relative("F_y hand value (alpha=1, Re=5)", -f[1], want, 1e-9);
  }
  // Batch interface equals the inline function; zero inputs give zero force.
  {
    std::vector<dealii::Tensor<1, 3>> slip(3), w(3), f(3);
    std::vector<double> eps = {0.5, 0.6, 0.7}, dia = {1e-3, 2e-3, 3e-3};
    slip[0][0] = 0.01, w[0][2] = 20.0;
    slip[1][1] = 0.02, w[1][0] = 5.0;
    w[2][1] = 3.0; // zero slip
    const auto lift = create_lift_model("saffman");
    lift->compute_force(dealii::make_array_view(std::as_const(slip)),
                        dealii::make_array_view(std::as_const(w)),
                        dealii::make_array_view(std::as_const(eps)),
                        dealii::make_array_view(std::as_const(dia)), rho, mu,
                        dealii::make_array_view(f));
    bool same = true;
    for (int i = 0; i < 3; ++i)
      same =
          same &&
          (f[i] - saffman_mei_force(slip[i], w[i], eps[i], dia[i], rho, mu)).norm() == 0.0;
    check_true("batched Saffman-Mei equals the inline force", same);
    check_true("zero slip gives zero lift", f[2].norm() == 0.0);
    check_true("zero vorticity gives zero lift",
               saffman_mei_force(slip[0], dealii::Tensor<1, 3>(), 0.5, d, rho, mu).norm() ==
                   0.0);
  }
  std::printf("%d failure(s)\n", eunoe_test::failures);
  return eunoe_test::failures;
}
