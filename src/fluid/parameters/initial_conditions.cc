#include <eunoe/fluid/parameters/initial_conditions.h>

namespace eunoe::fluid
{
void InitialConditionsParameters::declare_parameters(dealii::ParameterHandler &prm)
{
  using namespace dealii;
  prm.enter_subsection("initial conditions");
  prm.declare_entry("type", "nodal", Patterns::Selection("nodal"),
                    "nodal: interpolation of subsection uvwp");
  prm.enter_subsection("uvwp");
  FunctionEntry::declare_parameters(prm, "0; 0; 0; 0");
  prm.leave_subsection();
  prm.leave_subsection();
}

void InitialConditionsParameters::parse_parameters(dealii::ParameterHandler &prm)
{
  prm.enter_subsection("initial conditions");
  type = prm.get("type");
  prm.enter_subsection("uvwp");
  uvwp.parse_parameters(prm);
  prm.leave_subsection();
  prm.leave_subsection();
}
} // namespace eunoe::fluid
