// Richardson-Zaki (thesis Eq. 5.1-5.4): n from Khan-Richardson for each Table 5.1
// particle against hand values, k of Eq. 5.4, and eps(U = U_0) = 1 with k = 1.
// Hand computation, water at 30 C (Eq. D.8-D.9): rho_f = 995.8673 kg/m3,
// mu = 8.026573e-4 Pa s; Ar = 9.81 d^3 rho_f (rho_p - rho_f) / mu^2;
// c = 0.043 Ar^0.57; n = (4.8 + 2.4 c) / (1 + c); k = 1 - 1.15 (d / 0.1)^0.6.
//   particle   d^3 (m3)      rho_p-rho_f  Ar            Ar^0.57    c          n        k
//   ABS        2.106449e-7   827.1327     2.642021e6    4576.186   196.7760   2.412135
//   0.788452 Al 6.37    2.584749e-7   2577.1327    1.010102e7    9828.522
//   422.6264   2.405665 0.779615 Al 3.09    2.950363e-8   2590.1327    1.158798e6 2860.779
//   123.0135   2.419353 0.857218 Porcelain  2.303464e-7   1411.1327    4.929008e6 6529.394
//   280.7640   2.408518 0.784635 Alg 4.76   1.078502e-7   37.1327      6.072779e4 532.7591
//   22.90864   2.500382 0.814962 Alg 3.48   4.214419e-8   27.1327      1.733967e4 260.7674
//   11.21300   2.596512 0.846664 Alg 2.66   1.882110e-8   33.1327      9.456095e3 184.5677
//   7.936412   2.668564 0.869495
// e.g. ABS: n = (4.8 + 2.4 * 196.7760) / 197.7760 = 477.0624 / 197.7760 = 2.412135.
#include <eunoe/closures/bed_expansion/richardson_zaki.h>
#include <eunoe/closures/fluid_properties/water.h>

#include "../closures/check.h"
#include "thesis_tables.h"

#include <string>

using eunoe_test::check_relative;

int main()
{
  using namespace eunoe::closures;
  const double rho = water_density(30.0), mu = water_viscosity(30.0);
  check_relative("water density at 30 C (Eq. D.8)", rho, 995.8673081, 1e-9);
  check_relative("water viscosity at 30 C (Eq. D.9)", mu, 8.026572637e-4, 1e-9);
  const double ar_hand[] = {2.642021e6, 1.010102e7, 1.158798e6, 4.929008e6,
                            6.072779e4, 1.733967e4, 9.456095e3};
  const double n_hand[] = {2.412135, 2.405665, 2.419353, 2.408518,
                           2.500382, 2.596512, 2.668564};
  const double k_hand[] = {0.788452, 0.779615, 0.857218, 0.784635,
                           0.814962, 0.846664, 0.869495};
  const auto &table = eunoe_test::table_5_1();
  for (unsigned int i = 0; i < table.size(); ++i)
  {
    const auto &t = table[i];
    const double ar = archimedes_number(t.d, t.rho_p, rho, mu, 9.81);
    const double n = khan_richardson_exponent(ar);
    const double k = khan_richardson_wall_factor(t.d, eunoe_test::column_diameter);
    const std::string name = t.name;
    check_relative(name + ": Ar (Eq. 5.3)", ar, ar_hand[i], 1e-6);
    check_relative(name + ": n (Khan-Richardson, Eq. 5.2)", n, n_hand[i], 1e-6);
    check_relative(name + ": k (Eq. 5.4)", k, k_hand[i], 1e-5);
    check_relative(name + ": eps(U = U_0, k = 1) = 1",
                   richardson_zaki_voidage(t.u0, t.u0, n, 1.0), 1.0, 1e-15);
    check_relative(name + ": eps(U = k U_0, k) = 1",
                   richardson_zaki_voidage(k * t.u0, t.u0, n, k), 1.0, 1e-15);
  }
  // The Stokes and Newton limits of Eq. 5.2: n -> 4.8 as Ar -> 0 and n -> 2.4 as Ar -> inf.
  check_relative("n(Ar = 1e-8) -> 4.8 (Stokes)", khan_richardson_exponent(1e-8), 4.8, 1e-5);
  check_relative("n(Ar = 1e14) -> 2.4 (Newton)", khan_richardson_exponent(1e14), 2.4, 1e-5);
  std::printf("%d failure(s)\n", eunoe_test::failures);
  return eunoe_test::failures;
}
