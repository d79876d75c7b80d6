// A sphere resting on a wall: its overlap equals the Hertz static overlap
// delta = (3 m g / (4 Y* sqrt(R)))^(2/3) within 1 %.

#include "sphere_on_plane_tools.h"

using namespace eunoe::dem::testing;

int main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const double r = 0.5 * sphere_d;
  // Dropped from 0.2 mm above the wall, with damping (e = 0.5), it comes to rest.
  auto s = sphere_on_plane(r + 2e-4, 0, 0, 0.5, 0.1, 0.0, "no_resistance");
  s->advance(50000); // 0.5 s
  const auto &p = s->particles();
  check_close("static overlap (m)", r - p.x[0].z, static_overlap(), 0.01);
  check("the sphere is at rest (|v| < 1e-6 m/s)", norm(p.v[0]) < 1e-6);
  return report();
}
