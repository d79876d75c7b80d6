#pragma once
// subsection physical properties / subsection fluid 0 (Lethe names). The solver works
// with the kinematic pressure p / rho_f; the density converts it to Pa on output.

#include <deal.II/base/parameter_handler.h>

#include <string>

namespace eunoe::fluid
{
struct PhysicalProperties
{
  double kinematic_viscosity = 1e-6; ///< nu (m^2/s)
  double density = 1000;             ///< rho_f (kg/m^3)

  static void declare_parameters(dealii::ParameterHandler &prm);
  void parse_parameters(dealii::ParameterHandler &prm, const std::string &file);
};
} // namespace eunoe::fluid
