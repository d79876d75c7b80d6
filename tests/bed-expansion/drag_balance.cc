// The drag-balance method (MODELS.md form, which corrects thesis Eq. 5.6) for every
// Table 5.1 particle over its Table 5.2 flow-rate range, water at 30 C, column 0.10 m:
//  - eps rises with U (strictly for rong, difelice and beetstra; Gidaspow's jump at
//    eps = 0.8 holds eps at 0.8 over a range of U) and lies in (0.35, 1);
//  - eps -> 1 as U -> the terminal velocity that the same law gives, and the bed washes
//    out just above it;
//  - with Rong, eps lies within 0.05 of Richardson-Zaki (n of Eq. 5.2, k of Eq. 5.4, the
//    measured U_0 of Table 5.1) at every flow rate; the largest deviation is printed.
#include <eunoe/closures/bed_expansion/drag_balance.h>
#include <eunoe/closures/bed_expansion/richardson_zaki.h>
#include <eunoe/closures/drag/drag_model.h>
#include <eunoe/closures/fluid_properties/water.h>

#include "../closures/check.h"
#include "thesis_tables.h"

#include <cmath>
#include <string>

using eunoe_test::check_true;

int main()
{
  using namespace eunoe::closures;
  FluidParticlePair p;
  p.rho_f = water_density(eunoe_test::water_temperature);
  p.mu = water_viscosity(eunoe_test::water_temperature);
  const double dc = eunoe_test::column_diameter;
  for (const auto &t : eunoe_test::table_5_1())
  {
    p.d = t.d;
    p.rho_p = t.rho_p;
    const double n =
        khan_richardson_exponent(archimedes_number(p.d, p.rho_p, p.rho_f, p.mu, p.g));
    const double k = khan_richardson_wall_factor(p.d, dc);
    const std::string name = t.name;
    for (const char *law : {"rong", "difelice", "beetstra", "gidaspow"})
    {
      const auto drag = create_drag_model(law);
      const bool strict = std::string(law) != "gidaspow";
      double previous = 0, lowest = 1, highest = 0, max_rz = 0;
      bool rising = true, fluidized = true;
      for (const double q : t.flow_rates())
      {
        const double u = superficial_velocity_from_flow_rate(q, dc);
        const DragBalanceResult r = drag_balance_voidage(*drag, p, u);
        fluidized = fluidized && r.status == DragBalanceResult::Status::fluidized;
        rising = rising && (strict ? r.eps > previous : r.eps >= previous);
        previous = r.eps;
        lowest = std::min(lowest, r.eps);
        highest = std::max(highest, r.eps);
        max_rz = std::max(max_rz, std::abs(r.eps - richardson_zaki_voidage(u, t.u0, n, k)));
      }
      const std::string tag = name + " / " + law + ": ";
      check_true(tag + "eps " + std::to_string(lowest) + " .. " + std::to_string(highest) +
                     (strict ? ", rising" : ", non-decreasing") + " with U, in (0.35, 1)",
                 fluidized && rising && lowest > 0.35 && highest < 1.0);
      if (std::string(law) == "rong")
        check_true(tag + "max |eps - eps_RZ(k Eq. 5.4)| = " + std::to_string(max_rz) +
                       " < 0.05",
                   max_rz < 0.05);
      // Towards the law's own terminal velocity.
      const double ut = terminal_velocity(*drag, p);
      double e_prev = 0;
      bool towards_one = true;
      for (const double f : {0.5, 0.9, 0.99, 0.999})
      {
        const double e = drag_balance_voidage(*drag, p, f * ut).eps;
        towards_one = towards_one && e > e_prev;
        e_prev = e;
      }
      const double e_near = drag_balance_voidage(*drag, p, (1 - 1e-6) * ut).eps;
      const auto above = drag_balance_voidage(*drag, p, 1.001 * ut).status;
      check_true(tag + "U_t = " + std::to_string(ut) + " m/s; eps(0.999999 U_t) = " +
                     std::to_string(e_near) + " -> 1, washed out at 1.001 U_t",
                 towards_one && e_near > 0.999 && e_near < 1.0 &&
                     above == DragBalanceResult::Status::washed_out);
    }
  }
  // The slope of the Di Felice balance, d ln U / d ln eps, against implicit
  // differentiation of 1/8 rho U^2 C_D0(Re) pi d^2 eps^-chi(Re) = eps W, Re = rho U d / mu:
  //   n_eff = (1 + chi) / (2 + dln C_D0/dln Re - (dchi/dln Re) ln eps),
  //   dln C_D0/dln Re = -(4.8 Re^-1/2) / (0.63 + 4.8 Re^-1/2),
  //   dchi/dln Re = -0.65 x exp(-x^2/2) / ln 10, x = 1.5 - log10 Re.
  // With C_D0 and chi frozen (Newton regime) this is Richardson-Zaki's n = (chi + 1)/2
  // (MODELS.md). Checked for the 6.37 mm alumina at U = 0.1 m/s (Re ~ 790), where the
  // C_D0 term lowers the slope's denominator by 0.2.
  {
    const auto &t = eunoe_test::table_5_1()[1];
    p.d = t.d;
    p.rho_p = t.rho_p;
    const auto df = create_drag_model("difelice");
    const double u1 = 0.1 / 1.0005, u2 = 0.1 * 1.0005;
    const double e1 = drag_balance_voidage(*df, p, u1).eps;
    const double e2 = drag_balance_voidage(*df, p, u2).eps;
    const double slope = std::log(u2 / u1) / std::log(e2 / e1);
    const double eps = drag_balance_voidage(*df, p, 0.1).eps;
    const double re = p.rho_f * 0.1 * p.d / p.mu;
    const double x = 1.5 - std::log10(re), g = std::exp(-0.5 * x * x);
    const double chi = 3.7 - 0.65 * g;
    const double a = 4.8 / std::sqrt(re);
    const double dlncd = -a / (0.63 + a);
    const double dchi = -0.65 * x * g / std::log(10.0);
    const double n_eff = (1 + chi) / (2 + dlncd - dchi * std::log(eps));
    check_true("Di Felice balance: d ln U / d ln eps = " + std::to_string(slope) +
                   " vs implicit derivative " + std::to_string(n_eff) +
                   " (frozen C_D0: (chi + 1)/2 = " + std::to_string(0.5 * (chi + 1)) + ")",
               std::abs(slope - n_eff) < 1e-3 * n_eff);
  }
  std::printf("%d failure(s)\n", eunoe_test::failures);
  return eunoe_test::failures;
}
