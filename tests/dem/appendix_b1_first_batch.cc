// The thesis's Appendix B.1 file (../shared/reference/prm/, verbatim) with only 'time end'
// shortened runs, and inserts its first batch: 48,841 particles (a 169 x 17 x 17 lattice
// of spacing 1.3 d in the insertion box), none overlapping another or a wall, all inside
// the column, all falling freely during the first steps.

#include "dem_test_tools.h"

using namespace eunoe::dem;
using namespace eunoe::dem::testing;

int main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const std::string file =
      env_dir("EUNOE_SHARED_DIR") + "/reference/prm/thesis-B1-dem-packing-alumina.prm";
  dealii::ParameterHandler handler;
  DEMParameters::declare_parameters(handler);
  try
  {
    eunoe::core::parse_parameter_file(handler, file);
  }
  catch (const std::exception &e)
  {
    std::cout << "FAIL the Appendix B.1 file must parse unchanged: " << e.what() << std::endl;
    return 1;
  }
  handler.enter_subsection("simulation control");
  handler.set("time end", "0.0001"); // 20 steps of 5e-6 s; nothing else changed
  handler.set("output path", "./output-b1/");
  handler.leave_subsection();
  DEMSolver solver(MPI_COMM_WORLD);
  solver.parse_parameters(handler, file);
  solver.run();
  check("first batch of Appendix B.1 inserted: 48841 particles",
        solver.n_global_particles() == 48841);
  check("no particle-particle contact (no overlap after insertion)",
        solver.contact_count() == 0);
  check("no particle-wall contact", solver.wall_contact_count() == 0);
  check("no particle left the domain", solver.lost_particles() == 0);
  // Free fall for 1e-4 s: every particle has v_x = -g t.
  double worst = 0;
  for (unsigned int k = 0; k < solver.particles().n_owned; ++k)
    worst = std::max(worst, std::abs(solver.particles().v[k].x + 9.81 * solver.time()));
  check("free fall: |v_x + g t| < 1e-12 m/s for every particle",
        dealii::Utilities::MPI::max(worst, MPI_COMM_WORLD) < 1e-12);
  return report();
}
