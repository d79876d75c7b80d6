#include <eunoe/fluid/parameters/output_parameters.h>

namespace eunoe::fluid
{
void FluidOutputParameters::declare_parameters(dealii::ParameterHandler &prm)
{
  using namespace dealii;
  prm.enter_subsection("post-processing");
  prm.declare_entry("axial pressure", "true", Patterns::Bool(),
                    "write <output name>_axial_pressure.dat at each output time");
  prm.declare_entry("axial pressure stations", "20", Patterns::Integer(1),
                    "number of slabs of equal thickness along x over which the pressure "
                    "is averaged");
  prm.leave_subsection();
}

void FluidOutputParameters::parse_parameters(dealii::ParameterHandler &prm)
{
  prm.enter_subsection("post-processing");
  axial_pressure = prm.get_bool("axial pressure");
  axial_pressure_stations = prm.get_integer("axial pressure stations");
  prm.leave_subsection();
}
} // namespace eunoe::fluid
