#include <eunoe/fluid/parameters/momentum_exchange_parameters.h>

namespace eunoe::fluid
{
void MomentumExchangeParameters::declare_parameters(dealii::ParameterHandler &prm)
{
  using namespace dealii;
  prm.enter_subsection("momentum exchange");
  prm.declare_entry("enable", "false", Patterns::Bool(),
                    "add the prescribed drag beta (u - 0) per unit volume");
  prm.enter_subsection("beta");
  FunctionEntry::declare_parameters(prm, "0");
  prm.leave_subsection();
  prm.leave_subsection();
}

void MomentumExchangeParameters::parse_parameters(dealii::ParameterHandler &prm)
{
  prm.enter_subsection("momentum exchange");
  enable = prm.get_bool("enable");
  prm.enter_subsection("beta");
  beta.parse_parameters(prm);
  prm.leave_subsection();
  prm.leave_subsection();
}
} // namespace eunoe::fluid
