#pragma once
// Particles that lie across the mesh's walls: a centre outside the domain, or an overlap
// with a wall deeper than a contact's. A bed packed in other walls (the exact cylinder
// around the mesh's polygon, another mesh) shows them; the DEM refuses to start from it
// (insertion from a list or a file, a restart, the coupling's DEM checkpoint).

#include <eunoe/dem/particles/particle_storage.h>
#include <eunoe/dem/walls/wall_set.h>

#include <mpi.h>

#include <cstdint>
#include <string>
#include <vector>

namespace eunoe::dem
{
/// An overlap deeper than this fraction of the particle's (the smaller) diameter is not a
/// contact: a packed bed's contacts under its weight overlap by a few per cent (the
/// shared settled bed of benchmarks/dem-settled-bed: up to 3.2 % between particles),
/// while a particle placed across a wall or in another particle would be blown away by
/// its first contact force.
constexpr double max_contact_overlap_fraction = 0.1;

/// Whether a particle of radius @p r at @p x lies outside the mesh's walls or overlaps
/// them by more than max_contact_overlap_fraction of its diameter; @p overlap: the
/// deepest overlap with them (m).
bool lies_across_walls(const WallSet &walls, const Vec3 &x, double r, double &overlap);

/// The owned particles of @p p that lie across the walls, gathered over @p comm: the
/// number (on every rank) and a description of the first @p n_named by id (ids,
/// positions, overlaps), the same on every rank.
struct ParticlesAcrossWalls
{
  unsigned long count = 0;
  std::string named;
};
ParticlesAcrossWalls find_particles_across_walls(const ParticleStorage &p,
                                                 const WallSet &walls, MPI_Comm comm,
                                                 unsigned int n_named = 5);
} // namespace eunoe::dem
