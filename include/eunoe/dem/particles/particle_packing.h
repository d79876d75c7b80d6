#pragma once
// A particle with its contact records as a flat run of doubles: the unit of migration
// between ranks and of the checkpoint file. Layout: id, type, x, v, omega, force, torque,
// radius, mass, fluid force, fluid torque, fluid cell (the coupling's columns), number
// of records (always the last fixed entry: the checkpoint reader skips by it), then
// (partner, overlap x, y, z) per record, then, only when packed `with_parts` (migration
// of a storage that keeps them, never the checkpoint), the fluid force's five parts
// (drag, lift, pressure, shear, buoyancy: 15 doubles).

#include <eunoe/dem/contact/contact_lists.h>

#include <vector>

namespace eunoe::dem
{
constexpr unsigned int packed_fixed_size = 27;
constexpr unsigned int packed_parts_size = 15;

/// @p with_parts: append the fluid force's parts (@p p must keep them).
void pack_particle(const ParticleStorage &p, const RecordTable &records, unsigned int k,
                   std::vector<double> &out, bool with_parts = false);

/// Appends the particle starting at @p q to @p p (as its last entry) and its records to
/// @p records; returns the number of doubles read. @p with_parts: the run holds the
/// fluid force's parts (as packed); without them, a storage that keeps parts gets zeros.
std::size_t unpack_particle(const double *q, ParticleStorage &p, RecordTable &records,
                            bool with_parts = false);
} // namespace eunoe::dem
