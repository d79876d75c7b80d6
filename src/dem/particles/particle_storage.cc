#include <eunoe/dem/particles/particle_storage.h>

#include <cmath>

namespace eunoe::dem
{
void ParticleStorage::resize(std::size_t n)
{
  for (auto *a : {&x, &v, &omega, &force, &torque, &x_at_build})
    a->resize(n);
  for (auto *a : {&radius, &mass, &inv_mass, &inv_inertia})
    a->resize(n);
  id.resize(n);
  type.resize(n);
  fluid_force.resize(n);
  fluid_torque.resize(n);
  fluid_cell.resize(n, -1);
  if (with_fluid_force_parts)
    for (auto *a : fluid_force_parts())
      a->resize(n);
}

void ParticleStorage::keep_fluid_force_parts()
{
  with_fluid_force_parts = true;
  for (auto *a : fluid_force_parts())
    a->resize(size());
}

void ParticleStorage::push_back(std::int64_t pid, int ptype, const Vec3 &px, const Vec3 &pv,
                                const Vec3 &pw, double r, double density)
{
  const double m = density * 4.0 / 3.0 * M_PI * r * r * r;
  x.push_back(px);
  v.push_back(pv);
  omega.push_back(pw);
  force.push_back(Vec3());
  torque.push_back(Vec3());
  x_at_build.push_back(px);
  radius.push_back(r);
  mass.push_back(m);
  inv_mass.push_back(1.0 / m);
  inv_inertia.push_back(1.0 / (0.4 * m * r * r)); // I = 2/5 m R^2 (MODELS.md)
  id.push_back(pid);
  type.push_back(ptype);
  fluid_force.push_back(Vec3());
  fluid_torque.push_back(Vec3());
  fluid_cell.push_back(-1);
  if (with_fluid_force_parts)
    for (auto *a : fluid_force_parts())
      a->push_back(Vec3());
}

namespace
{
template <class T>
void apply(std::vector<T> &a, const std::vector<unsigned int> &perm)
{
  std::vector<T> b(perm.size());
  for (std::size_t k = 0; k < perm.size(); ++k)
    b[k] = a[perm[k]];
  a.swap(b);
}
} // namespace

void ParticleStorage::permute(const std::vector<unsigned int> &perm)
{
  for (auto *a : {&x, &v, &omega, &force, &torque, &x_at_build})
    apply(*a, perm);
  for (auto *a : {&radius, &mass, &inv_mass, &inv_inertia})
    apply(*a, perm);
  apply(id, perm);
  apply(type, perm);
  apply(fluid_force, perm);
  apply(fluid_torque, perm);
  apply(fluid_cell, perm);
  if (with_fluid_force_parts)
    for (auto *a : fluid_force_parts())
      apply(*a, perm);
}
} // namespace eunoe::dem
