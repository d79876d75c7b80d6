// 1 versus 2 MPI ranks give the same solution to solver tolerance: each case is solved on
// MPI_COMM_WORLD (2 ranks, distributed mesh, block-Jacobi ILU or AMG) and on
// MPI_COMM_SELF (each rank alone), and the global diagnostics are compared: kinetic
// energy, L2 error against the exact solution and the axial pressure profile.
// Cases: the VANS manufactured solution (BDF2) with model B (AMG) and with model A (the
// default schur preconditioner), and a Taylor-Green vortex (periodic in both directions,
// ILU).
// Each diagnostic must equal its 1-rank value to the relative tolerance.
// usage: test_fluid_ranks [relative tolerance, default 1e-7]. ctest runs it on 2 ranks
// with 1e-7 (fluid_ranks) and on 3 and 4 ranks, oversubscribed, with 1e-10
// (fluid_ranks_3, fluid_ranks_4; issue 9, section 4; measured <= 6.8e-13).
#include "manufactured_flow.h"
#include "parse_case.h"

#include <eunoe/fluid/solver/fluid_dynamics_vans.h>

#include <deal.II/base/mpi.h>

#include <cmath>
#include <iostream>
#include <sstream>

using namespace eunoe::fluid;

namespace
{
double tolerance = 1e-7;

std::vector<double> diagnostics(MPI_Comm comm, const FluidParameters &parameters,
                                const test::ManufacturedFlow *flow)
{
  FluidDynamicsVANS<2> solver(comm, parameters);
  using F = test::ManufacturedFunction;
  if (flow)
  {
    solver.set_source_function(std::make_shared<F>(*flow, F::Part::source));
    solver.set_boundary_velocity_function(0, std::make_shared<F>(*flow, F::Part::velocity));
    solver.set_initial_condition_function(std::make_shared<F>(*flow, F::Part::solution));
    solver.set_void_fraction_function(std::make_shared<F>(*flow, F::Part::void_fraction));
  }
  solver.setup();
  solver.run();
  std::vector<double> d = {solver.kinetic_energy()};
  if (flow)
  {
    const auto e = solver.compute_l2_errors(F(*flow, F::Part::solution));
    d.push_back(e.first);
    d.push_back(e.second);
  }
  for (const auto &p : solver.axial_pressure())
    d.push_back(p.second);
  return d;
}

bool compare(const std::string &name, const FluidParameters &parameters,
             const test::ManufacturedFlow *flow)
{
  const auto parallel = diagnostics(MPI_COMM_WORLD, parameters, flow);
  const auto serial = diagnostics(MPI_COMM_SELF, parameters, flow);
  if (parallel.size() != serial.size())
    return false;
  double scale = 0, diff = 0, own = 0; // own: each diagnostic against itself
  for (unsigned int i = 0; i < serial.size(); ++i)
  {
    scale = std::max(scale, std::abs(serial[i]));
    diff = std::max(diff, std::abs(serial[i] - parallel[i]));
  }
  for (unsigned int i = 0; i < serial.size(); ++i)
    own = std::max(own, std::abs(serial[i] - parallel[i]) /
                            std::max(std::abs(serial[i]), 1e-12 * scale));
  const bool ok = own <= tolerance;
  if (dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
    std::cout << name << ": kinetic energy " << serial[0] << " (1 rank) vs " << parallel[0]
              << " (" << dealii::Utilities::MPI::n_mpi_processes(MPI_COMM_WORLD)
              << " ranks); max difference of " << serial.size() << " diagnostics " << diff
              << " (largest diagnostic " << scale << "), each diagnostic against itself "
              << own << " (need <= " << tolerance << "): " << (ok ? "PASS" : "FAIL")
              << std::endl;
  return ok;
}
} // namespace

int main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  if (argc > 1)
    tolerance = std::stod(argv[1]);
  const std::string solver_text = "subsection non-linear solver\n set tolerance = 1e-12\n"
                                  " set max iterations = 15\nend\n";
  bool ok = true;
  for (const bool model_a : {false, true})
  {
    test::ManufacturedFlow flow;
    flow.model_a = model_a;
    flow.transient = true;
    std::ostringstream t;
    t << "set dimension = 2\n"
      << "subsection simulation control\n set method = bdf2\n set time step = 0.01\n"
      << " set time end = 0.02\n set output frequency = 0\nend\n"
      << "subsection mesh\n set grid type = hyper_cube\n set grid arguments = 0:1:false\n"
      << " set initial refinement = 4\nend\n"
      << "subsection physical properties\n subsection fluid 0\n  set kinematic viscosity = "
         "0.1\n"
      << " end\nend\n"
      << "subsection cfd-dem\n set vans model = " << (model_a ? "modelA" : "modelB")
      << "\n set grad div = true\nend\n"
      << "subsection boundary conditions\n set number = 1\n subsection bc 0\n  set id = 0\n"
      << "  set type = function\n end\nend\n"
      << solver_text
      << "subsection linear solver\n set preconditioner = " << (model_a ? "schur" : "amg")
      << "\n set relative residual = 1e-11\n"
      << " set minimum residual = 1e-15\nend\n"
      << "subsection post-processing\n set axial pressure stations = 8\nend\n";
    ok = compare(model_a ? "VANS model A MMS (schur)" : "VANS model B MMS (AMG)",
                 test::parse_case(t.str(), "ranks_mms.prm"), &flow) &&
         ok;
  }
  {
    std::ostringstream t;
    t << "set dimension = 2\n"
      << "subsection simulation control\n set method = bdf2\n set time step = 0.1\n"
      << " set time end = 0.3\n set output frequency = 0\nend\n"
      << "subsection mesh\n set grid type = hyper_cube\n"
      << " set grid arguments = 0:6.283185307179586:true\n set initial refinement = "
         "4\nend\n"
      << "subsection physical properties\n subsection fluid 0\n  set kinematic viscosity = "
         "0.01\n"
      << " end\nend\n"
      << "subsection initial conditions\n subsection uvwp\n"
      << "  set Function expression = sin(x)*cos(y); -cos(x)*sin(y); "
         "0.25*(cos(2*x)+cos(2*y))\n"
      << " end\nend\n"
      << "subsection boundary conditions\n set number = 2\n"
      << " subsection bc 0\n  set id = 0\n  set type = periodic\n  set periodic_id = 1\n"
      << "  set periodic_direction = 0\n end\n"
      << " subsection bc 1\n  set id = 2\n  set type = periodic\n  set periodic_id = 3\n"
      << "  set periodic_direction = 1\n end\nend\n"
      << solver_text << "subsection linear solver\n set preconditioner = ilu\n"
      << " set relative residual = 1e-11\n set minimum residual = 1e-15\n"
      << "end\n"
      << "subsection post-processing\n set axial pressure stations = 8\nend\n";
    ok = compare("Taylor-Green, periodic (ILU)", test::parse_case(t.str(), "ranks_tg.prm"),
                 nullptr) &&
         ok;
  }
  return ok ? 0 : 1;
}
