#pragma once
// The bed of tests/coupling/momentum_exchange.cc and force_output.cc: 1,500 spheres of
// 2 mm (non-uniform lattice in the lower half) in a 4 x 4 x 8 cm box with water entering
// at the bottom (0.05 m/s), slip side walls, natural top, rong + Saffman-Mei lift.
#include "coupling_case.h"

namespace eunoe::coupling::test
{
/// @p cfd_dem: the further lines of subsection cfd-dem (vans model, coupling frequency...).
inline BoxCase falling_bed(const std::string &cfd_dem)
{
  BoxCase c;
  c.box = "0,0,0 : 0.04,0.04,0.08 : true";
  c.refinement = 3;
  c.number = 1500;
  c.boundary_conditions = inflow_from_below(0.05);
  c.cfd_dem = "  set drag model = rong\n  set saffman lift force = true\n" + cfd_dem;
  c.void_fraction = "  set l2 smoothing factor = 1.6e-5\n";
  c.insertion =
      "  set insertion method = non_uniform\n"
      "  set inserted number of particles at each time step = 1500\n"
      "  set insertion frequency = 1\n"
      "  set insertion box minimum x = 0.001\n  set insertion box minimum y = 0.001\n"
      "  set insertion box minimum z = 0.005\n  set insertion box maximum x = 0.039\n"
      "  set insertion box maximum y = 0.039\n  set insertion box maximum z = 0.04\n"
      "  set insertion distance threshold = 1.4\n"
      "  set insertion random number range = 0.3\n";
  return c;
}
} // namespace eunoe::coupling::test
