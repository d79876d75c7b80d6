#include <eunoe/closures/bed_expansion/richardson_zaki.h>

#include <cmath>

namespace eunoe::closures
{
double archimedes_number(const double d, const double rho_p, const double rho_f,
                         const double mu, const double g)
{
  return g * d * d * d * rho_f * (rho_p - rho_f) / (mu * mu);
}

double khan_richardson_exponent(const double archimedes)
{
  const double c = 0.043 * std::pow(archimedes, 0.57);
  return (4.8 + 2.4 * c) / (1.0 + c);
}

double khan_richardson_wall_factor(const double d, const double column_diameter)
{
  return 1.0 - 1.15 * std::pow(d / column_diameter, 0.6);
}

double richardson_zaki_voidage(const double superficial_velocity,
                               const double terminal_velocity, const double n,
                               const double k)
{
  return std::pow(superficial_velocity / (k * terminal_velocity), 1.0 / n);
}
} // namespace eunoe::closures
