// Tangential stiffness and damping of the Hertz-Mindlin law in a sticking contact
// (issue 10, item 5). A sphere (d = 3.09 mm, Y = 1e7 Pa, nu = 0.3, e = 0.9, mu = 0.5)
// rests on the floor at the Hertz static overlap and is given vx = 1 mm/s: the contact
// sticks (|f_t| stays below mu f_n) and the tangential spring and dashpot make the
// contact point oscillate and decay. The DEM's vx(t) and R wy(t) are compared, over
// 3 ms (about 2.5 periods), with an independent RK4 integration (step 1e-8 s) of the same
// law written here from MODELS.md:
//   u = vx - R wy,  d delta_t/dt = u,  f_t = -k_t delta_t - gamma_t u,
//   m dvx/dt = f_t,  I dwy/dt = -R f_t,
//   k_t = 8 G* sqrt(R dn), gamma_t = -2 sqrt(5/6) beta sqrt(k_t m),
//   1/G* = 2 (2 - nu)(1 + nu) / Y x 2 (sphere and wall), beta = ln e / sqrt(ln^2 e + pi^2).
// Agreement within 1 % of vx(0) at every 0.1 ms. The check can fail: the same RK4 with
// 2/3 of k_t, or without the dashpot, differs from it by more than 10 %.

#include "sphere_on_plane_tools.h"

#include <array>

using namespace eunoe::dem::testing;

namespace
{
struct Law
{
  double kt, gt, m, inertia, r;
};

/// (vx, wy, delta_t) after @p t from (v0, 0, 0), RK4 with step @p h.
std::array<double, 3> reference(const Law &law, double v0, double t, double h)
{
  auto rhs = [&](const std::array<double, 3> &y)
  {
    const double u = y[0] - law.r * y[1];
    const double ft = -law.kt * y[2] - law.gt * u;
    return std::array<double, 3>{{ft / law.m, -law.r * ft / law.inertia, u}};
  };
  std::array<double, 3> y = {{v0, 0, 0}};
  const auto n = static_cast<unsigned long>(std::llround(t / h));
  for (unsigned long s = 0; s < n; ++s)
  {
    auto add = [&](const std::array<double, 3> &k, double c) {
      return std::array<double, 3>{{y[0] + c * k[0], y[1] + c * k[1], y[2] + c * k[2]}};
    };
    const auto k1 = rhs(y), k2 = rhs(add(k1, h / 2)), k3 = rhs(add(k2, h / 2)),
               k4 = rhs(add(k3, h));
    for (int d = 0; d < 3; ++d)
      y[d] += h / 6 * (k1[d] + 2 * k2[d] + 2 * k3[d] + k4[d]);
  }
  return y;
}
} // namespace

int main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const double r = 0.5 * sphere_d, dn = static_overlap(), v0 = 1e-3, e = 0.9, mu = 0.5;
  const double m = sphere_mass(), inertia = 0.4 * m * r * r;
  const double g_eff = 1.0 / (2 * 2 * (2 - sphere_nu) * (1 + sphere_nu) / sphere_Y);
  const double beta = std::log(e) / std::sqrt(std::log(e) * std::log(e) + M_PI * M_PI);
  const double kt = 8 * g_eff * std::sqrt(r * dn);
  const Law law{kt, -2 * std::sqrt(5.0 / 6.0) * beta * std::sqrt(kt * m), m, inertia, r};
  const double dt = 2e-6;
  auto s = sphere_on_plane(r - dn, v0, 0, e, mu, 0.0, "no_resistance", "", dt);
  double worst = 0, worst_soft = 0, worst_undamped = 0, max_ft = 0;
  for (int k = 1; k <= 30; ++k)
  {
    s->advance(50); // 0.1 ms
    const double t = k * 1e-4;
    const auto ref = reference(law, v0, t, 1e-8);
    const auto soft = reference({2.0 / 3.0 * kt, law.gt, m, inertia, r}, v0, t, 1e-8);
    const auto undamped = reference({kt, 0.0, m, inertia, r}, v0, t, 1e-8);
    const auto &p = s->particles();
    const double diff =
        std::max(std::abs(p.v[0].x - ref[0]), r * std::abs(p.omega[0].y - ref[1]));
    worst = std::max(worst, diff);
    worst_soft = std::max(worst_soft, std::abs(soft[0] - ref[0]));
    worst_undamped = std::max(worst_undamped, std::abs(undamped[0] - ref[0]));
    max_ft = std::max(max_ft, std::abs(law.kt * ref[2] + law.gt * (ref[0] - r * ref[1])));
    if (k % 5 == 0)
      std::cout << "t = " << t << " s: vx DEM " << p.v[0].x << " reference " << ref[0]
                << ", R wy DEM " << r * p.omega[0].y << " reference " << r * ref[1]
                << " m/s\n";
  }
  std::cout << "largest |DEM - reference| / vx(0): " << worst / v0
            << "; with 2/3 k_t: " << worst_soft / v0
            << ", without dashpot: " << worst_undamped / v0 << "\n";
  check("the contact sticks (|f_t| < mu m g in the reference)", max_ft < mu * m * g);
  check("DEM vx and R wy follow the law within 1 % of vx(0)", worst <= 0.01 * v0);
  check("the comparison can tell the stiffness (2/3 k_t: > 10 % of vx(0))",
        worst_soft > 0.1 * v0);
  check("the comparison can tell the damping (no dashpot: > 10 % of vx(0))",
        worst_undamped > 0.1 * v0);
  return report();
}
