// The thesis's Appendix B.1 file (examples/thesis-appendix-b/, the project's copy, in
// Lethe's 2023 syntax) with only 'time end' shortened runs, and inserts its first batch:
// 48,841 particles (a 169 x 17 x 17 lattice of spacing 1.3 d in the insertion box), none
// overlapping another or a wall, all inside the column, all falling freely during the
// first 200 steps. The same file in today's Lethe syntax (g, number of particles,
// insertion box points coordinates, insertion maximum offset, insertion prn seed, vector
// floating walls) gives the same particles, bit for bit.

#include "dem_test_tools.h"

#include <map>

using namespace eunoe::dem;
using namespace eunoe::dem::testing;

namespace
{
struct State
{
  Vec3 x, v, omega;
  double radius;
};

/// Runs @p name's first insertion and 200 steps; the owned particles by id, or exits.
std::map<std::int64_t, State> run(const std::string &name, const std::string &output,
                                  bool with_checks)
{
  const std::string file = env_dir("EUNOE_SOURCE_DIR") + "/examples/thesis-appendix-b/" + name;
  dealii::ParameterHandler handler;
  DEMParameters::declare_parameters(handler);
  try
  {
    eunoe::core::parse_parameter_file(handler, file);
  }
  catch (const std::exception &e)
  {
    std::cout << "FAIL " << name << " must parse unchanged: " << e.what() << std::endl;
    std::exit(1);
  }
  handler.enter_subsection("simulation control");
  handler.set("time end", "0.001"); // 200 steps of 5e-6 s; nothing else changed
  handler.set("output path", output);
  handler.leave_subsection();
  DEMSolver solver(MPI_COMM_WORLD);
  solver.parse_parameters(handler, file);
  solver.run();
  if (with_checks)
  {
    check("first batch of Appendix B.1 inserted: 48841 particles",
          solver.n_global_particles() == 48841);
    check("no particle-particle contact (no overlap after insertion)",
          solver.contact_count() == 0);
    check("no particle-wall contact", solver.wall_contact_count() == 0);
    check("no particle left the domain", solver.lost_particles() == 0);
    // Free fall for 1e-3 s: every particle has v_x = -g t.
    double worst = 0;
    for (unsigned int k = 0; k < solver.particles().n_owned; ++k)
      worst = std::max(worst, std::abs(solver.particles().v[k].x + 9.81 * solver.time()));
    check("free fall: |v_x + g t| < 1e-12 m/s for every particle",
          dealii::Utilities::MPI::max(worst, MPI_COMM_WORLD) < 1e-12);
  }
  const auto &p = solver.particles();
  std::map<std::int64_t, State> out;
  for (unsigned int k = 0; k < p.n_owned; ++k)
    out[p.id[k]] = {p.x[k], p.v[k], p.omega[k], p.radius[k]};
  return out;
}

bool same(const Vec3 &a, const Vec3 &b)
{
  return a.x == b.x && a.y == b.y && a.z == b.z;
}
} // namespace

int main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const auto lethe_2023 = run("b1-dem-packing-alumina.prm", "./output-b1/", true);
  const auto current =
      run("b1-dem-packing-alumina-current-syntax.prm", "./output-b1-current/", false);
  unsigned long differ = 0;
  for (const auto &[id, s] : lethe_2023)
  {
    const auto it = current.find(id);
    if (it == current.end() || !same(s.x, it->second.x) || !same(s.v, it->second.v) ||
        !same(s.omega, it->second.omega) || s.radius != it->second.radius)
      ++differ;
  }
  differ += lethe_2023.size() != current.size();
  std::cout << "  2023 vs current syntax: " << lethe_2023.size() << " and " << current.size()
            << " particles on this rank, " << differ << " differ" << std::endl;
  check("today's Lethe syntax: the same particles (ids, x, v, omega, r) bit for bit",
        dealii::Utilities::MPI::sum(differ, MPI_COMM_WORLD) == 0);
  return report();
}
