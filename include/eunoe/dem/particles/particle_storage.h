#pragma once
// The particles of one rank as structure-of-arrays: the owned particles first
// [0, n_owned), then the ghost copies of neighbouring ranks' particles [n_owned, size()).
// Every per-particle array has size() entries; forces on ghosts are computed and
// discarded (their owner computes its own), which keeps the pair loop branch-free.

#include <eunoe/dem/particles/vec3.h>

#include <array>
#include <cstdint>
#include <vector>

namespace eunoe::dem
{
/// Tangential history of one contact, kept with a particle between neighbour-list
/// rebuilds: the partner's global id (walls: -1 - wall index) and the tangential overlap
/// of the pair oriented from the lower id to the higher one (walls: of the particle).
struct ContactRecord
{
  std::int64_t partner;
  Vec3 overlap;
};

struct ParticleStorage
{
  std::vector<Vec3> x, v, omega, force, torque;
  std::vector<Vec3> x_at_build; ///< positions at the last neighbour-list build
  std::vector<double> radius, mass, inv_mass, inv_inertia;
  std::vector<std::int64_t> id;
  std::vector<std::int32_t> type;
  /// The CFD-DEM coupling's columns (zero / -1 in a DEM-only run), permuted, migrated
  /// and checkpointed with the particle: the fluid force and torque, held over the DEM
  /// steps of one fluid step, and the particle's cell in the fluid mesh (its global
  /// active cell index, the start of the next locate; -1: unknown).
  std::vector<Vec3> fluid_force, fluid_torque;
  std::vector<std::int32_t> fluid_cell;
  /// The parts of fluid_force (N) for the coupling's particle output: drag, Saffman-Mei
  /// lift, pressure, shear and buoyancy. Held only when `with_fluid_force_parts` is set
  /// (by the coupling, before the particles exist), and then permuted and migrated with
  /// the particle but never checkpointed (recomputed at every coupling step before any
  /// output); a DEM-only run keeps them empty and pays nothing for them.
  bool with_fluid_force_parts = false;
  std::vector<Vec3> fluid_drag, fluid_lift, fluid_pressure, fluid_shear, fluid_buoyancy;
  unsigned int n_owned = 0;

  std::size_t size() const { return x.size(); }
  void resize(std::size_t n);
  /// Appends one particle (as the last entry) with zero force.
  void push_back(std::int64_t id, int type, const Vec3 &x, const Vec3 &v, const Vec3 &omega,
                 double radius, double density);
  /// Reorders all arrays so that new index k holds old index perm[k] (size n <= size()).
  void permute(const std::vector<unsigned int> &perm);
  /// Sets with_fluid_force_parts and sizes the parts' columns (zero) to size().
  void keep_fluid_force_parts();
  /// The parts' columns, in the order drag, lift, pressure, shear, buoyancy.
  std::array<std::vector<Vec3> *, 5> fluid_force_parts()
  {
    return {{&fluid_drag, &fluid_lift, &fluid_pressure, &fluid_shear, &fluid_buoyancy}};
  }
  std::array<const std::vector<Vec3> *, 5> fluid_force_parts() const
  {
    return {{&fluid_drag, &fluid_lift, &fluid_pressure, &fluid_shear, &fluid_buoyancy}};
  }
  /// Drops the ghosts.
  void truncate_to_owned() { resize(n_owned); }
};
} // namespace eunoe::dem
