#include <eunoe/dem/integration/integrator.h>

#include <algorithm>
#include <stdexcept>

namespace eunoe::dem
{
namespace
{
/// Particle k's kick by @p h (v += h F / m, omega += h T / I).
inline void kick_one(ParticleStorage &p, const unsigned int k, const double h)
{
  const double a = h * p.inv_mass[k], b = h * p.inv_inertia[k];
  p.v[k].x += a * p.force[k].x;
  p.v[k].y += a * p.force[k].y;
  p.v[k].z += a * p.force[k].z;
  p.omega[k].x += b * p.torque[k].x;
  p.omega[k].y += b * p.torque[k].y;
  p.omega[k].z += b * p.torque[k].z;
}

/// Particle k's drift by @p dt; returns its squared displacement since the last build.
inline double drift_one(ParticleStorage &p, const unsigned int k, const double dt)
{
  p.x[k].x += dt * p.v[k].x;
  p.x[k].y += dt * p.v[k].y;
  p.x[k].z += dt * p.v[k].z;
  return norm2(p.x[k] - p.x_at_build[k]);
}
} // namespace

double VelocityVerlet::before_forces(ParticleStorage &p, double dt) const
{
  // Half kick then drift, particle by particle (the same arithmetic as two passes).
  double moved2 = 0;
  for (unsigned int k = 0; k < p.n_owned; ++k)
  {
    kick_one(p, k, 0.5 * dt);
    moved2 = std::max(moved2, drift_one(p, k, dt));
  }
  return moved2;
}

void VelocityVerlet::after_forces(ParticleStorage &p, double dt) const
{
  for (unsigned int k = 0; k < p.n_owned; ++k)
    kick_one(p, k, 0.5 * dt);
}

double ExplicitEuler::before_forces(ParticleStorage &p, double dt) const
{
  // x += dt v(t), then v += dt a(t), particle by particle.
  double moved2 = 0;
  for (unsigned int k = 0; k < p.n_owned; ++k)
  {
    moved2 = std::max(moved2, drift_one(p, k, dt));
    kick_one(p, k, dt);
  }
  return moved2;
}

std::unique_ptr<Integrator> create_integrator(const std::string &name)
{
  if (name == "velocity_verlet")
    return std::make_unique<VelocityVerlet>();
  if (name == "explicit_euler")
    return std::make_unique<ExplicitEuler>();
  throw std::invalid_argument("unknown integration method '" + name + "'");
}
} // namespace eunoe::dem
