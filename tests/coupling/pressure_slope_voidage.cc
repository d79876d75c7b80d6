// The pressure-slope voidage (thesis Eq. 6.37, Appendix C.2 fit;
// include/eunoe/coupling/postprocessing/pressure_slope_voidage.h) on analytic profiles.
// A homogeneous bed of voidage eps between its bottom h = 0 and its top H carries
// -dp/dh = (1 - eps) (rho_p - rho_f) g; below the bottom (under a floating wall) and in the
// freeboard the pressure is flat. The stations are exact slab averages of that profile,
// as the fluid's axial stations are (slabs of equal thickness). Asserted:
// - bed on a floating wall inside a slab, 40 stations: the fit uses only the slabs
//   entirely in the bed below 0.9 of the analytic drop, and gives eps to round-off;
// - the same column upside down (height against the axis): the same eps;
// - a bed that carries only 80 % of its weight (the rest at rest on the bottom): the
//   profile never reaches 0.9 of the analytic drop, the fit says so and is cut at 0.9
//   of its own largest drop, and still gives the slope's eps;
// - the slab cut by the bottom left in would bias the slope (it is not on the line): the
//   same profile with the bottom taken a slab lower shows the bias the rule avoids;
// - fewer than 2 stations below the threshold: NaN, no exception.
#include <eunoe/coupling/postprocessing/pressure_slope_voidage.h>

#include <cmath>
#include <cstdio>
#include <utility>
#include <vector>

using eunoe::coupling::PressureSlopeFit;
using eunoe::coupling::PressureSlopeVoidage;

namespace
{
bool check(const char *what, double value, double limit)
{
  const bool ok = std::isfinite(value) && value <= limit;
  std::printf("%-70s %.3e (limit %.1e) %s\n", what, value, limit, ok ? "ok" : "FAILED");
  return ok;
}

/// -Delta p(h) of the bed: S h in [0, H], S H above, 0 below; its integral from 0.
double drop_integral(double h, double S, double H)
{
  if (h <= 0)
    return 0;
  if (h <= H)
    return 0.5 * S * h * h;
  return 0.5 * S * H * H + S * H * (h - H);
}

/// Stations of n slabs between axial positions a and b; the bed's bottom at axial
/// position x0, its height growing along `up` (+1 / -1). The pressure is p0 - drop.
std::vector<std::pair<double, double>> profile(double a, double b, unsigned int n,
                                               double x0, int up, double S, double H)
{
  std::vector<std::pair<double, double>> out;
  const double dx = (b - a) / n, p0 = 500;
  for (unsigned int k = 0; k < n; ++k)
  {
    const double lo = a + k * dx, hi = lo + dx;
    const double h1 = up * (lo - x0), h2 = up * (hi - x0);
    const double mean =
        (drop_integral(std::max(h1, h2), S, H) - drop_integral(std::min(h1, h2), S, H)) /
        dx;
    out.emplace_back(lo + 0.5 * dx, p0 - mean);
  }
  return out;
}
} // namespace

int main()
{
  const double rho_p = 3585.9, rho_f = 996.78, g = 9.81, eps = 0.62;
  const double w = (rho_p - rho_f) * g, S = (1 - eps) * w;
  const double H = 0.09, bottom = 0.0213; // inside the 6th slab of 4 mm
  const double analytic = S * H;          // the whole buoyant weight carried
  const PressureSlopeVoidage estimator;
  bool ok = true;

  const auto up = profile(0, 0.16, 40, bottom, +1, S, H);
  const PressureSlopeFit f = estimator.fit_profile(up, bottom, +1, analytic, w);
  std::printf("floating wall: eps %.15f, %u stations, reached %d, threshold %.3f Pa\n",
              f.voidage, f.n_points, f.reached, f.threshold);
  ok &=
      check("bed on a floating wall: |eps - eps_exact|", std::abs(f.voidage - eps), 1e-12);
  ok &= check("reached 0.9 of the analytic drop (0 = yes)", f.reached ? 0.0 : 1.0, 0.0);
  // Slabs entirely above the bottom whose centre lies below 0.9 H: 0.024 .. 0.104 m, 20
  // slabs; the next one (centre 0.0847 m above the bottom) reaches 0.9 and ends the fit.
  ok &= check("stations fitted: |n - 20|", std::abs(double(f.n_points) - 20), 0);

  const auto down = profile(-0.16, 0, 40, -bottom, -1, S, H);
  const PressureSlopeFit fd = estimator.fit_profile(down, -bottom, -1, analytic, w);
  ok &= check("upside down: |eps - eps_exact|", std::abs(fd.voidage - eps), 1e-12);

  // 80 % of the weight on the fluid: the bed's line is S' = 0.8 S over H.
  const double part = 0.8 * S;
  const auto rest = profile(0, 0.16, 40, bottom, +1, part, H);
  const PressureSlopeFit fr = estimator.fit_profile(rest, bottom, +1, analytic, w);
  std::printf("bed partly at rest: eps %.15f (slope's %.15f), reached %d, threshold %.3f "
              "Pa (0.9 of its largest drop %.3f Pa)\n",
              fr.voidage, 1 - part / w, fr.reached, fr.threshold, 0.9 * part * H);
  ok &= check("bed partly at rest: not reached (0 = not)", fr.reached ? 1.0 : 0.0, 0.0);
  ok &= check("bed partly at rest: |threshold - 0.9 max drop| / threshold",
              std::abs(fr.threshold - 0.9 * part * H) / fr.threshold, 1e-12);
  ok &= check("bed partly at rest: |eps - (1 - S'/w)|",
              std::abs(fr.voidage - (1 - part / w)), 1e-12);

  // The bottom taken 4 mm lower: the slab the real bottom cuts is fitted and pulls the
  // line's slope down (eps up): the rule of whole slabs is what keeps the fit exact.
  const PressureSlopeFit fb = estimator.fit_profile(up, bottom - 0.004, +1, analytic, w);
  std::printf("bottom a slab too low: eps %.6f\n", fb.voidage);
  ok &= check("the cut slab biases the fit: 1e-4 / |eps - eps_exact|",
              1e-4 / std::abs(fb.voidage - eps), 1.0);

  // A 6 mm bed seen by 4 mm slabs: one station below the threshold, no line to fit.
  const auto thin = profile(0, 0.16, 40, bottom, +1, S, 0.006);
  const PressureSlopeFit ft = estimator.fit_profile(thin, bottom, +1, S * 0.006, w);
  ok &= check("one station on the line: voidage is NaN (0 = yes)",
              std::isnan(ft.voidage) ? 0.0 : 1.0, 0.0);
  return ok ? 0 : 1;
}
