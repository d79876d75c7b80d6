// A uniform porous zone 1 < x < 3 in a 4 x 1 channel (slip walls, uniform inlet U,
// natural outlet) with a prescribed linear drag F/V = beta u and eps = 0.5: the pressure
// gradient in the zone is Darcy's, dp/dx = -beta U / eps (model A: eps grad p balances
// the drag) or -beta U (model B), within 1 %; outside the zone it vanishes.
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
  const double U = 0.1, beta = 1000, eps = 0.5;
  bool ok = true;
  for (const std::string model : {"modelA", "modelB"})
  {
    std::ostringstream t;
    t << "set dimension = 2\n"
      << "subsection simulation control\n set method = steady\n set output frequency = "
         "0\nend\n"
      << "subsection mesh\n set grid type = subdivided_hyper_rectangle\n"
      << " set grid arguments = 8,2: 0,0: 4,1: true\n set initial refinement = 2\nend\n"
      << "subsection physical properties\n subsection fluid 0\n  set kinematic viscosity = "
         "1e-3\n"
      << "  set density = 1000\n end\nend\n"
      << "subsection cfd-dem\n set vans model = " << model
      << "\n set grad div = true\nend\n"
      << "subsection void fraction\n set mode = function\n subsection function\n"
      << "  set Function expression = " << eps << "\n end\nend\n"
      << "subsection momentum exchange\n set enable = true\n subsection beta\n"
      << "  set Function expression = if(x > 1 && x < 3, B, 0)\n"
      << "  set Function constants = B=" << beta << "\n end\nend\n"
      << "subsection boundary conditions\n set number = 3\n"
      << " subsection bc 0\n  set id = 0\n  set type = function\n"
      << "  subsection u\n   set Function expression = " << U << "\n  end\n end\n"
      << " subsection bc 1\n  set id = 2\n  set type = slip\n end\n"
      << " subsection bc 2\n  set id = 3\n  set type = slip\n end\nend\n"
      << "subsection non-linear solver\n set tolerance = 1e-10\nend\n"
      << "subsection linear solver\n set relative residual = 1e-10\n set minimum residual "
         "= 1e-14\n"
      << "end\n"
      << "subsection post-processing\n set axial pressure stations = 32\nend\n";
    const auto parameters = test::parse_case(t.str(), "darcy.prm");
    FluidDynamicsVANS<2> solver(MPI_COMM_WORLD, parameters);
    solver.setup();
    solver.run();
    const auto prof = solver.axial_pressure(); // 32 slabs of 0.125: zone = slabs 8..23
    const double in_zone =
        (prof[20].second - prof[11].second) / (prof[20].first - prof[11].first);
    const double upstream =
        (prof[6].second - prof[1].second) / (prof[6].first - prof[1].first);
    const double exact = model == "modelA" ? -beta * U / eps : -beta * U;
    const double rel = std::abs(in_zone / exact - 1);
    std::cout << model << ": dp/dx in the zone " << in_zone << " Pa/m (Darcy " << exact
              << "), relative difference " << rel << " (need < 0.01); upstream " << upstream
              << " Pa/m (need |.| < 0.01 |Darcy|)" << std::endl;
    ok = ok && rel < 0.01 && std::abs(upstream) < 0.01 * std::abs(exact);
  }
  std::cout << (ok ? "PASS" : "FAIL") << std::endl;
  return ok ? 0 : 1;
}
