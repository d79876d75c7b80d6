// The end-of-run summary of eunoe-fluid-particles (include/eunoe/coupling/postprocessing/
// run_summary.h) on a synthetic pseudo-steady bed. Fluid steps of 1 ms from t = 1 ms to
// 2 s; over the run the pressure drop rises to the weight W and then oscillates about it:
//   dp(t) = W (1 - exp(-t / 0.05 s)) + a sin(2 pi t / 0.1 s),
// and the bed height is H + b sin(2 pi t / 0.1 s). Asserted:
// - the window is the last quarter of the run's simulated time, 1.5-2 s (500 steps);
// - the means over it are W and H to the start-up's exp(-30) and round-off (the window
//   holds 5 whole periods), the standard deviations a / sqrt(2) and b / sqrt(2) within
//   the discrete sampling's 0.2 %;
// - the voidage from the height is 1 - V / (A H) to the sampling's 1e-7, and the
// pressure-slope
//   voidage is the mean of the finite fits (NaN fits, a profile too short to fit, are
//   left out).
#include <eunoe/coupling/cfd_dem_solver.h>
#include <eunoe/coupling/postprocessing/run_summary.h>

#include <cmath>
#include <cstdio>
#include <iostream>

using eunoe::coupling::BedState;
using eunoe::coupling::RunSummary;

namespace
{
bool check(const char *what, double value, double expected, double tolerance)
{
  const double err = std::abs(value - expected);
  const bool ok = std::isfinite(value) && err <= tolerance;
  std::printf("%-58s %.10g (expected %.10g, |error| %.2e, limit %.1e) %s\n", what, value,
              expected, err, tolerance, ok ? "ok" : "FAILED");
  return ok;
}
} // namespace

int main()
{
  const double A = 1.1313708e-3, W = 1040.5, H = 0.12, a = 9.0, b = 0.002, V = 4.6344e-5;
  const double eps_slope = 0.68;
  RunSummary summary(A);
  for (unsigned int k = 1; k <= 2000; ++k)
  {
    const double t = 1e-3 * k;
    const double phase = std::sin(2 * M_PI * t / 0.1);
    BedState bed;
    bed.pressure_drop = W * (1 - std::exp(-t / 0.05)) + a * phase;
    bed.analytic_drop = W;
    bed.height = H + b * phase;
    bed.solid_volume = V;
    // every other fit fails (NaN): the mean must skip it
    bed.slope.voidage = k % 2 ? eps_slope : std::nan("");
    // collision statistics: a coordination number that falls linearly, 1 wall contact
    // in 10 particles; the window's mean is the value at its middle, 1.75 s
    bed.contacts_per_particle = 4.0 - t;
    bed.wall_contacts_per_particle = 0.1;
    summary.add(t, bed);
  }
  const RunSummary::Window w = summary.last_quarter();
  bool ok = true;
  ok &= check("window start (s)", w.start, 1.5, 1e-12);
  ok &= check("window end (s)", w.end, 2.0, 1e-12);
  ok &= check("rows in the window", w.rows, 501, 0);
  // 501 rows: 1.5 s to 2 s inclusive; the extra endpoint adds one sample of the sine at
  // a zero, so the mean is still exact.
  ok &= check("mean pressure drop (Pa)", w.dp_mean, W, 1e-9 * W);
  ok &=
      check("std pressure drop / (a / sqrt 2)", w.dp_std / (a / std::sqrt(2.0)), 1.0, 2e-3);
  ok &= check("weight per area (Pa)", w.weight_per_area, W, 1e-12 * W);
  ok &= check("mean bed height (m)", w.height_mean, H, 1e-12);
  ok &= check("std bed height / (b / sqrt 2)", w.height_std / (b / std::sqrt(2.0)), 1.0,
              2e-3);
  // the mean over whole periods of 1 - V / (A (H + b sin)) is 1 - V / (A H) / sqrt(1 -
  // x^2), x = b / H (the mean of 1 / (1 + x sin))
  const double eps_h = 1 - V / (A * H) / std::sqrt(1 - (b / H) * (b / H));
  // (to the sampling of 501 points, the window's two ends included: 1e-7)
  ok &= check("voidage from the height", w.voidage_height, eps_h, 1e-6);
  ok &=
      check("pressure-slope voidage (finite fits only)", w.voidage_slope, eps_slope, 1e-14);
  ok &= check("contacts per particle (mean of a linear trend)", w.contacts_per_particle,
              4.0 - 1.75, 1e-12);
  ok &= check("wall contacts per particle", w.wall_contacts_per_particle, 0.1, 1e-15);
  summary.print(std::cout, {"output/case.pvd"});
  RunSummary empty(A);
  ok &= check("no rows: an empty window", empty.last_quarter().rows, 0, 0);
  std::printf("%s\n", ok ? "PASSED" : "FAILED");
  return ok ? 0 : 1;
}
