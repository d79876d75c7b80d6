#pragma once
// Time integration of the owned particles (thesis Eq. 2.65-2.66). The solver calls
// before_forces() (positions move), computes forces at the new positions, then
// after_forces(). Two virtual calls per step; the loops are over contiguous arrays, one
// pass over the particles each: before_forces() also returns the largest squared
// displacement since the last neighbour-list build (ParticleStorage::x_at_build), the
// dynamic contact search's test, in the loop that moves the particles.

#include <eunoe/dem/particles/particle_storage.h>

#include <memory>
#include <string>

namespace eunoe::dem
{
class Integrator
{
public:
  virtual ~Integrator() = default;
  /// Returns max_k |x_k - x_at_build_k|^2 over the owned particles, after the move.
  virtual double before_forces(ParticleStorage &p, double dt) const = 0;
  virtual void after_forces(ParticleStorage &p, double dt) const = 0;
  virtual std::string name() const = 0;
};

/// Velocity Verlet (Eq. 2.66): half kick, drift, forces, half kick.
class VelocityVerlet : public Integrator
{
public:
  double before_forces(ParticleStorage &p, double dt) const override;
  void after_forces(ParticleStorage &p, double dt) const override;
  std::string name() const override { return "velocity_verlet"; }
};

/// Explicit Euler (Eq. 2.65): x += dt v(t), v += dt a(t), the forces of the state at t.
class ExplicitEuler : public Integrator
{
public:
  double before_forces(ParticleStorage &p, double dt) const override;
  void after_forces(ParticleStorage &, double) const override {}
  std::string name() const override { return "explicit_euler"; }
};

std::unique_ptr<Integrator> create_integrator(const std::string &name);
} // namespace eunoe::dem
