#include <eunoe/closures/bed_expansion/drag_balance.h>
#include <eunoe/closures/drag/particle_reynolds.h>

#include <cmath>

namespace eunoe::closures
{
double FluidParticlePair::buoyant_weight() const
{
  return sphere_volume(d) * (rho_p - rho_f) * g;
}

DragBalanceResult drag_balance_voidage(const DragModel &drag, const FluidParticlePair &p,
                                       const double u, const double eps_min)
{
  const double w = p.buoyant_weight();
  // Excess of drag over the share eps of the buoyant weight that drag carries.
  auto excess = [&](const double eps)
  { return drag.beta(eps, u / eps, p.d, p.rho_f, p.mu) * u / eps - eps * w; };
  DragBalanceResult r;
  if (excess(1.0) >= 0.0)
  {
    r.status = DragBalanceResult::Status::washed_out;
    r.eps = 1.0;
    return r;
  }
  if (excess(eps_min) <= 0.0)
  {
    r.status = DragBalanceResult::Status::packed;
    r.eps = eps_min;
    return r;
  }
  // Drag falls as eps rises at fixed U (all five laws): bisection keeps the sign change.
  double lo = eps_min, hi = 1.0;
  while (hi - lo > 1e-13)
  {
    const double mid = 0.5 * (lo + hi);
    (excess(mid) > 0.0 ? lo : hi) = mid;
  }
  r.eps = 0.5 * (lo + hi);
  return r;
}

double terminal_velocity(const DragModel &drag, const FluidParticlePair &p)
{
  const double w = p.buoyant_weight();
  // Bisection in log U between 1 um/s and 100 m/s: the drag of a single sphere rises
  // monotonically with its speed.
  double lo = std::log(1e-6), hi = std::log(100.0);
  for (int it = 0; it < 200 && hi - lo > 1e-14; ++it)
  {
    const double mid = 0.5 * (lo + hi);
    const double u = std::exp(mid);
    (drag.force(1.0, u, p.d, p.rho_f, p.mu) < w ? lo : hi) = mid;
  }
  return std::exp(0.5 * (lo + hi));
}

double minimum_fluidization_velocity(const FluidParticlePair &p, const double eps_mf)
{
  const double ar = p.g * p.d * p.d * p.d * p.rho_f * (p.rho_p - p.rho_f) / (p.mu * p.mu);
  const double e3 = eps_mf * eps_mf * eps_mf;
  const double a = 1.75 / e3, b = 150.0 * (1.0 - eps_mf) / e3;
  // a Re^2 + b Re - Ar = 0, positive root written without cancellation.
  const double re = 2.0 * ar / (b + std::sqrt(b * b + 4.0 * a * ar));
  return re * p.mu / (p.rho_f * p.d);
}

double fluidized_bed_pressure_drop(const double bed_mass, const double rho_p,
                                   const double rho_f, const double g,
                                   const double column_diameter)
{
  const double area = 0.25 * M_PI * column_diameter * column_diameter;
  return bed_mass * (rho_p - rho_f) * g / (rho_p * area);
}

double bed_height(const double bed_mass, const double rho_p, const double column_diameter,
                  const double eps)
{
  const double area = 0.25 * M_PI * column_diameter * column_diameter;
  return bed_mass / (rho_p * area * (1.0 - eps));
}

double superficial_velocity_from_flow_rate(const double litres_per_minute,
                                           const double column_diameter)
{
  const double area = 0.25 * M_PI * column_diameter * column_diameter;
  return litres_per_minute * 1e-3 / 60.0 / area;
}
} // namespace eunoe::closures
