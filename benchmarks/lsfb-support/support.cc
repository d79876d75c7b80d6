// Where the bed's weight goes (issue 18, section 1; never in ctest): runs a coupled case
// (examples/lsfb-alumina/lift.prm-like) step by step through CFDDEMSolver and writes,
// every fluid step, one CSV row:
//   time, dp (first minus last axial station, Pa), the section A (m^2), the buoyant
//   weight W_b = sum V_p (rho_p - rho_f) |g| (N), the particles' fluid force without
//   buoyancy along -g (N), the contact force of the mesh's walls and of the floating
//   walls on the particles along -g (N, DEMSolver::wall_contact_forces).
// Usage: support <case.prm> <out.csv> (run from the case's folder: its output path).
#include <eunoe/core/parameter_file.h>
#include <eunoe/coupling/cfd_dem_solver.h>

#include <deal.II/base/mpi.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>

using namespace eunoe;

int main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  if (argc != 3)
  {
    std::cerr << "usage: support <case.prm> <out.csv>\n";
    return 2;
  }
  dealii::ParameterHandler prm;
  coupling::CFDDEMSolver::declare_parameters(prm);
  core::parse_parameter_file(prm, argv[1]);
  coupling::CFDDEMSolver s(MPI_COMM_WORLD);
  s.parse_parameters(prm, argv[1]);
  s.setup();
  const auto &dp = s.dem_solver().parameters();
  const auto &g = dp.physical_properties.gravity;
  const double gn = std::sqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2]);
  const dem::Vec3 up = {-g[0] / gn, -g[1] / gn, -g[2] / gn};
  prm.enter_subsection("physical properties");
  prm.enter_subsection("fluid 0");
  const double rho_f = prm.get_double("density");
  prm.leave_subsection();
  prm.leave_subsection();
  prm.enter_subsection("simulation control");
  const double t_end = prm.get_double("time end"), dt = prm.get_double("time step");
  prm.leave_subsection();
  const bool root = dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0;
  std::ofstream out;
  if (root)
  {
    out.open(argv[2]);
    out << "time,pressure_drop_Pa,area_m2,buoyant_weight_N,fluid_force_up_N,"
           "mesh_walls_up_N,floating_walls_up_N\n";
  }
  while (s.time() < t_end - 1e-9 * dt)
  {
    s.step();
    const auto &p = s.dem_solver().particles();
    double w = 0, f = 0;
    for (unsigned int k = 0; k < p.n_owned; ++k)
    {
      const double r = p.radius[k];
      const double v = 4.0 / 3.0 * M_PI * r * r * r;
      w += v * (p.mass[k] / v - rho_f) * gn;
      f += dot(p.fluid_force[k] - p.fluid_buoyancy[k], up);
    }
    w = dealii::Utilities::MPI::sum(w, MPI_COMM_WORLD);
    f = dealii::Utilities::MPI::sum(f, MPI_COMM_WORLD);
    const auto [mesh_walls, floating] = s.dem_solver().wall_contact_forces();
    const auto bed = s.bed_state();
    if (root)
    {
      char row[256];
      std::snprintf(row, sizeof row, "%.6g,%.8g,%.8g,%.8g,%.8g,%.8g,%.8g\n", s.time(),
                    bed.pressure_drop, s.column_area(), w, f, dot(mesh_walls, up),
                    dot(floating, up));
      out << row << std::flush;
    }
  }
  return 0;
}
