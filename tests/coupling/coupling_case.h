#pragma once
// Tests build their coupled case from a parameter text, as eunoe-fluid-particles reads a
// file: a box of water with particles on a lattice (insertion info, uniform) or a list.
#include <eunoe/core/parameter_file.h>
#include <eunoe/coupling/cfd_dem_solver.h>

#include <deal.II/base/mpi.h>

#include <cmath>
#include <cstdio>
#include <iostream>
#include <string>

namespace eunoe::coupling::test
{
struct BoxCase
{
  std::string grid_type = "hyper_rectangle";
  std::string box = "0,0,0 : 0.04,0.04,0.04 : false"; ///< the grid type's arguments
  unsigned int refinement = 3;
  double diameter = 2e-3, particle_density = 2500;
  double gz = -9.81; ///< gravity along z (m/s^2)
  double gx = 0;     ///< gravity along x (m/s^2)
  double fluid_density = 1000, kinematic_viscosity = 1e-6;
  std::string particle_properties; ///< extra lines of subsection particle type 0
  std::string wall_properties;     ///< extra lines of lagrangian physical properties
  unsigned long number = 0;
  std::string insertion; ///< the body of subsection insertion info
  std::string cfd_dem;   ///< extra lines of subsection cfd-dem
  std::string void_fraction = "  set l2 smoothing factor = 0\n";
  std::string boundary_conditions = "  set number = 1\n  subsection bc 0\n    set id = 0\n"
                                    "    set type = noslip\n  end\n";
  std::string extra; ///< further sections
  double time_step = 1e-3, time_end = 1e-3;
  double newton_tolerance = 1e-10; ///< non-linear solver tolerance
  std::string output_path = "./output/";
};

/// Boundary conditions of a colorized box (ids 0-5): slip side walls (0-3), inflow
/// @p w (m/s) along z through the bottom (4), natural top (5).
inline std::string inflow_from_below(const double w)
{
  std::string t = "  set number = 5\n";
  for (int id = 0; id < 4; ++id)
    t += "  subsection bc " + std::to_string(id) + "\n    set id = " + std::to_string(id) +
         "\n    set type = slip\n  end\n";
  return t +
         "  subsection bc 4\n    set id = 4\n    set type = function\n"
         "    subsection u\n      set Function expression = 0\n    end\n"
         "    subsection v\n      set Function expression = 0\n    end\n"
         "    subsection w\n      set Function expression = " +
         std::to_string(w) + "\n    end\n  end\n";
}

/// @p v with 10 significant digits (std::to_string writes 6 decimals: 8.38e-7 -> 1e-6).
inline std::string number(const double v)
{
  char b[32];
  std::snprintf(b, sizeof b, "%.10g", v);
  return b;
}

/// Boundary conditions of a colorized box along x: inflow @p u (m/s) along x through
/// x = min (id 0), natural outlet at x = max (id 1), slip side walls (ids 2-5).
inline std::string inflow_along_x(const double u)
{
  std::string t = "  set number = 5\n"
                  "  subsection bc 0\n    set id = 0\n    set type = function\n"
                  "    subsection u\n      set Function expression = " +
                  number(u) +
                  "\n    end\n"
                  "    subsection v\n      set Function expression = 0\n    end\n"
                  "    subsection w\n      set Function expression = 0\n    end\n  end\n";
  for (int id = 2; id < 6; ++id)
    t += "  subsection bc " + std::to_string(id - 1) +
         "\n    set id = " + std::to_string(id) + "\n    set type = slip\n  end\n";
  return t;
}

inline std::string case_text(const BoxCase &c)
{
  std::string t = "set dimension = 3\n";
  t += "subsection simulation control\n  set method = bdf1\n  set time step = " +
       std::to_string(c.time_step) + "\n  set time end = " + std::to_string(c.time_end) +
       "\n  set output frequency = 0\n  set output boundaries = false\n"
       "  set output path = " +
       c.output_path + "\nend\n";
  t += "subsection mesh\n  set type = dealii\n  set grid type = " + c.grid_type +
       "\n  set grid arguments = " + c.box +
       "\n  set initial refinement = " + std::to_string(c.refinement) + "\nend\n";
  t += "subsection physical properties\n  subsection fluid 0\n"
       "    set kinematic viscosity = " +
       number(c.kinematic_viscosity) + "\n    set density = " + number(c.fluid_density) +
       "\n  end\nend\n";
  t += "subsection boundary conditions\n" + c.boundary_conditions + "end\n";
  t += "subsection void fraction\n  set mode = pcm\n" + c.void_fraction + "end\n";
  t += "subsection cfd-dem\n  set void fraction time derivative = false\n" + c.cfd_dem +
       "end\n";
  t += "subsection lagrangian physical properties\n  set gx = " + number(c.gx) +
       "\n  set gy = 0\n"
       "  set gz = " +
       std::to_string(c.gz) +
       "\n  set number of particle types = 1\n  subsection particle type 0\n"
       "    set size distribution type = uniform\n    set diameter = " +
       std::to_string(c.diameter) + "\n    set number = " + std::to_string(c.number) +
       "\n    set density particles = " + std::to_string(c.particle_density) + "\n" +
       c.particle_properties + "  end\n" + c.wall_properties + "end\n";
  t += "subsection insertion info\n" + c.insertion + "end\n";
  t += "subsection non-linear solver\n  set tolerance = " + number(c.newton_tolerance) +
       "\n  set max iterations = 10\n"
       "  set verbosity = quiet\nend\n";
  t += c.extra;
  return t;
}

/// Declares, parses @p c and returns the solver (not yet set up).
inline std::unique_ptr<CFDDEMSolver> make_solver(const BoxCase &c, const std::string &name,
                                                 MPI_Comm comm = MPI_COMM_WORLD)
{
  dealii::ParameterHandler prm;
  CFDDEMSolver::declare_parameters(prm);
  core::parse_parameter_string(prm, case_text(c), name);
  auto s = std::make_unique<CFDDEMSolver>(comm);
  s->parse_parameters(prm, name);
  return s;
}

/// Prints one line of a check on rank 0 and returns whether it holds.
inline bool check(const std::string &what, double value, double limit)
{
  const bool ok = std::isfinite(value) && value <= limit;
  if (dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
    std::printf("%-72s %.3e (limit %.1e) %s\n", what.c_str(), value, limit,
                ok ? "ok" : "FAILED");
  return ok;
}
} // namespace eunoe::coupling::test
