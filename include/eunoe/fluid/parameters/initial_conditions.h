#pragma once
// subsection initial conditions (Lethe names): nodal interpolation of u, v, w, p.

#include <eunoe/fluid/parameters/function_entry.h>

#include <deal.II/base/parameter_handler.h>

namespace eunoe::fluid
{
struct InitialConditionsParameters
{
  std::string type = "nodal";
  FunctionEntry uvwp; ///< u; v; (w;) p, p kinematic (m^2/s^2)

  static void declare_parameters(dealii::ParameterHandler &prm);
  void parse_parameters(dealii::ParameterHandler &prm);
};
} // namespace eunoe::fluid
