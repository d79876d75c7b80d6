#include <eunoe/dem/integration/integrator.h>

#include <stdexcept>

namespace eunoe::dem
{
namespace
{
inline void kick(ParticleStorage &p, double h)
{
  for (unsigned int k = 0; k < p.n_owned; ++k)
  {
    const double a = h * p.inv_mass[k], b = h * p.inv_inertia[k];
    p.v[k].x += a * p.force[k].x;
    p.v[k].y += a * p.force[k].y;
    p.v[k].z += a * p.force[k].z;
    p.omega[k].x += b * p.torque[k].x;
    p.omega[k].y += b * p.torque[k].y;
    p.omega[k].z += b * p.torque[k].z;
  }
}
inline void drift(ParticleStorage &p, double dt)
{
  for (unsigned int k = 0; k < p.n_owned; ++k)
  {
    p.x[k].x += dt * p.v[k].x;
    p.x[k].y += dt * p.v[k].y;
    p.x[k].z += dt * p.v[k].z;
  }
}
} // namespace

void VelocityVerlet::before_forces(ParticleStorage &p, double dt) const
{
  kick(p, 0.5 * dt);
  drift(p, dt);
}

void VelocityVerlet::after_forces(ParticleStorage &p, double dt) const
{
  kick(p, 0.5 * dt);
}

void ExplicitEuler::before_forces(ParticleStorage &p, double dt) const
{
  drift(p, dt);
  kick(p, dt);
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
