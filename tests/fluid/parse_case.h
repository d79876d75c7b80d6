#pragma once
// Tests build their case from a parameter text, as eunoe-fluid reads a file.
#include <eunoe/core/parameter_file.h>
#include <eunoe/fluid/parameters/fluid_parameters.h>

#include <string>

namespace eunoe::fluid::test
{
inline FluidParameters parse_case(const std::string &text, const std::string &name)
{
  dealii::ParameterHandler prm;
  FluidParameters::declare_parameters(prm);
  core::parse_parameter_string(prm, text, name);
  FluidParameters parameters;
  parameters.parse_parameters(prm, name);
  return parameters;
}
} // namespace eunoe::fluid::test
