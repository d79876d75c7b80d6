#include <eunoe/dem/particles/particle_packing.h>

namespace eunoe::dem
{
void pack_particle(const ParticleStorage &p, const RecordTable &rt, unsigned int k,
                   std::vector<double> &b, const bool with_parts)
{
  b.push_back(static_cast<double>(p.id[k]));
  b.push_back(p.type[k]);
  for (const auto *a : {&p.x, &p.v, &p.omega, &p.force, &p.torque})
    for (unsigned int d = 0; d < 3; ++d)
      b.push_back((*a)[k][d]);
  b.push_back(p.radius[k]);
  b.push_back(p.mass[k]);
  for (unsigned int d = 0; d < 3; ++d)
    b.push_back(p.fluid_force[k][d]);
  for (unsigned int d = 0; d < 3; ++d)
    b.push_back(p.fluid_torque[k][d]);
  b.push_back(p.fluid_cell[k]);
  b.push_back(rt.offset[k + 1] - rt.offset[k]);
  for (unsigned int r = rt.offset[k]; r < rt.offset[k + 1]; ++r)
  {
    b.push_back(static_cast<double>(rt.rec[r].partner));
    for (unsigned int d = 0; d < 3; ++d)
      b.push_back(rt.rec[r].overlap[d]);
  }
  if (with_parts)
    for (const auto *a : p.fluid_force_parts())
      for (unsigned int d = 0; d < 3; ++d)
        b.push_back((*a)[k][d]);
}

std::size_t unpack_particle(const double *q, ParticleStorage &p, RecordTable &rt,
                            const bool with_parts)
{
  const std::size_t n = p.size();
  p.resize(n + 1);
  p.id[n] = static_cast<std::int64_t>(q[0]);
  p.type[n] = static_cast<std::int32_t>(q[1]);
  std::vector<Vec3> *arrays[5] = {&p.x, &p.v, &p.omega, &p.force, &p.torque};
  for (unsigned int a = 0; a < 5; ++a)
    (*arrays[a])[n] = {q[2 + 3 * a], q[3 + 3 * a], q[4 + 3 * a]};
  p.x_at_build[n] = p.x[n];
  p.radius[n] = q[17];
  p.mass[n] = q[18];
  p.inv_mass[n] = 1.0 / q[18];
  p.inv_inertia[n] = 1.0 / (0.4 * q[18] * q[17] * q[17]);
  p.fluid_force[n] = {q[19], q[20], q[21]};
  p.fluid_torque[n] = {q[22], q[23], q[24]};
  p.fluid_cell[n] = static_cast<std::int32_t>(q[25]);
  const auto nrec = static_cast<unsigned int>(q[packed_fixed_size - 1]);
  const double *r = q + packed_fixed_size;
  for (unsigned int k = 0; k < nrec; ++k, r += 4)
    rt.rec.push_back({static_cast<std::int64_t>(r[0]), {r[1], r[2], r[3]}});
  rt.offset.push_back(rt.rec.size());
  if (!with_parts)
    return packed_fixed_size + 4 * nrec;
  for (auto *a : p.fluid_force_parts())
  {
    (*a)[n] = {r[0], r[1], r[2]};
    r += 3;
  }
  return packed_fixed_size + 4 * nrec + packed_parts_size;
}
} // namespace eunoe::dem
