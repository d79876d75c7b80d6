#pragma once
// subsection source term (Lethe names): a momentum source per unit fluid mass (m/s^2,
// components x, y, (z)) and, as last component, a mass source of the continuity
// equation (1/s). Manufactured solutions need both.

#include <eunoe/fluid/parameters/function_entry.h>

#include <deal.II/base/parameter_handler.h>

namespace eunoe::fluid
{
struct SourceTermParameters
{
  bool enable = false;
  FunctionEntry xyz;

  static void declare_parameters(dealii::ParameterHandler &prm);
  void parse_parameters(dealii::ParameterHandler &prm);
};
} // namespace eunoe::fluid
