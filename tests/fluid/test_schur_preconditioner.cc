// The block Schur preconditioner (`linear solver / preconditioner = schur`,
// block_schur_preconditioner.h) changes how fast GMRES converges, never the discrete
// solution. Each case is solved twice, with ILU of the whole Jacobian and with schur,
// Newton to the same tight tolerance (well below Appendix B.2's 1e-10, so that the
// comparison sees the preconditioner and not the stopping test), and
//   1. the solutions agree to the Newton tolerance: kinetic energy and the axial pressure
//      profile (column) or the L2 errors against the exact solution (manufactured case)
//      within 1e-6 relative;
//   2. schur needs fewer GMRES iterations in all than ILU, by at least the factor given
//      (the reason it exists: ILU alone cannot carry the pressure along a long column).
// Cases (run on the ranks ctest gives, 2):
//   - the thesis's column (Appendix B.2 mesh at refinement 1) with a packed bed,
//     eps = 0.4 over 0.25 m above the floating wall, model A, grad-div, slip walls,
//     natural top (p = 0 there in the Schur approximation), BDF1, 3 steps;
//   - the 2D manufactured VANS model-B flow with Dirichlet velocity all around (the
//     pressure pinned at one dof), BDF2, 2 steps.
#include "manufactured_flow.h"
#include "packed_column.h"
#include "parse_case.h"

#include <eunoe/fluid/solver/fluid_dynamics_vans.h>

#include <deal.II/base/mpi.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <sstream>

using namespace eunoe::fluid;

namespace
{
struct Result
{
  double kinetic_energy = 0;
  std::vector<double> l2_errors, axial_pressure;
  unsigned int gmres = 0, newton = 0;
};

template <int dim>
Result solve(const std::string &text, const unsigned int steps,
             const std::string &preconditioner, const test::ManufacturedFlow *flow)
{
  const std::string full =
      text + "subsection linear solver\n set preconditioner = " + preconditioner +
      "\n set relative residual = 1e-3\n" +
      " set minimum residual = 1e-14\n set max iters = 2000\nend\n";
  FluidDynamicsVANS<dim> solver(MPI_COMM_WORLD,
                                test::parse_case(full, "schur_" + preconditioner + ".prm"));
  using F = test::ManufacturedFunction;
  if constexpr (dim == 2)
    if (flow)
    {
      solver.set_source_function(std::make_shared<F>(*flow, F::Part::source));
      solver.set_boundary_velocity_function(0,
                                            std::make_shared<F>(*flow, F::Part::velocity));
      solver.set_initial_condition_function(std::make_shared<F>(*flow, F::Part::solution));
      solver.set_void_fraction_function(std::make_shared<F>(*flow, F::Part::void_fraction));
    }
  solver.setup();
  Result r;
  for (unsigned int step = 0; step < steps; ++step)
  {
    r.newton += solver.advance();
    r.gmres += solver.last_linear_iterations();
  }
  r.kinetic_energy = solver.kinetic_energy();
  if constexpr (dim == 2)
    if (flow)
    {
      const auto e = solver.compute_l2_errors(F(*flow, F::Part::solution));
      r.l2_errors = {e.first, e.second};
    }
  for (const auto &p : solver.axial_pressure())
    r.axial_pressure.push_back(p.second);
  return r;
}

template <int dim>
bool compare(const std::string &name, const std::string &text, const unsigned int steps,
             const double min_factor, const test::ManufacturedFlow *flow = nullptr)
{
  const Result ilu = solve<dim>(text, steps, "ilu", flow);
  const Result schur = solve<dim>(text, steps, "schur", flow);
  // Relative differences: the kinetic energy and each L2 error against themselves, the
  // axial pressure profile against its largest value.
  double diff = std::abs(ilu.kinetic_energy - schur.kinetic_energy) / ilu.kinetic_energy;
  for (unsigned int i = 0; i < ilu.l2_errors.size(); ++i)
    diff =
        std::max(diff, std::abs(ilu.l2_errors[i] - schur.l2_errors[i]) / ilu.l2_errors[i]);
  double scale = 0, pdiff = 0;
  for (unsigned int i = 0; i < ilu.axial_pressure.size(); ++i)
  {
    scale = std::max(scale, std::abs(ilu.axial_pressure[i]));
    pdiff = std::max(pdiff, std::abs(ilu.axial_pressure[i] - schur.axial_pressure[i]));
  }
  diff = std::max(diff, pdiff / scale);
  const bool same =
      ilu.axial_pressure.size() == schur.axial_pressure.size() && diff <= 1e-6;
  const bool faster = schur.gmres * min_factor <= ilu.gmres;
  if (dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
    std::cout << name << " (" << dealii::Utilities::MPI::n_mpi_processes(MPI_COMM_WORLD)
              << " ranks): GMRES iterations ilu " << ilu.gmres << " (Newton " << ilu.newton
              << "), schur " << schur.gmres << " (Newton " << schur.newton << "), ratio "
              << double(ilu.gmres) / std::max(1u, schur.gmres) << " (need >= " << min_factor
              << ")" << (faster ? "" : " FAIL")
              << "; largest relative difference of the kinetic energy, L2 errors and axial "
                 "pressure "
              << diff << " (need <= 1e-6)" << (same ? "" : " FAIL") << std::endl;
  return same && faster;
}
} // namespace

int main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  bool ok = true;
  {
    std::ostringstream t;
    t << test::packed_column_case("0.003")
      << "subsection non-linear solver\n set solver = inexact_newton\n"
      << " set tolerance = 1e-13\n set max iterations = 20\nend\n"
      << "subsection post-processing\n set axial pressure stations = 22\nend\n";
    ok = compare<3>("column with a packed bed, model A, BDF1", t.str(), 3, 3.) && ok;
  }
  {
    test::ManufacturedFlow flow;
    flow.model_a = false;
    flow.transient = true;
    flow.nu = 0.001;
    std::ostringstream t;
    t << "set dimension = 2\n"
      << "subsection simulation control\n set method = bdf2\n set time step = 0.001\n"
      << " set time end = 0.002\n set output frequency = 0\nend\n"
      << "subsection mesh\n set grid type = hyper_cube\n set grid arguments = 0:1:false\n"
      << " set initial refinement = 5\nend\n"
      << "subsection physical properties\n subsection fluid 0\n"
      << "  set kinematic viscosity = 0.001\n end\nend\n"
      << "subsection cfd-dem\n set vans model = modelB\n set grad div = true\nend\n"
      << "subsection boundary conditions\n set number = 1\n subsection bc 0\n  set id = 0\n"
      << "  set type = function\n end\nend\n"
      << "subsection non-linear solver\n set tolerance = 1e-12\n"
      << " set max iterations = 15\nend\n"
      << "subsection post-processing\n set axial pressure stations = 8\nend\n";
    ok = compare<2>("2D manufactured VANS model B, BDF2, pinned pressure", t.str(), 2, 3.,
                    &flow) &&
         ok;
  }
  if (dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
    std::cout << (ok ? "PASS" : "FAIL") << std::endl;
  return ok ? 0 : 1;
}
