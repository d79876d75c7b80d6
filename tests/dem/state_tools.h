#pragma once
// Every particle's state (x, v, omega) by id, gathered on rank 0, and the comparison of
// two runs' states (the restart tests).

#include <eunoe/dem/particles/particle_storage.h>

#include <deal.II/base/mpi.h>

#include <algorithm>
#include <map>

namespace eunoe::dem::testing
{
struct ParticleState
{
  Vec3 x, v, w;
};

/// The owned particles of every rank of @p comm, on rank 0 (empty elsewhere).
inline std::map<std::int64_t, ParticleState> gather_state(const ParticleStorage &p,
                                                          MPI_Comm comm)
{
  std::vector<double> local;
  for (unsigned int k = 0; k < p.n_owned; ++k)
  {
    local.push_back(static_cast<double>(p.id[k]));
    for (const Vec3 *a : {&p.x[k], &p.v[k], &p.omega[k]})
      for (unsigned int d = 0; d < 3; ++d)
        local.push_back((*a)[d]);
  }
  std::map<std::int64_t, ParticleState> m;
  for (const auto &chunk : dealii::Utilities::MPI::gather(comm, local, 0))
    for (std::size_t q = 0; q + 10 <= chunk.size(); q += 10)
      m[static_cast<std::int64_t>(chunk[q])] = {{chunk[q + 1], chunk[q + 2], chunk[q + 3]},
                                                {chunk[q + 4], chunk[q + 5], chunk[q + 6]},
                                                {chunk[q + 7], chunk[q + 8], chunk[q + 9]}};
  return m;
}

struct StateComparison
{
  bool same_ids = true;
  double max_difference = 0; ///< largest |difference| of x, v or omega
};

inline StateComparison compare_states(const std::map<std::int64_t, ParticleState> &a,
                                      const std::map<std::int64_t, ParticleState> &b)
{
  StateComparison c;
  c.same_ids = a.size() == b.size();
  for (const auto &[id, s] : a)
  {
    const auto it = b.find(id);
    if (it == b.end())
    {
      c.same_ids = false;
      continue;
    }
    c.max_difference = std::max({c.max_difference, norm(s.x - it->second.x),
                                 norm(s.v - it->second.v), norm(s.w - it->second.w)});
  }
  return c;
}
} // namespace eunoe::dem::testing
