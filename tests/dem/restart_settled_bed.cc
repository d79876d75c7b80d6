// Restart in the middle of a settled bed's contacts (issue 10, item 2), on the ranks it is
// run with (1 or 2). 300 particles poured onto the floor settle for 8000 steps (0.16 s);
// the checkpoint at step 8000 holds hundreds of particle and wall contacts with their
// tangential histories (on 2 ranks: contacts across the slab cut; the load balancing
// moves the cut every 1000 steps, so that particles migrate with their contact records
// after the restart). The restarted run continues bit for bit as the uninterrupted one:
// every x, v, omega identical after 4000 more steps. The runs are deterministic (the same
// ranks, the same slab cuts and order of the particles and of the pairs), so any
// difference is a state that the checkpoint lost; a lost history changes the forces.

#include "checkpoint_tools.h"
#include "packing_tools.h"
#include "state_tools.h"

#include <filesystem>
#include <map>

using namespace eunoe::dem;
using namespace eunoe::dem::testing;
namespace fs = std::filesystem;

namespace
{
std::string case_text(const std::string &path, bool restart)
{
  std::string text =
      packing_text(300, path,
                   std::string("subsection restart\n  set checkpoint = true\n"
                               "  set frequency = 8000\n  set restart = ") +
                       (restart ? "true" : "false") + "\n  set filename = " + path +
                       "bed\nend\n", // the prefix is relative to the working folder
                   300, 5000, 0.03, 0.06);
  const std::string dynamic = "set load balance method = dynamic";
  text.replace(text.find(dynamic), dynamic.size(),
               "set load balance method = frequent\n    set frequency = 1000");
  return text;
}

} // namespace

int main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const MPI_Comm comm = MPI_COMM_WORLD;
  const unsigned int rank = dealii::Utilities::MPI::this_mpi_process(comm);
  const unsigned int n_ranks = dealii::Utilities::MPI::n_mpi_processes(comm);
  const std::string tag = std::to_string(n_ranks);
  const std::string dir_a = "output-restart-bed-a-" + tag,
                    dir_b = "output-restart-bed-b-" + tag;
  if (rank == 0)
  {
    fs::remove_all(dir_a);
    fs::remove_all(dir_b);
  }
  MPI_Barrier(comm);
  DEMSolver a(comm);
  a.set_parameters(parameters_from(case_text("./" + dir_a + "/", false), "a.prm"));
  a.setup();
  a.advance(8000);
  const double contacts = a.contact_count();
  const unsigned long wall_contacts = a.wall_contact_count();
  // Which rank owns each particle at the checkpoint (for the contacts across the cut).
  std::vector<double> ids;
  for (unsigned int k = 0; k < a.particles().n_owned; ++k)
    ids.push_back(static_cast<double>(a.particles().id[k]));
  const auto all_ids = dealii::Utilities::MPI::gather(comm, ids, 0);
  if (rank == 0)
  {
    fs::create_directories(dir_b);
    fs::copy_file(dir_a + "/bed.checkpoint", dir_b + "/bed.checkpoint",
                  fs::copy_options::overwrite_existing);
    std::map<std::int64_t, unsigned int> owner;
    for (unsigned int r = 0; r < all_ids.size(); ++r)
      for (const double id : all_ids[r])
        owner[static_cast<std::int64_t>(id)] = r;
    const HistoryMap h = histories_in_checkpoint(dir_b + "/bed.checkpoint");
    unsigned long pair_h = 0, wall_h = 0, cross = 0;
    for (const auto &[key, v] : h)
    {
      if (key.second < 0)
        ++wall_h;
      else
      {
        ++pair_h;
        cross += owner[key.first] != owner[key.second];
      }
    }
    std::cout << "at the checkpoint (step 8000): " << contacts << " particle contacts, "
              << wall_contacts << " wall contacts; histories in the checkpoint: " << pair_h
              << " particle (counted from both sides; " << cross << " across a slab cut), "
              << wall_h << " wall\n";
    check("the checkpoint is in the middle of the bed's contacts (> 300 particle, > 50 "
          "wall contacts with their histories)",
          contacts > 300 && wall_contacts > 50 && pair_h > 600 && wall_h > 50);
    if (n_ranks > 1)
      check("contacts across the slab cut in the checkpoint (> 10)", cross > 10);
  }
  MPI_Barrier(comm);
  a.advance(4000);
  DEMSolver b(comm);
  b.set_parameters(parameters_from(case_text("./" + dir_b + "/", true), "b.prm"));
  b.setup();
  check("restart starts at step 8000", b.step() == 8000);
  b.advance(4000);
  const auto sa = gather_state(a.particles(), comm), sb = gather_state(b.particles(), comm);
  if (rank == 0)
  {
    const StateComparison c = compare_states(sa, sb);
    const bool same_ids = c.same_ids && sa.size() == 300;
    const double max_diff = c.max_difference;
    check("the same 300 particles", same_ids);
    std::cout << "largest difference of x, v or omega at step 12000: " << max_diff << "\n";
    check("restarted run identical to the uninterrupted run (bit for bit)",
          max_diff == 0.0);
  }
  return report();
}
