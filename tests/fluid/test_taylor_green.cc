// 2D Taylor-Green vortex on the periodic square [0, 2 pi]^2, u = (sin x cos y,
// -cos x sin y) e^{-2 nu t}: with BDF2 the kinetic energy decays as e^{-4 nu t}, within
// 1 % at t = 1 (nu = 0.1, energy 0.67 of the initial one).
#include "parse_case.h"

#include <eunoe/fluid/solver/fluid_dynamics_vans.h>

#include <deal.II/base/mpi.h>

#include <cmath>
#include <iostream>
#include <sstream>

using namespace eunoe::fluid;

int main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const double nu = 0.1, t_end = 1.0;
  std::ostringstream t;
  t << "set dimension = 2\n"
    << "subsection simulation control\n set method = bdf2\n set time step = 0.05\n"
    << " set time end = " << t_end
    << "\n set output frequency = 0\n set log frequency = 100\nend\n"
    << "subsection mesh\n set grid type = hyper_cube\n set grid arguments = "
       "0:6.283185307179586:true\n"
    << " set initial refinement = 4\nend\n"
    << "subsection FEM\n set velocity order = 2\n set pressure order = 2\nend\n"
    << "subsection physical properties\n subsection fluid 0\n  set kinematic viscosity = "
    << nu << "\n end\nend\n"
    << "subsection initial conditions\n subsection uvwp\n"
    << "  set Function expression = sin(x)*cos(y); -cos(x)*sin(y); "
       "0.25*(cos(2*x)+cos(2*y))\n"
    << " end\nend\n"
    << "subsection boundary conditions\n set number = 2\n"
    << " subsection bc 0\n  set id = 0\n  set type = periodic\n  set periodic_id = 1\n"
    << "  set periodic_direction = 0\n end\n"
    << " subsection bc 1\n  set id = 2\n  set type = periodic\n  set periodic_id = 3\n"
    << "  set periodic_direction = 1\n end\nend\n"
    << "subsection non-linear solver\n set tolerance = 1e-10\nend\n"
    << "subsection linear solver\n set relative residual = 1e-8\n set minimum residual = "
       "1e-13\n"
    << "end\n";
  const auto parameters = test::parse_case(t.str(), "taylor_green.prm");
  FluidDynamicsVANS<2> solver(MPI_COMM_WORLD, parameters);
  solver.setup();
  const double e0 = solver.kinetic_energy();
  solver.run();
  const double ratio = solver.kinetic_energy() / e0;
  const double exact = std::exp(-4 * nu * solver.time());
  const double rel = std::abs(ratio / exact - 1);
  std::cout << "Taylor-Green (Q2, 16x16, BDF2 dt = 0.05): E(" << solver.time()
            << ")/E(0) = " << ratio << ", analytic " << exact << ", relative difference "
            << rel << " (need < 0.01)" << std::endl;
  const bool ok = rel < 0.01;
  std::cout << (ok ? "PASS" : "FAIL") << std::endl;
  return ok ? 0 : 1;
}
