#pragma once
// Contact search (thesis 2.2.1; Lethe's broad + fine search): particles are binned in
// cubic cells no smaller than the largest contact reach (d_max + skin), sorted by cell
// for memory locality, and every pair within r_i + r_j + skin goes into the Verlet list.
// The list stays valid until a particle has moved half the skin (dynamic method), so the
// per-step work is a loop over a contiguous list with no search at all.

#include <eunoe/dem/contact/contact_lists.h>
#include <eunoe/dem/walls/wall_set.h>

#include <vector>

namespace eunoe::dem
{
class NeighborSearch
{
public:
  /// The order of the owned particles by cell (stable): new index k holds old perm[k].
  std::vector<unsigned int> spatial_order(const ParticleStorage &p, double cell_size) const;

  /// Pairs among the owned particles, and between owned particles and ghosts, within
  /// r_i + r_j + @p skin. History is restored from @p records (of the owned particles).
  void build_pairs(const ParticleStorage &p, double skin, const RecordTable &records,
                   PairList &pairs);

  /// Particle-wall candidates within radius + @p skin, history from @p records.
  void build_walls(const ParticleStorage &p, double skin, const WallSet &walls,
                   const RecordTable &records, WallContactList &contacts) const;

  /// The contact records (non-zero histories) of the owned particles, from the lists.
  static RecordTable collect_records(const ParticleStorage &p, const PairList &pairs,
                                     const WallContactList &contacts);

private:
  std::vector<std::uint32_t> cell_start, cell_items;
};
} // namespace eunoe::dem
