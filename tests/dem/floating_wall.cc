// Free fall onto a floating wall: while the wall is active it holds the sphere (at rest,
// at the Hertz static overlap above the wall); after its end time the sphere falls
// through and comes to rest on the mesh floor below.

#include "sphere_on_plane_tools.h"

using namespace eunoe::dem::testing;

int main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const double r = 0.5 * sphere_d, wall_z = 0.02;
  const std::string wall = "subsection floating walls\n  set number of floating walls = 1\n"
                           "  subsection wall 0\n    subsection point on wall\n"
                           "      set z = " +
                           num(wall_z) +
                           "\n    end\n"
                           "    subsection normal vector\n      set nz = 1\n    end\n"
                           "    set start time = 0\n    set end time = 0.4\n  end\nend\n";
  auto s = sphere_on_plane(0.05, 0, 0, 0.5, 0.1, 0.0, "no_resistance", wall);
  s->advance(39000); // 0.39 s: fell 3 cm in 0.08 s, then bounced and settled
  const auto &p = s->particles();
  check_close("held by the floating wall: height of the centre (m)", p.x[0].z,
              wall_z + r - static_overlap(), 1e-4);
  check("at rest on the floating wall (|v| < 1e-5 m/s)", norm(p.v[0]) < 1e-5);
  s->advance(41000); // to 0.8 s: the wall is gone at 0.4 s; the fall of 2 cm takes 0.064 s
  check_close("after the end time, at rest on the floor: height (m)", p.x[0].z,
              r - static_overlap(), 1e-4);
  check("the sphere is still in the domain", s->n_global_particles() == 1);
  return report();
}
