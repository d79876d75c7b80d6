#pragma once
// subsection momentum exchange (eunoe's own section): a prescribed linear
// fluid-particle momentum exchange F_pf / V = beta (u - v_s) with beta(x, t) in
// kg/(m^3 s) and a resting solid (v_s = 0), so that a porous-medium (Darcy) drag can be
// imposed before the coupling provides F_pf (thesis Eq. 2.43, drag treated implicitly).

#include <eunoe/fluid/parameters/function_entry.h>

#include <deal.II/base/parameter_handler.h>

namespace eunoe::fluid
{
struct MomentumExchangeParameters
{
  bool enable = false;
  FunctionEntry beta;

  static void declare_parameters(dealii::ParameterHandler &prm);
  void parse_parameters(dealii::ParameterHandler &prm);
};
} // namespace eunoe::fluid
