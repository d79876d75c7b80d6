// Issue 3: laminar flow in the thesis's column (Appendix B.2: deal.II subdivided_cylinder
// 33:0.05:0.55, axis x from -0.55 to 0.55, radius R = 0.05; ids 0 wall, 1 inlet at
// x = -0.55, 2 outlet), refined, with the default Q1-Q1 elements and water (nu = 1e-6
// m^2/s, rho = 1000 kg/m^3) at Re = 2 R U / nu = 100 (U = 1e-3 m/s), steady:
//  (1) noslip wall, fully developed inlet u = 2 U (1 - r^2/R^2), natural outlet: the
//      pressure drop between the cross-sections x = -0.3 and x = 0.3 (slab averages of
//      the axial pressure profile, 2.5 diameters from the ends) is Hagen-Poiseuille's
//      8 mu L U_mean / R^2 within 1 %, U_mean the mean velocity (flux / (pi R^2)) of
//      the computed flow between the sections. The error against the prescribed U is
//      printed, not asserted: the Q1 discretisation delivers less flux than prescribed,
//      O(h^2): the nodal interpolation of the parabola at the inlet (-0.8 % at
//      refinement 3) and the PSPG term, whose strong residual lacks nu lap u for Q1 and
//      lets -tau grad p pass the inlet (another -0.7 %): -1.2 % in all at refinement 3.
//      Mass (issue 10, item 9): the flux through the outlet face equals the inlet's to
//      1e-6 (the continuity equation tested with q = 1 is the global balance); the
//      flux between the sections is below the inlet's by the PSPG flux: the discrete
//      continuity (div u, q) + (tau r_m, grad q) = 0 conserves u - tau r_m, not u, so a
//      cross-section passes Q_in + int tau r_m,x dA. In fully developed flow with Q1
//      elements r_m,x = dp/dx = -8 nu U_mean / R^2 (the Q1 strong residual has no
//      nu lap u) and tau <= h^2 / (12 nu) (Eq. 2.87, viscous limit), so
//      0 <= 1 - Q_sec / Q_in <= (2/3) (h_max / R)^2, h_max the largest equivalent
//      diameter of a cell (asserted; refinement 3, h_max = 7.1 mm: bound 1.35 %,
//      measured 0.72 %; outlet / inlet - 1 measured 2.5e-10).
//  (2) slip wall, uniform inlet U: the plug flow u = (U, 0, 0), p = 0 is kept exactly
//      (to the solver tolerance), with the Q1 and the Q2 mapping.
// Arguments: poiseuille:<initial refinement>:<mapping order>[:<Re>] and
// plug:<initial refinement>:<mapping order> (FEM/mapping order; 0 = the velocity order,
// i.e. a Q1 mapping). The case of ctest is poiseuille:3:2 (Q2 mapping of Q1 elements:
// +0.3 %). With the Q1 mapping the refined cylinder's cross-section is a polygon (16
// sides at refinement 2, 32 at 3) of smaller area, and the test fails: poiseuille:2:0
// gives +7 %; poiseuille:2:2 fails narrowly (+1.0 %, the Q1 velocity error at 8 cells
// per diameter). doc/fluid.md (Verification) lists the measured errors.
#include "parse_case.h"

#include <eunoe/fluid/solver/fluid_dynamics_vans.h>
#include <eunoe/fluid/solver/stabilization.h>

#include <deal.II/base/mpi.h>
#include <deal.II/base/quadrature_lib.h>
#include <deal.II/fe/fe_values.h>

#include <cmath>
#include <iostream>
#include <sstream>
#include <string>

using namespace eunoe::fluid;

namespace
{
const double R = 0.05, nu = 1e-6, rho = 1000;
double U = 1e-3;
const double x_a = -0.3, x_b = 0.3; // the two cross-sections, 2.5 diameters from the ends

struct Config
{
  std::string kind;
  unsigned int refinement = 2, mapping = 2;
};

Config parse_config(const std::string &arg)
{
  Config c;
  std::stringstream ss(arg);
  std::string a, b;
  std::getline(ss, c.kind, ':');
  std::getline(ss, a, ':');
  std::getline(ss, b, ':');
  c.refinement = std::stoul(a);
  c.mapping = std::stoul(b);
  std::string re; // optional: another Reynolds number for this case
  U = 1e-3;
  if (std::getline(ss, re, ':'))
    U = std::stod(re) * nu / (2 * R);
  return c;
}

std::string case_text(const std::string &wall, const std::string &inlet, const Config &c)
{
  std::ostringstream t;
  t << "set dimension = 3\n"
    << "subsection simulation control\n set method = steady\n set output frequency = "
       "0\nend\n"
    << "subsection mesh\n set grid type = subdivided_cylinder\n"
    << " set grid arguments = 33:0.05:0.55\n set initial refinement = " << c.refinement
    << "\nend\n"
    << "subsection FEM\n set mapping order = " << c.mapping << "\nend\n"
    << "subsection physical properties\n subsection fluid 0\n  set kinematic viscosity = "
    << nu << "\n  set density = " << rho << "\n end\nend\n"
    << "subsection boundary conditions\n set number = 2\n"
    << " subsection bc 0\n  set id = 0\n  set type = " << wall << "\n end\n"
    << " subsection bc 1\n  set id = 1\n  set type = function\n"
    << "  subsection u\n   set Function expression = " << inlet
    << "\n  end\n end\nend\n"
    // The residual's entries are small in SI units (continuity ~ U h^2 ~ 1e-8): absolute
    // tolerances well below the discretisation's round-off-free level.
    << "subsection non-linear solver\n set tolerance = 1e-13\n set max iterations = 10\n"
    << " set verbosity = verbose\nend\n"
    << "subsection linear solver\n set relative residual = 1e-5\n set minimum residual = "
       "1e-19\n"
    << " set preconditioner = ilu\n set ilu preconditioner fill = 1\nend\n"
    // 11 slabs of 0.1 m (3 coarse cells each): centres at -0.5, -0.4, ..., 0.5.
    << "subsection post-processing\n set axial pressure stations = 11\nend\n";
  return t.str();
}

// Rank 0 prints.
std::ostream &out()
{
  static std::ostringstream sink;
  return dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0 ? std::cout : sink;
}

double pressure_at(const std::vector<std::pair<double, double>> &profile, double x)
{
  double best = 1e30, p = std::nan("");
  for (const auto &s : profile)
    if (std::abs(s.first - x) < best)
    {
      best = std::abs(s.first - x);
      p = s.second;
    }
  return p;
}

// Mean axial velocity over the discrete boundary face @p id (the flux of u_x divided by
// pi R^2): 1 the inlet, 2 the outlet.
double face_mean_velocity(const FluidDynamicsVANS<3> &solver, const unsigned int id)
{
  const auto &dof = solver.dof_handler();
  const dealii::QGauss<2> quadrature(dof.get_fe().degree + 2);
  dealii::FEFaceValues<3> fv(solver.mapping(), dof.get_fe(), quadrature,
                             dealii::update_values | dealii::update_JxW_values);
  const dealii::FEValuesExtractors::Scalar ux(0);
  std::vector<double> u(quadrature.size());
  double flux = 0;
  for (const auto &cell : dof.active_cell_iterators())
    if (cell->is_locally_owned())
      for (const auto f : cell->face_indices())
        if (cell->at_boundary(f) && cell->face(f)->boundary_id() == id)
        {
          fv.reinit(cell, f);
          fv[ux].get_function_values(solver.solution(), u);
          for (unsigned int q = 0; q < quadrature.size(); ++q)
            flux += u[q] * fv.JxW(q);
        }
  return dealii::Utilities::MPI::sum(flux, MPI_COMM_WORLD) / (M_PI * R * R);
}

// Mean axial velocity (flux / (pi R^2)) averaged over x_a < x < x_b.
double section_mean_velocity(const FluidDynamicsVANS<3> &solver)
{
  const auto &dof = solver.dof_handler();
  const dealii::QGauss<3> quadrature(dof.get_fe().degree + 2);
  dealii::FEValues<3> fv(solver.mapping(), dof.get_fe(), quadrature,
                         dealii::update_values | dealii::update_JxW_values |
                             dealii::update_quadrature_points);
  const dealii::FEValuesExtractors::Scalar ux(0);
  std::vector<double> u(quadrature.size());
  double flux = 0;
  for (const auto &cell : dof.active_cell_iterators())
    if (cell->is_locally_owned() && cell->center()[0] > x_a && cell->center()[0] < x_b)
    {
      fv.reinit(cell);
      fv[ux].get_function_values(solver.solution(), u);
      for (unsigned int q = 0; q < quadrature.size(); ++q)
        flux += u[q] * fv.JxW(q);
    }
  return dealii::Utilities::MPI::sum(flux, MPI_COMM_WORLD) / (x_b - x_a) / (M_PI * R * R);
}

bool poiseuille(const Config &c)
{
  std::ostringstream inlet;
  inlet << 2 * U << "*(1-(y*y+z*z)/" << R * R << ")";
  const auto parameters =
      test::parse_case(case_text("noslip", inlet.str(), c), "poiseuille.prm");
  FluidDynamicsVANS<3> solver(MPI_COMM_WORLD, parameters);
  solver.setup();
  solver.run();
  const auto profile = solver.axial_pressure();
  const double dp = pressure_at(profile, x_a) - pressure_at(profile, x_b);
  // Hagen-Poiseuille, dp = 8 mu L U_mean / R^2, for the mean velocity U_mean of the
  // flow that passes between the two sections (asserted), and for the prescribed U
  // (printed: the Q1 discretisation loses O(h^2) of the flux, see the header).
  const double u_in = face_mean_velocity(solver, 1);
  const double u_out = face_mean_velocity(solver, 2);
  const double u_sec = section_mean_velocity(solver);
  double h_max = 0;
  for (const auto &cell : solver.triangulation().active_cell_iterators())
    if (cell->is_locally_owned())
      h_max = std::max(h_max, equivalent_diameter<3>(cell->measure()));
  h_max = dealii::Utilities::MPI::max(h_max, MPI_COMM_WORLD);
  const double global_balance = u_out / u_in - 1, section_loss = 1 - u_sec / u_in;
  const double loss_bound = 2. / 3. * (h_max / R) * (h_max / R);
  const bool mass_ok =
      std::abs(global_balance) <= 1e-6 && section_loss >= 0 && section_loss <= loss_bound;
  const double hp = 8 * rho * nu * (x_b - x_a) / (R * R);
  const double rel = dp / (hp * u_sec) - 1, rel_nominal = dp / (hp * U) - 1;
  const bool converged = solver.last_residual() <= 1e-13;
  out() << "Poiseuille (Q1-Q1, refinement " << c.refinement << ", mapping order "
        << c.mapping << ", Re " << 2 * R * U / nu << "): dp(" << x_a << ", " << x_b
        << ") = " << dp << " Pa; mean velocity between the sections " << u_sec / U
        << " U, at the inlet face " << u_in / U << " U (U = " << U
        << " m/s prescribed); Hagen-Poiseuille for the flow between the sections "
        << hp * u_sec << " Pa, relative difference " << rel
        << " (need |.| < 0.01); for the prescribed U " << hp * U
        << " Pa, relative difference " << rel_nominal << "; Newton "
        << (converged ? "converged" : "NOT converged") << std::endl;
  out() << "  mass: outlet / inlet flux - 1 = " << global_balance
        << " (need |.| <= 1e-6); section flux deficit 1 - Q_sec / Q_in = " << section_loss
        << " (need 0 <= . <= (2/3)(h_max/R)^2 = " << loss_bound << ", h_max = " << h_max
        << " m): " << (mass_ok ? "PASS" : "FAIL") << std::endl;
  return converged && std::abs(rel) < 0.01 && mass_ok;
}

bool plug(const Config &c)
{
  std::ostringstream inlet;
  inlet << U;
  const auto parameters = test::parse_case(case_text("slip", inlet.str(), c), "plug.prm");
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
        const unsigned int comp = dof.get_fe().system_to_component_index(i).first;
        if (comp < 3)
          du = std::max(du, std::abs(x[idx[i]] - (comp == 0 ? U : 0.)));
        else
          p = std::max(p, std::abs(x[idx[i]]));
      }
    }
  du = dealii::Utilities::MPI::max(du, MPI_COMM_WORLD);
  p = dealii::Utilities::MPI::max(p, MPI_COMM_WORLD);
  out() << "plug flow with slip walls (Q1-Q1, refinement " << c.refinement
        << ", mapping order " << c.mapping << "): max |u - U e_x| / U = " << du / U
        << ", max |p| / U^2 = " << p / (U * U) << " (need < 1e-7)" << std::endl;
  return du / U < 1e-7 && p / (U * U) < 1e-7;
}
} // namespace

int main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  bool ok = argc > 1;
  for (int i = 1; i < argc; ++i)
  {
    const Config c = parse_config(argv[i]);
    if (c.kind == "poiseuille")
      ok = poiseuille(c) && ok;
    else if (c.kind == "plug")
      ok = plug(c) && ok;
    else
    {
      out() << "unknown case '" << argv[i] << "'" << std::endl;
      ok = false;
    }
  }
  out() << (ok ? "PASS" : "FAIL") << std::endl;
  return ok ? 0 : 1;
}
