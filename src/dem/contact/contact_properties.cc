#include <eunoe/dem/contact/contact_properties.h>

#include <cmath>
#include <iomanip>
#include <sstream>

namespace eunoe::dem
{
namespace
{
double harmonic(double a, double b)
{
  return (a + b) > 0 ? 2 * a * b / (a + b) : 0.0;
}
} // namespace

PairProperties ContactPropertyTable::combine(const Material &a, const Material &b)
{
  PairProperties p;
  p.young_eff = 1.0 / ((1 - a.poisson_ratio * a.poisson_ratio) / a.young_modulus +
                       (1 - b.poisson_ratio * b.poisson_ratio) / b.young_modulus);
  p.shear_eff = 1.0 / (2 * (2 - a.poisson_ratio) * (1 + a.poisson_ratio) / a.young_modulus +
                       2 * (2 - b.poisson_ratio) * (1 + b.poisson_ratio) / b.young_modulus);
  p.restitution = harmonic(a.restitution, b.restitution);
  p.friction = harmonic(a.friction, b.friction);
  p.rolling_friction = harmonic(a.rolling_friction, b.rolling_friction);
  const double le = std::log(p.restitution);
  p.beta = p.restitution >= 1.0 ? 0.0 : le / std::sqrt(le * le + M_PI * M_PI);
  p.damp_n = -2.0 * std::sqrt(5.0 / 6.0) * p.beta * std::sqrt(2.0 * p.young_eff);
  p.damp_t = -2.0 * std::sqrt(5.0 / 6.0) * p.beta * std::sqrt(8.0 * p.shear_eff);
  return p;
}

ContactPropertyTable::ContactPropertyTable(const LagrangianPhysicalProperties &props)
    : n_types(props.types.size()), stride(props.types.size() + 1)
{
  table.resize(stride * stride);
  for (unsigned int a = 0; a <= n_types; ++a)
    for (unsigned int b = 0; b <= n_types; ++b)
    {
      const Material &ma = a < n_types ? props.types[a].material : props.wall;
      const Material &mb = b < n_types ? props.types[b].material : props.wall;
      table[a * stride + b] = combine(ma, mb);
    }
}

std::string ContactPropertyTable::describe() const
{
  std::ostringstream os;
  os << "Contact pairs (e, mu_s, mu_r combined by harmonic mean 2ab/(a+b)):\n";
  for (unsigned int a = 0; a < n_types; ++a)
    for (unsigned int b = a; b <= n_types; ++b)
    {
      const auto &p = table[a * stride + b];
      os << "  type " << a << " - "
         << (b == n_types ? std::string("wall") : "type " + std::to_string(b))
         << ": Y* = " << std::setprecision(4) << p.young_eff << " Pa, G* = " << p.shear_eff
         << " Pa, e = " << p.restitution << ", beta = " << p.beta
         << ", mu_s = " << p.friction << ", mu_r = " << p.rolling_friction << "\n";
    }
  return os.str();
}
} // namespace eunoe::dem
