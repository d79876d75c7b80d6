// Terminal velocity of each Table 5.1 particle predicted from its d and rho_p by the
// Dalla Valle law (water at 30 C, thesis Eq. D.8-D.9), against the measured U_0. The
// deviation is printed for all seven and must be below 15 % for the four rigid ones.
// The prediction must also balance drag and buoyant weight (residual < 1e-9).
#include <eunoe/closures/bed_expansion/drag_balance.h>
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
  const auto dv = create_drag_model("dallavalle");
  FluidParticlePair p;
  p.rho_f = water_density(eunoe_test::water_temperature);
  p.mu = water_viscosity(eunoe_test::water_temperature);
  for (const auto &t : eunoe_test::table_5_1())
  {
    p.d = t.d;
    p.rho_p = t.rho_p;
    const double u = terminal_velocity(*dv, p);
    const double dev = (u - t.u0) / t.u0;
    const double residual =
        std::abs(dv->force(1.0, u, p.d, p.rho_f, p.mu) - p.buoyant_weight()) /
        p.buoyant_weight();
    std::printf(
        "%-20s measured U_0 = %.4f m/s, Dalla Valle %.4f m/s, deviation %+6.1f %%%s\n",
        t.name, t.u0, u, 100 * dev, t.rigid ? "" : " (soft alginate: not asserted)");
    check_true(std::string(t.name) + ": drag = buoyant weight at U_t (residual " +
                   std::to_string(residual) + ")",
               residual < 1e-9);
    if (t.rigid)
      check_true(std::string(t.name) + ": |deviation| " +
                     std::to_string(100 * std::abs(dev)) + " % < 15 %",
                 std::abs(dev) < 0.15);
  }
  std::printf("%d failure(s)\n", eunoe_test::failures);
  return eunoe_test::failures;
}
