// 1 versus 2 MPI ranks on a small packing (800 particles poured into a box, settled,
// with dynamic load balancing moving the slabs as the particles fall): the same particle
// count, and the bed height (twice the mean height of the particles above the floor)
// within 0.5 %. The packings are not identical (contact forces are summed in a
// different order), but the bed is the same. Run with 2 ranks: the 1-rank run is done on
// rank 0 with MPI_COMM_SELF.

#include "packing_tools.h"

using namespace eunoe::dem;
using namespace eunoe::dem::testing;

int main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const unsigned int rank = dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD);
  check("the test runs on 2 ranks",
        dealii::Utilities::MPI::n_mpi_processes(MPI_COMM_WORLD) == 2);
  const unsigned long n = 800, steps = 25000; // 0.5 s
  DEMSolver two(MPI_COMM_WORLD);
  two.set_parameters(parameters_from(packing_text(n, "./output-mpi-2/"), "two.prm"));
  two.setup();
  two.advance(steps);
  const unsigned long n2 = two.n_global_particles();
  const double h2 = 2 * two.mean_position(2), ke2 = two.kinetic_energy();
  unsigned long local2 = two.particles().n_owned;
  const unsigned long min_local = dealii::Utilities::MPI::min(local2, MPI_COMM_WORLD);
  if (rank == 0)
  {
    DEMSolver one(MPI_COMM_SELF);
    one.set_parameters(parameters_from(packing_text(n, "./output-mpi-1/"), "one.prm"));
    one.setup();
    one.advance(steps);
    const double h1 = 2 * one.mean_position(2);
    std::cout << "1 rank: " << one.n_global_particles() << " particles, bed height " << h1
              << " m, kinetic energy " << one.kinetic_energy() << " J\n"
              << "2 ranks: " << n2 << " particles, bed height " << h2
              << " m, kinetic energy " << ke2
              << " J; fewest particles on a rank: " << min_local << "\n";
    check("same particle count on 1 and 2 ranks",
          n2 == one.n_global_particles() && n2 == n);
    check_close("bed height, 2 ranks vs 1 rank", h2, h1, 0.005);
    check("both beds settled (kinetic energy < 1e-5 J)",
          ke2 < 1e-5 && one.kinetic_energy() < 1e-5);
    check("load balancing gave both ranks particles (>= 25 %)", min_local >= n / 4);
    return report();
  }
  return 0;
}
