#include <eunoe/core/input_error.h>
#include <eunoe/fluid/parameters/physical_properties.h>

namespace eunoe::fluid
{
void PhysicalProperties::declare_parameters(dealii::ParameterHandler &prm)
{
  using namespace dealii;
  prm.enter_subsection("physical properties");
  prm.declare_entry("number of fluids", "1", Patterns::Integer(1, 1),
                    "one fluid (multiphase flow is not supported)");
  prm.enter_subsection("fluid 0");
  prm.declare_entry("kinematic viscosity", "1e-6", Patterns::Double(), "nu (m^2/s), > 0");
  prm.declare_entry("density", "1000", Patterns::Double(), "rho_f (kg/m^3), > 0");
  prm.leave_subsection();
  prm.leave_subsection();
}

void PhysicalProperties::parse_parameters(dealii::ParameterHandler &prm,
                                          const std::string &file)
{
  prm.enter_subsection("physical properties");
  prm.enter_subsection("fluid 0");
  kinematic_viscosity = prm.get_double("kinematic viscosity");
  density = prm.get_double("density");
  prm.leave_subsection();
  prm.leave_subsection();
  if (!(kinematic_viscosity > 0))
    core::throw_input_error(file, "physical properties/fluid 0/kinematic viscosity",
                            "must be positive, got " + std::to_string(kinematic_viscosity),
                            "a number > 0 (m^2/s)");
  if (!(density > 0))
    core::throw_input_error(file, "physical properties/fluid 0/density",
                            "must be positive, got " + std::to_string(density),
                            "a number > 0 (kg/m^3)");
}
} // namespace eunoe::fluid
