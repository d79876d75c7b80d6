#pragma once
// subsection void fraction: where eps(x, t) comes from when the fluid runs alone.
// mode = function (subsection function) or file (an axial profile, see
// void_fraction/axial_profile_function.h). The particle-based modes of Lethe (pcm, qcm,
// satellite, spm) are accepted by the parser for the coupling, which declares their keys
// in the same subsection; eunoe-fluid alone rejects them.

#include <eunoe/fluid/parameters/function_entry.h>

#include <deal.II/base/parameter_handler.h>

#include <string>

namespace eunoe::fluid
{
struct VoidFractionParameters
{
  std::string mode = "function";
  FunctionEntry function; ///< eps(x, y, z, t), default 1 (Navier-Stokes)
  std::string file_name;

  static void declare_parameters(dealii::ParameterHandler &prm);
  void parse_parameters(dealii::ParameterHandler &prm, const std::string &file);
};
} // namespace eunoe::fluid
