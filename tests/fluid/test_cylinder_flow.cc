// Laminar flow in the thesis's column geometry (deal.II subdivided_cylinder, axis x,
// ids 0 wall, 1 inlet, 2 outlet; Appendix B.2), refined:
//  (1) noslip wall, parabolic inlet of mean U, natural outlet: the pressure gradient is
//      Hagen-Poiseuille's, -dp/dx = 8 mu U / R^2, within 1 %;
//  (2) slip wall, uniform inlet U: the plug flow u = (U, 0, 0), p = 0 is kept exactly
//      (to the solver tolerance).
#include "parse_case.h"

#include <eunoe/fluid/solver/fluid_dynamics_vans.h>

#include <deal.II/base/mpi.h>

#include <cmath>
#include <iostream>
#include <sstream>

using namespace eunoe::fluid;

namespace
{
const double R = 0.05, L = 0.1, U = 0.01, nu = 1e-4, rho = 1000;

std::string case_text(const std::string &wall, const std::string &inlet,
                      unsigned int degree, unsigned int refinement)
{
  std::ostringstream t;
  t << "set dimension = 3\n"
    << "subsection simulation control\n set method = steady\n set output frequency = "
       "0\nend\n"
    << "subsection mesh\n set grid type = subdivided_cylinder\n set grid arguments = 2:"
    << R << ":" << L << "\n set initial refinement = " << refinement << "\nend\n"
    << "subsection FEM\n set velocity order = " << degree
    << "\n set pressure order = " << degree << "\nend\n"
    << "subsection physical properties\n subsection fluid 0\n  set kinematic viscosity = "
    << nu << "\n  set density = " << rho << "\n end\nend\n"
    << "subsection boundary conditions\n set number = 2\n"
    << " subsection bc 0\n  set id = 0\n  set type = " << wall << "\n end\n"
    << " subsection bc 1\n  set id = 1\n  set type = function\n"
    << "  subsection u\n   set Function expression = " << inlet << "\n  end\n end\nend\n"
    << "subsection non-linear solver\n set tolerance = 1e-12\nend\n"
    << "subsection linear solver\n set relative residual = 1e-10\n set minimum residual = "
       "1e-14\n"
    << " set ilu preconditioner fill = 1\nend\n"
    << "subsection post-processing\n set axial pressure stations = "
    << (4 << refinement) / 2 << "\nend\n";
  return t.str();
}
} // namespace

int main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  bool ok = true;
  {
    std::ostringstream inlet;
    inlet << 2 * U << "*(1-(y*y+z*z)/" << R * R << ")";
    const auto parameters =
        test::parse_case(case_text("noslip", inlet.str(), 2, 1), "poiseuille.prm");
    FluidDynamicsVANS<3> solver(MPI_COMM_WORLD, parameters);
    solver.setup();
    solver.run();
    const auto profile = solver.axial_pressure();
    const double slope = (profile.back().second - profile.front().second) /
                         (profile.back().first - profile.front().first);
    const double exact = -8 * rho * nu * U / (R * R);
    const double rel = std::abs(slope / exact - 1);
    std::cout << "Poiseuille (Q2, refinement 1): dp/dx = " << slope
              << " Pa/m, Hagen-Poiseuille " << exact << " Pa/m, relative difference " << rel
              << " (need < 0.01)" << std::endl;
    ok = ok && rel < 0.01;
  }
  {
    std::ostringstream inlet;
    inlet << U;
    const auto parameters =
        test::parse_case(case_text("slip", inlet.str(), 1, 2), "plug.prm");
    FluidDynamicsVANS<3> solver(MPI_COMM_WORLD, parameters);
    solver.setup();
    solver.run();
    double du = 0, p = 0;
    const auto &x = solver.solution();
    const auto &dof = solver.dof_handler();
    std::vector<dealii::types::global_dof_index> idx(dof.get_fe().n_dofs_per_cell());
    for (const auto &cell : dof.active_cell_iterators())
      if (cell->is_locally_owned())
      {
        cell->get_dof_indices(idx);
        for (unsigned int i = 0; i < idx.size(); ++i)
        {
          const unsigned int c = dof.get_fe().system_to_component_index(i).first;
          if (c < 3)
            du = std::max(du, std::abs(x[idx[i]] - (c == 0 ? U : 0.)));
          else
            p = std::max(p, std::abs(x[idx[i]]));
        }
      }
    du = dealii::Utilities::MPI::max(du, MPI_COMM_WORLD);
    p = dealii::Utilities::MPI::max(p, MPI_COMM_WORLD);
    std::cout << "plug flow with slip walls (Q1, refinement 2): max |u - U e_x| / U = "
              << du / U << ", max |p| / U^2 = " << p / (U * U) << " (need < 1e-7)"
              << std::endl;
    ok = ok && du / U < 1e-7 && p / (U * U) < 1e-7;
  }
  std::cout << (ok ? "PASS" : "FAIL") << std::endl;
  return ok ? 0 : 1;
}
