#include <eunoe/fluid/parameters/source_term.h>

namespace eunoe::fluid
{
void SourceTermParameters::declare_parameters(dealii::ParameterHandler &prm)
{
  using namespace dealii;
  prm.enter_subsection("source term");
  prm.declare_entry("enable", "false", Patterns::Bool(), "add subsection xyz");
  prm.enter_subsection("xyz");
  FunctionEntry::declare_parameters(prm, "0; 0; 0; 0");
  prm.leave_subsection();
  prm.leave_subsection();
}

void SourceTermParameters::parse_parameters(dealii::ParameterHandler &prm)
{
  prm.enter_subsection("source term");
  enable = prm.get_bool("enable");
  prm.enter_subsection("xyz");
  xyz.parse_parameters(prm);
  prm.leave_subsection();
  prm.leave_subsection();
}
} // namespace eunoe::fluid
