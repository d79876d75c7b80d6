// The forcing term of the GMRES solves inside Newton (`linear solver / forcing term`,
// solver/forcing_term.h) changes how far each linear solve goes, never where Newton
// stops. The thesis's column (Appendix B.2 mesh at refinement 1) with a packed bed,
// eps = 0.4 over 0.25 m above the floating wall, model A, grad-div, slip walls, BDF1,
// inexact Newton, 4 steps from rest, is solved to Appendix B.2's tolerance 1e-10 with
// `constant` and with `eisenstat_walker`, and to 1e-13 with `constant` (the reference):
//   1. every step's Newton iteration ends below 1e-10 with both (each step's final
//      residual, not only the absence of a failure);
//   2. both solutions agree with the reference as that tolerance allows: the kinetic
//      energy and the axial pressure profile within 1e-5 relative. The residual falls
//      from about 1e-2 to 1e-10 in a step, and the l2 norm of the residual sees the
//      pressure weakly; measured: constant 9.4e-8 (its last solve goes to 1e-3 of a
//      residual already below the tolerance), eisenstat_walker 3.8e-6 (its last solve
//      stops at half the tolerance);
//   3. eisenstat_walker needs no more GMRES iterations in all than constant (measured 75
//      against 82: the last solve of each step no longer goes past the tolerance).
// Run on the ranks ctest gives (2). First, the formulas on a given residual sequence:
// eta_0 = relative residual; Eisenstat & Walker's safeguard (0.9 eta_{k-1}^2 > 0.1 keeps
// eta_k up); Kelley's floor 0.5 tolerance / |F_k|; constant: max(rel |F|, minimum).
#include "packed_column.h"
#include "parse_case.h"

#include <eunoe/fluid/solver/fluid_dynamics_vans.h>
#include <eunoe/fluid/solver/forcing_term.h>

#include <deal.II/base/mpi.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <sstream>

using namespace eunoe::fluid;

namespace
{
constexpr double newton_tolerance = 1e-10;

struct Result
{
  double kinetic_energy = 0, worst_final_residual = 0;
  std::vector<double> axial_pressure;
  unsigned int gmres = 0, newton = 0;
};

Result solve(const std::string &forcing, const double tolerance)
{
  std::ostringstream t;
  t << test::packed_column_case("0.004")
    << "subsection non-linear solver\n set solver = inexact_newton\n"
    << " set tolerance = " << tolerance << "\n set max iterations = 20\nend\n"
    << "subsection linear solver\n set forcing term = " << forcing << "\n"
    << " set relative residual = 1e-3\n set minimum residual = 1e-15\n"
    << " set max iters = 2000\nend\n"
    << "subsection post-processing\n set axial pressure stations = 22\nend\n";
  FluidDynamicsVANS<3> solver(MPI_COMM_WORLD,
                              test::parse_case(t.str(), "forcing_" + forcing + ".prm"));
  solver.setup();
  Result r;
  for (unsigned int step = 0; step < 4; ++step)
  {
    r.newton += solver.advance();
    r.gmres += solver.last_linear_iterations();
    r.worst_final_residual = std::max(r.worst_final_residual, solver.last_residual());
  }
  r.kinetic_energy = solver.kinetic_energy();
  for (const auto &p : solver.axial_pressure())
    r.axial_pressure.push_back(p.second);
  return r;
}
} // namespace

int main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  bool formulas = true;
  {
    const auto close = [](const double a, const double b)
    { return std::abs(a - b) <= 1e-12 * std::abs(b); };
    ForcingTerm ew(ForcingTerm::Type::eisenstat_walker, 0.5, 0., 1e-10);
    ew.start();
    formulas = close(ew.linear_tolerance(1.), 0.5) && formulas;               // eta_0
    formulas = close(ew.linear_tolerance(0.1), 0.9 * 0.25 * 0.1) && formulas; // safeguard
    formulas = close(ew.linear_tolerance(1.5e-10), 0.5e-10) && formulas;      // Kelley
    // Choice 2 itself: eta_0 = 1e-3 leaves the safeguard off, and 0.9 (1e-2)^2 = 9e-5 is
    // above Kelley's floor 0.5e-10 / 1e-6.
    ForcingTerm ew2(ForcingTerm::Type::eisenstat_walker, 1e-3, 0., 1e-10);
    ew2.start();
    formulas = close(ew2.linear_tolerance(1e-4), 1e-7) && formulas;
    formulas = close(ew2.linear_tolerance(1e-6), 0.9 * 1e-4 * 1e-6) && formulas;
    ForcingTerm constant(ForcingTerm::Type::constant, 1e-3, 1e-11, 1e-10);
    constant.start();
    formulas = close(constant.linear_tolerance(1e-4), 1e-7) && formulas;
    formulas = close(constant.linear_tolerance(1.5e-10), 1e-11) && formulas;
  }
  const Result reference = solve("constant", 1e-3 * newton_tolerance);
  const Result constant = solve("constant", newton_tolerance);
  const Result ew = solve("eisenstat_walker", newton_tolerance);
  const auto difference = [&](const Result &r)
  {
    double d =
        std::abs(reference.kinetic_energy - r.kinetic_energy) / reference.kinetic_energy;
    double scale = 0, pdiff = 0;
    for (unsigned int i = 0; i < reference.axial_pressure.size(); ++i)
    {
      scale = std::max(scale, std::abs(reference.axial_pressure[i]));
      pdiff = std::max(pdiff, std::abs(reference.axial_pressure[i] - r.axial_pressure[i]));
    }
    return std::max(d, pdiff / scale);
  };
  const double diff = std::max(difference(ew), difference(constant));
  const bool converged = constant.worst_final_residual <= newton_tolerance &&
                         ew.worst_final_residual <= newton_tolerance;
  const bool same =
      reference.axial_pressure.size() == ew.axial_pressure.size() && diff <= 1e-5;
  const bool cheaper = ew.gmres <= constant.gmres;
  const bool ok = formulas && converged && same && cheaper;
  if (dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
    std::cout
        << "column with a packed bed, 4 BDF1 steps ("
        << dealii::Utilities::MPI::n_mpi_processes(MPI_COMM_WORLD) << " ranks): constant "
        << constant.gmres << " GMRES, " << constant.newton
        << " Newton, largest final residual " << constant.worst_final_residual
        << "; eisenstat_walker " << ew.gmres << " GMRES, " << ew.newton
        << " Newton, largest final residual " << ew.worst_final_residual
        << " (need <= " << newton_tolerance << ")" << (converged ? "" : " FAIL")
        << "; GMRES eisenstat_walker <= constant" << (cheaper ? "" : " FAIL")
        << "; largest relative difference from the reference of the kinetic energy and "
           "axial pressure "
        << diff << " (need <= 1e-5)" << (same ? "" : " FAIL") << std::endl
        << "forcing term formulas" << (formulas ? "" : " FAIL") << std::endl
        << (ok ? "PASS" : "FAIL") << std::endl;
  return ok ? 0 : 1;
}
