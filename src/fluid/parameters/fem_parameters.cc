#include <eunoe/core/input_error.h>
#include <eunoe/fluid/parameters/fem_parameters.h>

namespace eunoe::fluid
{
void FEMParameters::declare_parameters(dealii::ParameterHandler &prm)
{
  using namespace dealii;
  prm.enter_subsection("FEM");
  prm.declare_entry("velocity order", "1", Patterns::Integer(1, 2),
                    "polynomial degree of the velocity (1 or 2)");
  prm.declare_entry("pressure order", "1", Patterns::Integer(1, 2),
                    "polynomial degree of the pressure; equal to the velocity order "
                    "(stabilised equal-order elements)");
  prm.declare_entry("mapping order", "0", Patterns::Integer(0, 4),
                    "polynomial degree of the geometry's mapping (MappingQ); 0 = the "
                    "velocity order. A higher degree (e.g. 2 with Q1 elements) follows "
                    "curved boundaries such as the cylinder's wall more closely");
  prm.leave_subsection();
}

void FEMParameters::parse_parameters(dealii::ParameterHandler &prm, const std::string &file)
{
  prm.enter_subsection("FEM");
  velocity_order = prm.get_integer("velocity order");
  pressure_order = prm.get_integer("pressure order");
  mapping_order = prm.get_integer("mapping order");
  prm.leave_subsection();
  if (pressure_order != velocity_order)
    core::throw_input_error(file, "FEM/pressure order",
                            "differs from the velocity order " +
                                std::to_string(velocity_order),
                            "equal orders (the GLS formulation is Qk-Qk)");
}
} // namespace eunoe::fluid
