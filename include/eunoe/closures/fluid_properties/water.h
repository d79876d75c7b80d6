#pragma once
// Water at a temperature, thesis Appendix D (DDBST correlations), T in degrees Celsius,
// converted with T + 273 as printed there:
//   rho_l = 0.14395 / 0.0112^(1 + (1 - (T+273)/649.727)^0.05107)   kg/m3   (Eq. D.8)
//   mu_l  = 0.001 exp(-3.7188 + 578.919 / ((T+273) - 137.546))        Pa s    (Eq. D.9)
// D.8 is printed as 0.14395 * 0.0112^[-1 + ...]: the sign belongs to the whole exponent
// (DIPPR form 105); D.9 is printed as "rho_l" but is the viscosity. Valid for liquid
// water, about 0-100 C.

namespace eunoe::closures
{
/// Density of liquid water (kg/m3) at @p celsius, Eq. D.8.
double water_density(double celsius);
/// Dynamic viscosity of liquid water (Pa s) at @p celsius, Eq. D.9.
double water_viscosity(double celsius);
} // namespace eunoe::closures
