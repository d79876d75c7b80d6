#include <eunoe/closures/fluid_properties/water.h>

#include <cmath>

namespace eunoe::closures
{
double water_density(const double celsius)
{
  const double t = celsius + 273.0;
  return 0.14395 / std::pow(0.0112, 1.0 + std::pow(1.0 - t / 649.727, 0.05107));
}

double water_viscosity(const double celsius)
{
  const double t = celsius + 273.0;
  return 0.001 * std::exp(-3.7188 + 578.919 / (t - 137.546));
}
} // namespace eunoe::closures
