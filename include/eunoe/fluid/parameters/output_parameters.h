#pragma once
// subsection post-processing, the fluid's keys: the axial pressure table
// <output path>/<output name>_axial_pressure.dat (see postprocessing/axial_pressure.h).

#include <deal.II/base/parameter_handler.h>

namespace eunoe::fluid
{
struct FluidOutputParameters
{
  unsigned int axial_pressure_stations = 20;
  bool axial_pressure = true;

  static void declare_parameters(dealii::ParameterHandler &prm);
  void parse_parameters(dealii::ParameterHandler &prm);
};
} // namespace eunoe::fluid
