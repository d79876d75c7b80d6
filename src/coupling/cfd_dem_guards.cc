// Run guards of the coupled run (doc/coupling.md, "Run guards"): a non-finite fluid
// solution, a non-finite particle force, or a void fraction at a particle that is not
// positive (the drag laws divide by powers of eps) stops the run with a
// CouplingRunFailure naming the time, the position and the fluid cell. They run before
// the step's checkpoint, so the last checkpoint written is the last good state.
#include <eunoe/coupling/cfd_dem_solver.h>

#include <deal.II/base/mpi.h>

#include <cmath>
#include <sstream>
#include <string>

namespace eunoe::coupling
{
namespace
{
std::string where(const double t, const dealii::Point<3> &x, const int cell)
{
  std::ostringstream o;
  o.precision(9);
  o << "at t = " << t << " s, position (" << x[0] << ", " << x[1] << ", " << x[2]
    << ") m, fluid cell " << cell << " (global active cell index)";
  return o.str();
}

bool finite(const dem::Vec3 &v)
{
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}
} // namespace

void CFDDEMSolver::stop_on_first(const std::string &local_message) const
{
  // The message of the lowest rank that found something, thrown on every rank.
  const unsigned int mine = local_message.empty() ? n_ranks : rank;
  const unsigned int first = dealii::Utilities::MPI::min(mine, comm);
  if (first == n_ranks)
    return;
  throw CouplingRunFailure(dealii::Utilities::MPI::broadcast(comm, local_message, first));
}

void CFDDEMSolver::check_fluid_solution() const
{
  // The replicated solution holds every value on every rank: each rank scans the same
  // values cell by cell (32 per cell, well under a millisecond for 10^4 cells) and finds
  // the same first non-finite one; rank 0's message is thrown.
  static const char *const component[] = {"u", "v", "w", "p"};
  std::string message;
  for (unsigned int c = 0; c < table.n_cells(); ++c)
    for (unsigned int v = 0; v < 8; ++v)
      for (unsigned int d = 0; d < 4; ++d)
        if (!std::isfinite(solution[table.system_dof(c, d, v)]))
        {
          message = "the fluid solution is not finite (" + std::string(component[d]) +
                    " = " + std::to_string(solution[table.system_dof(c, d, v)]) + ") " +
                    where(time(), table.vertex(c, v), static_cast<int>(c)) +
                    " (a vertex of it); the last checkpoint is the one to restart from";
          c = table.n_cells();
          v = 8;
          break;
        }
  stop_on_first(rank == 0 ? message : std::string());
}

void CFDDEMSolver::check_particle_forces() const
{
  const auto &p = dem->particles();
  std::string message;
  for (unsigned int k = 0; k < p.n_owned && message.empty(); ++k)
    if (!finite(p.fluid_force[k]))
      message =
          "the fluid force on particle " + std::to_string(p.id[k]) + " is not finite " +
          where(time(), dealii::Point<3>(p.x[k].x, p.x[k].y, p.x[k].z), p.fluid_cell[k]) +
          "; the last checkpoint is the one to restart from";
  stop_on_first(message);
}

std::string CFDDEMSolver::void_fraction_failure(const unsigned int k, const double e) const
{
  const auto &p = dem->particles();
  std::ostringstream o;
  o << "the void fraction at particle " << p.id[k] << " is " << e
    << ", outside (0, 1] (the particles' volume exceeds the fluid volume there: cells "
       "smaller than the particles, or a packing the smoothing does not spread; raise "
       "void fraction/l2 smoothing length or coarsen the mesh) "
    << where(time(), dealii::Point<3>(p.x[k].x, p.x[k].y, p.x[k].z), p.fluid_cell[k])
    << "; the last checkpoint is the one to restart from";
  return o.str();
}
} // namespace eunoe::coupling
