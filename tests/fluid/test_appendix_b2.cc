// The fluid's sections of the thesis's Appendix B.2 file (the project's copy in
// examples/thesis-appendix-b/, Lethe-2023 names) parse as they are printed, and the
// values read are the printed ones, with the corrected viscosity (8.379e-7 m2/s, the
// thesis's Table 6.4; its Appendix B.2 prints ten times that): the DEM and coupling sections
// (void fraction with pcm keys, cfd-dem, model parameters, lagrangian physical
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

int main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const char *source = std::getenv("EUNOE_SOURCE_DIR");
  if (!source)
  {
    std::cout << "FAIL: EUNOE_SOURCE_DIR is not set (run through ctest)" << std::endl;
    return 1;
  }
  const std::string file =
      std::string(source) + "/examples/thesis-appendix-b/b2-cfd-dem-lsfb-alumina.prm";
  std::ifstream in(file);
  if (!in)
  {
    std::cout << "FAIL: cannot read " << file << std::endl;
    return 1;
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
      std::string name;
      std::getline(ss, name);
      name = name.substr(name.find_first_not_of(' '));
      if (skip_depth < 0 && depth == 0 && foreign.count(name))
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
  FluidParameters p;
  try
  {
    eunoe::core::parse_parameter_string(prm, kept.str(), "thesis-B2 (fluid sections)");
    p.parse_parameters(prm, "thesis-B2 (fluid sections)");
  }
  catch (const std::exception &e)
  {
    std::cout << "FAIL: " << e.what() << std::endl;
    return 1;
  }
  const auto &bc = p.boundary_conditions.conditions;
  const bool ok = p.dimension == 3 && p.simulation_control.method == "bdf1" &&
                  p.simulation_control.time_step == 0.001 && p.fem.velocity_order == 1 &&
                  std::abs(p.physical_properties.density - 996.7775) < 1e-12 &&
                  p.physical_properties.kinematic_viscosity == 8.379e-7 &&
                  p.mesh.grid_type == "subdivided_cylinder" &&
                  p.mesh.grid_arguments == "33:0.05:0.55" &&
                  p.mesh.initial_refinement == 2 && bc.size() == 2 && bc[0].id == 0 &&
                  bc[0].type == BoundaryType::slip && bc[1].id == 1 &&
                  bc[1].type == BoundaryType::function &&
                  bc[1].u.expression == "0.157033" && p.non_linear_solver.inexact &&
                  p.non_linear_solver.tolerance == 1e-10 && p.linear_solver.ilu_fill == 1 &&
                  p.linear_solver.ilu_absolute_tolerance == 1e-14 &&
                  p.linear_solver.relative_residual == 1e-3 && !p.source_term.enable;
  std::cout << "Appendix B.2 fluid sections: inlet u = " << bc[1].u.expression
            << " m/s on id " << bc[1].id << ", slip on id " << bc[0].id
            << ", dt = " << p.simulation_control.time_step
            << " s, rho = " << p.physical_properties.density
            << " kg/m3, nu = " << p.physical_properties.kinematic_viscosity << " m2/s: "
            << (ok ? "PASS" : "FAIL") << std::endl;
  return ok ? 0 : 1;
}
