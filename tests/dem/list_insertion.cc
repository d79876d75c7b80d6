// list insertion with 'list type' (issue 9, section 3): each listed particle takes the
// type given for it, and with no 'list diameters' its type's diameter and density, so its
// mass is rho_t pi d_t^3 / 6. 'number of particles' left out (0) is taken from the list
// (the start-up summary and the insertion agree); a number equal to the list's count is
// accepted. Written in today's Lethe syntax (g, number of particles, point on wall).

#include "dem_test_tools.h"

#include <cmath>

using namespace eunoe::dem;
using namespace eunoe::dem::testing;

int main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const double d[2] = {0.002, 0.004}, rho[2] = {2500, 1100};
  auto type = [&](int t, const std::string &number)
  {
    return "  subsection particle type " + std::to_string(t) +
           "\n    set diameter = " + num(d[t]) +
           "\n    set density particles = " + num(rho[t]) +
           "\n    set number of particles = " + number + "\n  end\n";
  };
  const std::string text =
      "subsection simulation control\n  set time step = 1e-5\n  set time end = 1e-4\n"
      "  set log frequency = 100000000\n  set output frequency = 0\n"
      "  set output boundaries = false\n  set output path = ./output-list-type/\nend\n"
      "subsection lagrangian physical properties\n  set g = 0, 0, -9.81\n"
      "  set number of particle types = 2\n" +
      type(0, "0") + type(1, "2") +
      "end\n"
      "subsection mesh\n  set grid type = hyper_rectangle\n"
      "  set grid arguments = 0,0,0 : 0.04,0.04,0.04 : false\nend\n"
      "subsection floating walls\n  set number of floating walls = 1\n  subsection wall 0\n"
      "    set point on wall = 0, 0, 0.005\n    set normal vector = 0, 0, 1\n  end\nend\n"
      "subsection insertion info\n  set insertion method = list\n"
      "  set list x = 0.01, 0.02, 0.03\n  set list y = 0.02, 0.02, 0.02\n"
      "  set list z = 0.02, 0.02, 0.02\n  set list type = 1, 0, 1\nend\n";
  DEMSolver s(MPI_COMM_SELF);
  s.set_parameters(parameters_from(text, "list-type.prm"));
  const auto &types = s.parameters().physical_properties.types;
  check("number of particles of type 0 taken from the list: 1", types[0].number == 1);
  check("number of particles of type 1 (given, equal to the list's count): 2",
        types[1].number == 2);
  check("floating wall from today's vector keys: point z = 0.005, normal (0, 0, 1)",
        s.parameters().floating_walls.walls.size() == 1 &&
            s.parameters().floating_walls.walls[0].point[2] == 0.005 &&
            s.parameters().floating_walls.walls[0].normal[2] == 1.0);
  s.setup();
  const auto &p = s.particles();
  check("3 particles inserted", s.n_global_particles() == 3);
  const int want_type[3] = {1, 0, 1};
  for (unsigned int k = 0; k < p.n_owned; ++k)
  {
    const int listed = static_cast<int>(std::lround(p.x[k].x / 0.01)) - 1;
    const int t = want_type[listed];
    const double mass = rho[t] * M_PI * d[t] * d[t] * d[t] / 6;
    check("particle at x = " + num(p.x[k].x) + ": type " + std::to_string(t),
          p.type[k] == t);
    check_close("particle at x = " + num(p.x[k].x) + ": diameter of its type",
                2 * p.radius[k], d[t], 1e-14);
    check_close("particle at x = " + num(p.x[k].x) + ": mass rho_t pi d_t^3 / 6", p.mass[k],
                mass, 1e-12);
  }
  return report();
}
