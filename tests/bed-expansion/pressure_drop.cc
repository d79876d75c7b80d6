// Fluidized-bed pressure drop, thesis Eq. 6.35, -dp = M_p (rho_p - rho_f) g / (rho_p A),
// from the inputs of Tables 6.2 and 6.4 (water 996.78 kg/m3, column 0.10 m, g = 9.81):
//   alumina  4.0 kg, 3586 kg/m3: 4.0 * 2589.22 * 9.81 / (3586 * 7.853982e-3) = 3607.5 Pa
//   alginate 1.1 kg, 1029 kg/m3: 1.1 * 32.22 * 9.81 / (1029 * 7.853982e-3) = 43.02 Pa
// The thesis prints 3608.55 Pa and 41.64 Pa; the latter is 3 % below its own inputs.
#include <eunoe/closures/bed_expansion/drag_balance.h>

#include "../closures/check.h"

using eunoe_test::check_relative;

int main()
{
  using namespace eunoe::closures;
  const double alumina = fluidized_bed_pressure_drop(4.0, 3586, 996.78, 9.81, 0.10);
  const double alginate = fluidized_bed_pressure_drop(1.1, 1029, 996.78, 9.81, 0.10);
  std::printf("alumina  -dp = %.2f Pa (thesis prints 3608.55 Pa: %+.2f %%)\n", alumina,
              100 * (alumina - 3608.55) / 3608.55);
  std::printf("alginate -dp = %.2f Pa (thesis prints 41.64 Pa: %+.2f %%)\n", alginate,
              100 * (alginate - 41.64) / 41.64);
  check_relative("alumina bed pressure drop (Eq. 6.35)", alumina, 3607.0, 5e-3);
  check_relative("alginate bed pressure drop (Eq. 6.35)", alginate, 43.0, 5e-3);
  // Bed height and voidage are one relation (Eq. 5.5): eps = 0.6 for alumina gives
  // H = M / (rho_p A (1 - eps)) = 4 / (3586 * 7.853982e-3 * 0.4) = 0.35506 m.
  check_relative("alumina bed height at eps = 0.6 (Eq. 5.5)",
                 bed_height(4.0, 3586, 0.1, 0.6), 4.0 / (3586 * 7.853981634e-3 * 0.4),
                 1e-9);
  std::printf("%d failure(s)\n", eunoe_test::failures);
  return eunoe_test::failures;
}
