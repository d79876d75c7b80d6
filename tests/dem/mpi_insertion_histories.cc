// Contact histories across an insertion step on several ranks (issue 10, item 1): 300
// particles poured onto the floor, slabs (cut by load balancing) crossing the bed, and a
// second batch of 300 inserted at step 7000 while the first batch is in contact (about
// 200 contacts). The contact histories right after the insertion (written by a
// checkpoint, which collects them from the lists) are those of the 1-rank run: the same
// set of contacts (by particle id pair) and each history within 1e-4 of the largest one.
// The runs differ only by the order in which contact forces are summed: round-off, grown
// by the collisions (measured on 2 ranks without an insertion: 1.5e-16 m at step 5000,
// 1.2e-11 m at step 7000, 1.2e-7 m at step 10000, of histories of about 5e-6 m), hence
// the insertion at step 7000; a history lost or given to the wrong particle differs by
// its whole size.
// Run on 2 or more ranks: the 1-rank run is done on rank 0 with MPI_COMM_SELF.

#include "checkpoint_tools.h"
#include "packing_tools.h"

#include <filesystem>

using namespace eunoe::dem;
using namespace eunoe::dem::testing;

namespace
{
std::string case_text(const std::string &path)
{
  return packing_text(600, path,
                      "subsection restart\n  set checkpoint = false\n"
                      "  set filename = " +
                          path + "insertion\nend\n", // relative to the working folder
                      300, 7000, 0.03, 0.06);
}
} // namespace

int main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const unsigned int rank = dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD);
  const unsigned int n_ranks = dealii::Utilities::MPI::n_mpi_processes(MPI_COMM_WORLD);
  check("the test runs on 2 or more ranks", n_ranks >= 2);
  const std::string tag = std::to_string(n_ranks);
  const unsigned long steps = 7000; // the second batch is inserted at the end of step 7000
  DEMSolver many(MPI_COMM_WORLD);
  many.set_parameters(parameters_from(case_text("./output-hist-" + tag + "/"), "n.prm"));
  many.setup();
  many.advance(steps);
  const double contacts_n = many.contact_count();
  const unsigned long particles_n = many.n_global_particles();
  many.checkpoint();
  if (rank != 0)
    return 0;
  DEMSolver one(MPI_COMM_SELF);
  one.set_parameters(parameters_from(case_text("./output-hist-1-" + tag + "/"), "1.prm"));
  one.setup();
  one.advance(steps);
  std::cout << "after step " << steps << ": " << one.contact_count()
            << " contacts on 1 rank, " << contacts_n << " on " << n_ranks << " ranks\n";
  one.checkpoint();
  check("both runs hold both batches (600 particles)",
        particles_n == 600 && one.n_global_particles() == 600);
  check("the first batch is in contact at the insertion (> 150 contacts)",
        one.contact_count() > 150);
  const HistoryMap h1 =
      histories_in_checkpoint("./output-hist-1-" + tag + "/insertion.checkpoint");
  const HistoryMap hn =
      histories_in_checkpoint("./output-hist-" + tag + "/insertion.checkpoint");
  const HistoryComparison c = compare_histories(h1, hn);
  print("1 rank vs " + tag + " ranks", c);
  check("histories are there to compare (> 300)", c.common > 300);
  check("the same contacts carry a history", c.only_in_a == 0 && c.only_in_b == 0);
  check("each history equals the 1-rank one within 1e-4 of the largest",
        c.max_difference <= 1e-4 * c.max_norm);
  return report();
}
