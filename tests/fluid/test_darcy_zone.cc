// A uniform porous zone 1 < x < 3 in a 4 x 1 channel (slip walls, uniform inlet U,
// natural outlet) with a prescribed linear drag F/V = beta u and eps = 0.5: the pressure
// gradient in the zone is Darcy's, dp/dx = -beta U / eps (model A: eps grad p balances
// the drag) or -beta U (model B), within 1 %; outside the zone it vanishes.
// A third run imposes the same eps and beta through the coupling interface
// (set_void_fraction, set_particle_fluid_force) instead of the parameter file, and reads
// the pressure gradient and velocity back with evaluate() at the zone's centre.
#include "parse_case.h"

#include <eunoe/fluid/solver/fluid_dynamics_vans.h>

#include <deal.II/base/function_parser.h>
#include <deal.II/base/mpi.h>
#include <deal.II/grid/grid_tools.h>
#include <deal.II/numerics/vector_tools.h>

#include <cmath>
#include <iostream>
#include <sstream>

using namespace eunoe::fluid;

int main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const double U = 0.1, beta = 1000, eps = 0.5;
  bool ok = true;
  for (const std::string model : {"modelA", "modelB", "coupling"})
  {
    const bool coupling = model == "coupling";
    std::ostringstream t;
    t << "set dimension = 2\n"
      << "subsection simulation control\n set method = steady\n set output frequency = "
         "0\nend\n"
      << "subsection mesh\n set grid type = subdivided_hyper_rectangle\n"
      << " set grid arguments = 8,2: 0,0: 4,1: true\n set initial refinement = 2\nend\n"
      << "subsection physical properties\n subsection fluid 0\n  set kinematic viscosity = "
         "1e-3\n"
      << "  set density = 1000\n end\nend\n"
      << "subsection cfd-dem\n set vans model = "
      << (model == "modelB" ? "modelB" : "modelA") << "\n set grad div = true\nend\n"
      << "subsection void fraction\n set mode = function\n subsection function\n"
      << "  set Function expression = " << (coupling ? 1. : eps) << "\n end\nend\n"
      << "subsection momentum exchange\n set enable = " << (coupling ? "false" : "true")
      << "\n subsection beta\n"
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
    if (coupling)
    {
      // eps = 0.5 and beta = 1000 in the zone as vectors on the fluid's own spaces.
      using V = FluidDynamicsVANS<2>::VectorType;
      const auto &edof = solver.void_fraction_dof_handler();
      const auto &fdof = solver.force_dof_handler();
      V e(edof.locally_owned_dofs(), MPI_COMM_WORLD), b(e),
          f(fdof.locally_owned_dofs(), MPI_COMM_WORLD);
      dealii::VectorTools::interpolate(solver.mapping(), edof,
                                       dealii::Functions::ConstantFunction<2>(eps), e);
      dealii::FunctionParser<2> zone(1);
      zone.initialize("x,y", "if(x > 1 && x < 3, " + std::to_string(beta) + ", 0)", {});
      dealii::VectorTools::interpolate(solver.mapping(), edof, zone, b);
      f = 0;
      solver.set_void_fraction(e, true);
      solver.set_particle_fluid_force(f, &b);
    }
    solver.run();
    if (coupling)
    {
      const dealii::Point<2> centre(2.0625, 0.53125);
      std::vector<dealii::Tensor<1, 2>> u, gp, w;
      for (const auto &cell : solver.triangulation().active_cell_iterators())
        if (cell->is_locally_owned() && cell->point_inside(centre))
        {
          const auto unit = solver.mapping().transform_real_to_unit_cell(cell, centre);
          solver.evaluate(cell, {unit}, u, gp, w);
          const double rel_u = std::abs(u[0][0] / U - 1) + std::abs(u[0][1] / U);
          const double rel_g = std::abs(gp[0][0] / (-beta * U / eps) - 1);
          std::cout << "coupling interface: evaluate() at (2.0625, 0.53125): u = " << u[0]
                    << ", grad p = " << gp[0] << " Pa/m (need u = (" << U
                    << ", 0) and dp/dx = Darcy within 1 %)" << std::endl;
          ok = ok && rel_u < 0.01 && rel_g < 0.01;
        }
    }
    const auto prof = solver.axial_pressure(); // 32 slabs of 0.125: zone = slabs 8..23
    const double in_zone =
        (prof[20].second - prof[11].second) / (prof[20].first - prof[11].first);
    const double upstream =
        (prof[6].second - prof[1].second) / (prof[6].first - prof[1].first);
    const double exact = model == "modelB" ? -beta * U : -beta * U / eps;
    const double rel = std::abs(in_zone / exact - 1);
    std::cout << model << ": dp/dx in the zone " << in_zone << " Pa/m (Darcy " << exact
              << "), relative difference " << rel << " (need < 0.01); upstream " << upstream
              << " Pa/m (need |.| < 0.01 |Darcy|)" << std::endl;
    ok = ok && rel < 0.01 && std::abs(upstream) < 0.01 * std::abs(exact);
  }
  std::cout << (ok ? "PASS" : "FAIL") << std::endl;
  return ok ? 0 : 1;
}
