// Order of the time integration (issue 10, item 7). The polynomial manufactured VANS flow
// of manufactured_flow.h (u, p, eps in the Q2 space; model B, d eps/dt on, grad-div on,
// nu = 1) with time factors nonlinear in t (f = 1 + sin(2t)/2 for u and p,
// g = 1 + sin(3t)/4 for eps) is integrated to T = 0.8 with dt = T/16, T/32, T/64 (BDF2:
// its first step is BDF1, which costs it no order globally). Q2-Q2 elements on the
// affine 8 x 8 mesh hold the exact solution, so the error is that of the time
// discretisation alone: a control run with time factors linear in t (which BDF1 and BDF2
// integrate exactly) must give |u - u_h| <= 1e-8 (measured 3e-15). The L2 error of the
// velocity at T must fall at order >= 1.9 (BDF2) and >= 0.9 (BDF1) between the first
// and the last time step (measured 1.93 and 1.03; pairwise 1.91, 1.96 and 1.04, 1.02).
// Why nu = 1: tau of the SUPG/PSPG terms holds (1/dt)^2 beside (12 nu / h^2)^2, so with a
// small nu the discrete operator itself changes with dt and the measured order is off
// (nu = 0.1: BDF2 1.89, 1.91, BDF1 1.01, 0.97); with nu = 1, 12 nu / h^2 = 600 against
// 1/dt <= 80 and tau is nearly independent of dt. On the trigonometric flow the spatial
// error (which also depends on dt through tau) floors the error near 1e-4 even with Q2
// on 32 x 32 cells (BDF2 orders 1.86, 1.83).
// usage: test_fluid_time_convergence <bdf1|bdf2> ...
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
const double T = 0.8;

bool run_method(const std::string &method)
{
  test::ManufacturedFlow flow;
  flow.nu = 1.0;
  flow.model_a = false;
  flow.vans = true;
  flow.polynomial = true;
  std::vector<double> dts, eu;
  double control = 0;
  for (const unsigned int steps : {0u, 16u, 32u, 64u}) // 0: the control run, dt = T/4
  {
    flow.time = steps == 0 ? test::ManufacturedFlow::Time::linear
                           : test::ManufacturedFlow::Time::nonlinear;
    const double dt = T / (steps == 0 ? 4 : steps);
    std::ostringstream text;
    text << "set dimension = 2\n"
         << "subsection simulation control\n set method = " << method
         << "\n set time step = " << dt << "\n set time end = " << T
         << "\n set output frequency = 0\nend\n"
         << "subsection mesh\n set grid type = hyper_cube\n"
         << " set grid arguments = 0:1:false\n set initial refinement = 3\nend\n"
         << "subsection FEM\n set velocity order = 2\n set pressure order = 2\nend\n"
         << "subsection physical properties\n subsection fluid 0\n"
         << "  set kinematic viscosity = " << flow.nu << "\n end\nend\n"
         << "subsection cfd-dem\n set vans model = modelB\n set grad div = true\n"
         << " set void fraction time derivative = true\nend\n"
         << "subsection boundary conditions\n set number = 1\n subsection bc 0\n"
         << "  set id = 0\n  set type = function\n end\nend\n"
         << "subsection non-linear solver\n set tolerance = 1e-11\n"
         << " set max iterations = 12\nend\n"
         << "subsection linear solver\n set relative residual = 1e-10\n"
         << " set minimum residual = 1e-14\nend\n";
    const auto parameters = test::parse_case(text.str(), "time_convergence.prm");
    using F = test::ManufacturedFunction;
    FluidDynamicsVANS<2> solver(MPI_COMM_WORLD, parameters);
    solver.set_source_function(std::make_shared<F>(flow, F::Part::source));
    solver.set_boundary_velocity_function(0, std::make_shared<F>(flow, F::Part::velocity));
    solver.set_initial_condition_function(std::make_shared<F>(flow, F::Part::solution));
    solver.set_void_fraction_function(std::make_shared<F>(flow, F::Part::void_fraction));
    solver.setup();
    solver.run();
    F exact(flow, F::Part::solution);
    exact.set_time(solver.time());
    const auto err = solver.compute_l2_errors(exact);
    if (steps == 0)
    {
      control = err.first;
      std::cout << method << " control (linear in t, dt = " << dt
                << "): |u - u_h| = " << err.first << ", |p - p_h| = " << err.second
                << " (need <= 1e-8)" << std::endl;
      continue;
    }
    dts.push_back(dt);
    eu.push_back(err.first);
    std::cout << method << " dt = " << dt << " (" << solver.step_number()
              << " steps, t = " << solver.time() << "): |u - u_h| = " << err.first
              << ", |p - p_h| = " << err.second << std::endl;
  }
  for (unsigned int i = 1; i < dts.size(); ++i)
    std::cout << "  order between dt = " << dts[i - 1] << " and " << dts[i] << ": "
              << std::log(eu[i - 1] / eu[i]) / std::log(dts[i - 1] / dts[i]) << std::endl;
  const double order =
      std::log(eu.front() / eu.back()) / std::log(dts.front() / dts.back());
  const double need = method == "bdf2" ? 1.9 : 0.9;
  const bool ok = order >= need && control <= 1e-8;
  std::cout << method << ": velocity order in time " << order << " (need >= " << need
            << "), control error " << control << ": " << (ok ? "PASS" : "FAIL")
            << std::endl;
  return ok;
}
} // namespace

int main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  bool ok = argc > 1;
  for (int a = 1; a < argc; ++a)
    ok = run_method(argv[a]) && ok;
  std::cout << (ok ? "all cases PASS" : "some case FAILED") << std::endl;
  return ok ? 0 : 1;
}
