#pragma once
// Particle output for ParaView/VTK: one .vtu per rank and output time (VTK_VERTEX cells,
// raw appended binary), a .pvtu gathering the ranks' pieces, and a .pvd collection of all
// times, rewritten atomically after each output. Point data: id, type, diameter,
// velocity, angular_velocity, force; with the fluid force's parts (the coupling,
// ParticleStorage::with_fluid_force_parts) also fluid_force, drag_force, lift_force,
// pressure_force, shear_force, buoyancy_force (N). The mesh boundary is written once.

#include <eunoe/core/mesh.h>
#include <eunoe/dem/particles/particle_storage.h>

#include <mpi.h>

#include <string>
#include <utility>
#include <vector>

namespace eunoe::dem
{
class ParticleOutput
{
public:
  ParticleOutput() = default;
  ParticleOutput(MPI_Comm comm, std::string path, std::string name);

  /// Writes the owned particles of every rank for time @p t (collective).
  void write(const ParticleStorage &p, double t);
  /// Writes the boundary surfaces' faces as <name>_boundary.vtu (rank 0).
  void write_boundary(const std::vector<core::BoundarySurface> &surfaces) const;

  /// The collection so far (kept in checkpoints so that a restart extends it).
  const std::vector<std::pair<double, std::string>> &entries() const { return collection; }
  void set_entries(const std::vector<std::pair<double, std::string>> &e) { collection = e; }

private:
  MPI_Comm comm = MPI_COMM_SELF;
  std::string path, name;
  std::vector<std::pair<double, std::string>> collection;
  void write_pvd() const;
};

/// Writes one UnstructuredGrid of vertices (@p n points) to @p file (raw binary).
void write_particle_vtu(const std::string &file, const ParticleStorage &p, unsigned int n);
} // namespace eunoe::dem
