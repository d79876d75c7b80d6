// Water density and viscosity of thesis Eq. D.8-D.9 against the IAPWS reference values
// (IAPWS-95 density, IAPWS 2008 viscosity, at 0.1 MPa; as tabulated in the CRC Handbook):
// within 1 % from 10 to 60 C (the DDBST fits are coarse near 10 C), and within 0.05 % in
// density at the 30 C of the thesis's experiments.
#include <eunoe/closures/fluid_properties/water.h>

#include "check.h"

#include <string>

using eunoe_test::check_relative;

int main()
{
  using namespace eunoe::closures;
  struct Ref
  {
    double t, rho, mu;
  };
  const Ref refs[] = {{10, 999.70, 1.3059e-3},
                      {20, 998.21, 1.0016e-3},
                      {30, 995.65, 0.7972e-3},
                      {40, 992.22, 0.6527e-3},
                      {60, 983.20, 0.4665e-3}};
  for (const Ref &r : refs)
  {
    const std::string t = std::to_string(int(r.t)) + " C";
    check_relative("water density at " + t + " (Eq. D.8)", water_density(r.t), r.rho, 0.01);
    check_relative("water viscosity at " + t + " (Eq. D.9)", water_viscosity(r.t), r.mu,
                   0.01);
  }
  check_relative("water density at 30 C (Eq. D.8), tight", water_density(30.0), 995.65,
                 5e-4);
  std::printf("%d failure(s)\n", eunoe_test::failures);
  return eunoe_test::failures;
}
