#pragma once
// subsection FEM (Lethe names): equal-order Qk-Qk elements, k = 1 (default) or 2.

#include <deal.II/base/parameter_handler.h>

#include <string>

namespace eunoe::fluid
{
struct FEMParameters
{
  unsigned int velocity_order = 1;
  unsigned int pressure_order = 1;

  static void declare_parameters(dealii::ParameterHandler &prm);
  void parse_parameters(dealii::ParameterHandler &prm, const std::string &file);
};
} // namespace eunoe::fluid
