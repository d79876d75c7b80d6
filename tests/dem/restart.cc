// Checkpoint and restart: a run restarted from a checkpoint continues exactly (bit for
// bit) as the uninterrupted run. Also: the checkpoint is replaced atomically (a stale
// temporary from a crashed write does not matter), and a truncated checkpoint is refused
// with a message naming it.

#include "packing_tools.h"
#include "state_tools.h"

#include <eunoe/dem/io/checkpoint.h>

#include <filesystem>
#include <fstream>
#include <map>

using namespace eunoe::dem;
using namespace eunoe::dem::testing;
namespace fs = std::filesystem;

int main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  // The checkpoint's prefix is taken relative to the working folder (as in Lethe), so
  // each run names its own folder in it.
  const std::string restart = "subsection restart\n  set checkpoint = true\n"
                              "  set frequency = 4000\n"
                              "  set filename = output-restart-a/dem\nend\n";
  fs::remove_all("output-restart-a");
  fs::remove_all("output-restart-b");
  // Uninterrupted run: 8000 steps (insertions at 0 and 5000), checkpoint at 4000.
  DEMSolver a(MPI_COMM_SELF);
  a.set_parameters(
      parameters_from(packing_text(500, "./output-restart-a/", restart), "a.prm"));
  a.setup();
  a.advance(4000);
  fs::create_directories("output-restart-b");
  fs::copy_file("output-restart-a/dem.checkpoint", "output-restart-b/dem.checkpoint",
                fs::copy_options::overwrite_existing);
  a.advance(4000);
  // A crashed write leaves only a temporary beside the checkpoint.
  {
    std::ofstream junk("output-restart-b/dem.checkpoint.tmp.12345");
    junk << "half-written";
  }
  // Restarted run.
  const std::string restart_b = "subsection restart\n  set checkpoint = true\n"
                                "  set frequency = 4000\n  set restart = true\n"
                                "  set filename = output-restart-b/dem\nend\n";
  DEMSolver b(MPI_COMM_SELF);
  b.set_parameters(
      parameters_from(packing_text(500, "./output-restart-b/", restart_b), "b.prm"));
  b.setup();
  check("restart starts at step 4000", b.step() == 4000);
  b.advance(4000);
  const auto sa = gather_state(a.particles(), MPI_COMM_SELF),
             sb = gather_state(b.particles(), MPI_COMM_SELF);
  check("same particles (500) after restart", sa.size() == 500 && sb.size() == 500);
  const StateComparison c = compare_states(sa, sb);
  const bool same_ids = c.same_ids;
  const double max_diff = c.max_difference;
  check("same particle ids", same_ids);
  std::cout << "largest difference of x, v or omega between the runs: " << max_diff << "\n";
  check("restarted run identical to the uninterrupted run (bit for bit)", max_diff == 0.0);
  check_close("same kinetic energy", b.kinetic_energy(), a.kinetic_energy(), 0.0);
  // A truncated checkpoint is refused, naming the file.
  {
    const auto size = fs::file_size("output-restart-b/dem.checkpoint");
    fs::copy_file("output-restart-b/dem.checkpoint", "truncated.checkpoint",
                  fs::copy_options::overwrite_existing);
    fs::resize_file("truncated.checkpoint", size / 2);
    std::string msg;
    try
    {
      eunoe::dem::ParticleStorage p;
      eunoe::dem::RecordTable r;
      eunoe::dem::read_checkpoint("truncated.checkpoint", p, r,
                                  [](const auto &) { return true; });
    }
    catch (const std::exception &e)
    {
      msg = e.what();
    }
    std::cout << "truncated checkpoint: " << msg << "\n";
    check("a truncated checkpoint is refused with its name",
          msg.find("truncated.checkpoint") != std::string::npos);
  }
  return report();
}
