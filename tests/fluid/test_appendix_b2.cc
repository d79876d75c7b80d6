// The fluid's sections of the thesis's Appendix B.2 file (the project's copy in
// examples/thesis-appendix-b/, Lethe-2023 names) parse as they are printed, and the
// values read are the printed ones, with the corrected viscosity (8.379e-7 m2/s, the
// thesis's Table 6.4; its Appendix B.2 prints ten times that). The same file in today's
// Lethe syntax (solver controls in 'subsection fluid dynamics', the column's top as an
// explicit 'outlet') reads as the same values, with the outlet. The DEM and coupling
// sections (void fraction with pcm keys, cfd-dem, model parameters, lagrangian physical
// properties, floating walls) are removed first, as eunoe-fluid does not own them.
#include <eunoe/core/parameter_file.h>
#include <eunoe/fluid/parameters/fluid_parameters.h>

#include <deal.II/base/mpi.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <set>
#include <sstream>

using namespace eunoe::fluid;

namespace
{
/// Reads the fluid's sections of examples/thesis-appendix-b/@p name into @p p.
bool read_fluid_sections(const std::string &name, FluidParameters &p)
{
  const char *source = std::getenv("EUNOE_SOURCE_DIR");
  if (!source)
  {
    std::cout << "FAIL: EUNOE_SOURCE_DIR is not set (run through ctest)" << std::endl;
    return false;
  }
  const std::string file = std::string(source) + "/examples/thesis-appendix-b/" + name;
  std::ifstream in(file);
  if (!in)
  {
    std::cout << "FAIL: cannot read " << file << std::endl;
    return false;
  }
  const std::set<std::string> foreign = {"void fraction", "cfd-dem", "model parameters",
                                         "lagrangian physical properties",
                                         "floating walls"};
  std::ostringstream kept;
  std::string line;
  int depth = 0, skip_depth = -1;
  while (std::getline(in, line))
  {
    std::istringstream ss(line);
    std::string word;
    ss >> word;
    if (word == "subsection")
    {
      std::string sub;
      std::getline(ss, sub);
      sub = sub.substr(sub.find_first_not_of(' '));
      if (skip_depth < 0 && depth == 0 && foreign.count(sub))
        skip_depth = depth;
      ++depth;
    }
    else if (word == "end")
    {
      --depth;
      if (skip_depth == depth)
      {
        skip_depth = -1;
        continue;
      }
    }
    if (skip_depth < 0)
      kept << line << '\n';
  }
  dealii::ParameterHandler prm;
  FluidParameters::declare_parameters(prm);
  try
  {
    eunoe::core::parse_parameter_string(prm, kept.str(), name + " (fluid sections)");
    p.parse_parameters(prm, name + " (fluid sections)");
  }
  catch (const std::exception &e)
  {
    std::cout << "FAIL: " << e.what() << std::endl;
    return false;
  }
  return true;
}

/// The printed values of Appendix B.2 (the viscosity corrected), bcs 0 and 1.
bool has_b2_values(const FluidParameters &p, const std::string &label)
{
  const auto &bc = p.boundary_conditions.conditions;
  const bool ok =
      p.dimension == 3 && p.simulation_control.method == "bdf1" &&
      p.simulation_control.time_step == 0.001 && p.fem.velocity_order == 1 &&
      std::abs(p.physical_properties.density - 996.7775) < 1e-12 &&
      p.physical_properties.kinematic_viscosity == 8.379e-7 &&
      p.mesh.grid_type == "subdivided_cylinder" &&
      p.mesh.grid_arguments == "33:0.05:0.55" && p.mesh.initial_refinement == 2 &&
      bc.size() >= 2 && bc[0].id == 0 && bc[0].type == BoundaryType::slip &&
      bc[1].id == 1 && bc[1].type == BoundaryType::function &&
      bc[1].u.expression == "0.157033" && p.non_linear_solver.inexact &&
      p.non_linear_solver.tolerance == 1e-10 && p.non_linear_solver.max_iterations == 10 &&
      p.non_linear_solver.verbose && p.linear_solver.max_iterations == 5000 &&
      p.linear_solver.ilu_fill == 1 && p.linear_solver.ilu_absolute_tolerance == 1e-14 &&
      p.linear_solver.minimum_residual == 1e-11 &&
      p.linear_solver.relative_residual == 1e-3 && p.linear_solver.verbose &&
      !p.source_term.enable;
  std::cout << label << ": inlet u = " << (bc.size() > 1 ? bc[1].u.expression : "?")
            << " m/s, dt = " << p.simulation_control.time_step
            << " s, rho = " << p.physical_properties.density
            << " kg/m3, nu = " << p.physical_properties.kinematic_viscosity
            << " m2/s, Newton tolerance " << p.non_linear_solver.tolerance << ", ILU fill "
            << p.linear_solver.ilu_fill << ": " << (ok ? "PASS" : "FAIL") << std::endl;
  return ok;
}
} // namespace

int main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  FluidParameters lethe_2023, current;
  if (!read_fluid_sections("b2-cfd-dem-lsfb-alumina.prm", lethe_2023) ||
      !read_fluid_sections("b2-cfd-dem-lsfb-alumina-current-syntax.prm", current))
    return 1;
  bool ok = has_b2_values(lethe_2023, "Appendix B.2 (Lethe 2023)");
  ok = lethe_2023.boundary_conditions.conditions.size() == 2 && ok;
  ok = has_b2_values(current, "Appendix B.2 in today's syntax") && ok;
  const auto &bc = current.boundary_conditions.conditions;
  const bool outlet = bc.size() == 3 && bc[2].id == 2 && bc[2].type == BoundaryType::outlet;
  std::cout << "today's syntax: bc 2 = explicit outlet on id 2: "
            << (outlet ? "PASS" : "FAIL") << std::endl;
  return ok && outlet ? 0 : 1;
}
