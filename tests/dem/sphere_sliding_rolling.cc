// A sphere sliding on a plane, no rolling resistance: friction slows it and spins it up
// until it rolls, at 5/7 of its initial speed (angular momentum about the contact point
// is conserved: m v0 R = (m + I/R^2) R v with I = 2/5 m R^2), within 1 %.
// With constant rolling resistance a rolling sphere decelerates at
// a = M_r / (R (m + I/R^2)) = mu_r R |f_n| / (7/5 m R) = 5/7 mu_r g (MODELS.md: constant
// law, R* = R against a wall). With viscous rolling resistance the rolling speed decays
// exponentially at the rate 5/7 mu_r g (within 1 %).

#include "sphere_on_plane_tools.h"

#include <array>

using namespace eunoe::dem::testing;

int main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const double r = 0.5 * sphere_d, z0 = r - static_overlap(), v0 = 0.5;
  // A sphere rolling at v0 with rolling resistance @p rolling: (t1, v(t1), t2, v(t2))
  // after @p n1 and then @p n2 more steps, checking that it still rolls without slip.
  auto rolling_speeds =
      [&](double mur, const std::string &rolling, unsigned long n1, unsigned long n2)
  {
    auto s = sphere_on_plane(z0, v0, v0 / r, 0.9, 0.1, mur, rolling);
    s->advance(n1);
    const double t1 = s->time(), v1 = s->particles().v[0].x;
    s->advance(n2);
    const double t2 = s->time(), v2 = s->particles().v[0].x;
    check(rolling + ": still rolling without slip (|v - w R| < 1e-3 v)",
          std::abs(v2 - s->particles().omega[0].y * r) < 1e-3 * v2);
    return std::array<double, 4>{{t1, v1, t2, v2}};
  };
  {
    auto s = sphere_on_plane(z0, v0, 0, 0.9, 0.1, 0.0, "no_resistance");
    // Sliding lasts t = 2 v0 / (7 mu g) = 0.146 s; look at 0.3 s.
    s->advance(30000);
    const auto &p = s->particles();
    check_close("speed once rolling / initial speed", p.v[0].x / v0, 5.0 / 7.0, 0.01);
    // Rolling without slipping: contact-point speed v - w_y R ~ 0.
    check("rolling without slip (|v - w R| < 1e-3 v0)",
          std::abs(p.v[0].x - p.omega[0].y * r) < 1e-3 * v0);
  }
  {
    const double mur = 0.05;
    const auto [t1, v1, t2, v2] = rolling_speeds(mur, "constant_resistance", 20000, 40000);
    check_close("deceleration with constant rolling resistance (m/s2)",
                -(v2 - v1) / (t2 - t1), 5.0 / 7.0 * mur * g, 0.02);
  }
  {
    // Viscous rolling resistance: M_r = mu_r R |f_n| |v_w|, |v_w| = |w x R n| = v when
    // rolling, so (m + I/R^2) dv/dt = -M_r / R gives v(t) = v1 exp(-5/7 mu_r g (t - t1)).
    const double mur = 0.2;
    const auto [t1, v1, t2, v2] = rolling_speeds(mur, "viscous_resistance", 10000, 40000);
    check_close("viscous rolling resistance: v(0.5 s) / v(0.1 s)", v2 / v1,
                std::exp(-5.0 / 7.0 * mur * g * (t2 - t1)), 0.01);
  }
  return report();
}
