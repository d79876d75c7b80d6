// N versus 1 MPI rank on a small packing (800 particles poured into a box in three
// batches, settled, with dynamic load balancing moving the slabs as the particles fall),
// N = 2, 3 or 4 (issue 9 section 4: on 3 and 4 ranks the inner slabs get ghosts from both
// sides). The N-rank run is interrupted by a checkpoint at step 12500 (particles falling,
// in contact, across the cuts) and continued by a new solver restarted from it. Asserted:
// the same particle count, the bed height (twice the mean height of the particles above
// the floor) within 0.5 % of the 1-rank run's, both beds at rest, and every rank holding
// at least a quarter of its share of the particles (inner slabs are kept at least one
// contact reach, 3.9 mm, thick: on 4 ranks the 13 mm bed cannot be split evenly). The
// packings are not identical (contact forces are summed in a different order), but the bed
// is the same. Run with N ranks: the 1-rank run is done on rank 0 with MPI_COMM_SELF.

#include "packing_tools.h"

#include <filesystem>

using namespace eunoe::dem;
using namespace eunoe::dem::testing;

int main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const unsigned int rank = dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD);
  const unsigned int n_ranks = dealii::Utilities::MPI::n_mpi_processes(MPI_COMM_WORLD);
  check("the test runs on 2 or more ranks", n_ranks >= 2);
  const unsigned long n = 800, steps = 25000, checkpoint_step = 12500; // 0.5 s, 0.25 s
  const std::string dir = "./output-mpi-" + std::to_string(n_ranks) + "/";
  if (rank == 0)
    std::filesystem::remove_all(dir);
  MPI_Barrier(MPI_COMM_WORLD);
  auto restart = [&dir](bool from_checkpoint)
  {
    return std::string("subsection restart\n  set checkpoint = ") +
           (from_checkpoint ? "false" : "true") + "\n  set frequency = 12500\n" +
           "  set restart = " + (from_checkpoint ? "true" : "false") +
           "\n  set filename = " + dir + "packing\nend\n";
  };
  double h2, ke2;
  unsigned long n2, min_local;
  {
    DEMSolver first(MPI_COMM_WORLD);
    first.set_parameters(parameters_from(packing_text(n, dir, restart(false)), "a.prm"));
    first.setup();
    first.advance(checkpoint_step);
  }
  {
    DEMSolver many(MPI_COMM_WORLD);
    many.set_parameters(parameters_from(packing_text(n, dir, restart(true)), "b.prm"));
    many.setup();
    check("restarted at step 12500", many.step() == checkpoint_step);
    many.advance(steps - checkpoint_step);
    n2 = many.n_global_particles();
    h2 = 2 * many.mean_position(2);
    ke2 = many.kinetic_energy();
    const unsigned long local = many.particles().n_owned;
    min_local = dealii::Utilities::MPI::min(local, MPI_COMM_WORLD);
  }
  if (rank == 0)
  {
    DEMSolver one(MPI_COMM_SELF);
    one.set_parameters(parameters_from(packing_text(n, "./output-mpi-1/"), "one.prm"));
    one.setup();
    one.advance(steps);
    const double h1 = 2 * one.mean_position(2);
    std::cout << "1 rank: " << one.n_global_particles() << " particles, bed height " << h1
              << " m, kinetic energy " << one.kinetic_energy() << " J\n"
              << n_ranks << " ranks (restarted at step " << checkpoint_step << "): " << n2
              << " particles, bed height " << h2 << " m, kinetic energy " << ke2
              << " J; fewest particles on a rank: " << min_local << "\n";
    check("same particle count on 1 and N ranks",
          n2 == one.n_global_particles() && n2 == n);
    check_close("bed height, N ranks vs 1 rank", h2, h1, 0.005);
    check("both beds settled (kinetic energy < 1e-5 J)",
          ke2 < 1e-5 && one.kinetic_energy() < 1e-5);
    check("load balancing gave every rank at least a quarter of its share",
          min_local >= n / (4 * n_ranks));
  }
  return report();
}
