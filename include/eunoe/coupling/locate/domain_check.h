#pragma once
// One column for the DEM and the fluid (doc/coupling.md, "One column"): the DEM's walls
// must enclose the volume of the fluid's Q1 cells. The exact cylinder of
// subdivided_cylinder (mesh/particle walls = exact_cylinder) encloses pi R^2 L where the
// cells fill the inscribed polygon (the octagon: 0.900 pi R^2 L); particles then reach
// into slivers the fluid does not have, and the fluid bypasses the wall ring.

#include <eunoe/coupling/locate/fluid_cell_table.h>
#include <eunoe/dem/walls/wall_set.h>

#include <string>

namespace eunoe::coupling
{
/// The relative difference of the two volumes above which a coupled run refuses to start.
constexpr double max_domain_volume_difference = 1e-10;

/// Throws an InputError naming @p file and mesh/particle walls, with both volumes, when
/// the volume the DEM's @p walls enclose and the fluid cells' volume (@p table, every
/// cell on every rank) differ by more than max_domain_volume_difference (relative).
/// The same on every rank (both are replicated).
void check_same_domain(const std::string &file, const dem::WallSet &walls,
                       const FluidCellTable &table);
} // namespace eunoe::coupling
