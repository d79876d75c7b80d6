#include <eunoe/core/input_error.h>
#include <eunoe/coupling/locate/domain_check.h>

#include <cmath>
#include <cstdio>

namespace eunoe::coupling
{
void check_same_domain(const std::string &file, const dem::WallSet &walls,
                       const FluidCellTable &table)
{
  double fluid = 0;
  for (unsigned int c = 0; c < table.n_cells(); ++c)
    fluid += table.volume(static_cast<int>(c));
  const double dem = walls.domain_volume();
  const double difference = std::abs(dem - fluid) / fluid;
  if (difference <= max_domain_volume_difference)
    return;
  char text[400];
  std::snprintf(text, sizeof text,
                "the DEM's walls (%s) enclose %g m^3 and the fluid mesh's cells %g m^3, a "
                "relative difference of %.3g (more than %g): the particles would fill "
                "another column than the fluid",
                walls.has_exact_cylinder() ? "the exact cylinder" : "the mesh's faces", dem,
                fluid, difference, max_domain_volume_difference);
  core::throw_input_error(file, "mesh/particle walls", text,
                          "mesh_faces (the DEM's walls are the fluid mesh's faces)");
}
} // namespace eunoe::coupling
