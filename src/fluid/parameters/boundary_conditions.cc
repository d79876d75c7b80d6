#include <eunoe/core/input_error.h>
#include <eunoe/fluid/parameters/boundary_conditions.h>

namespace eunoe::fluid
{
void BoundaryConditionsParameters::declare_parameters(dealii::ParameterHandler &prm)
{
  using namespace dealii;
  prm.enter_subsection("boundary conditions");
  prm.declare_entry("number", "0", Patterns::Integer(0, max_conditions),
                    "number of bc subsections used (at most 10); boundary ids that no bc "
                    "names get the natural (do-nothing) condition");
  prm.declare_entry("time dependent", "false", Patterns::Bool(),
                    "re-evaluate the function conditions at each time step (they always "
                    "are; kept for Lethe files)");
  for (unsigned int i = 0; i < max_conditions; ++i)
  {
    prm.enter_subsection("bc " + std::to_string(i));
    prm.declare_entry("id", std::to_string(i), Patterns::Integer(0), "boundary id");
    prm.declare_entry("type", "noslip",
                      Patterns::Selection("none|noslip|slip|function|outlet|periodic"),
                      "none and outlet: natural; periodic: with periodic_id");
    prm.declare_entry("periodic_id", "0", Patterns::Integer(0),
                      "the boundary id matched with this one (type periodic)");
    prm.declare_entry("periodic_direction", "0", Patterns::Integer(0, 2),
                      "the coordinate direction of the periodicity (0, 1, 2)");
    for (const char *c : {"u", "v", "w"})
    {
      prm.enter_subsection(c);
      FunctionEntry::declare_parameters(prm, "0");
      prm.leave_subsection();
    }
    prm.leave_subsection();
  }
  prm.leave_subsection();
}

void BoundaryConditionsParameters::parse_parameters(dealii::ParameterHandler &prm,
                                                    const std::string &file)
{
  prm.enter_subsection("boundary conditions");
  const unsigned int n = prm.get_integer("number");
  conditions.clear();
  for (unsigned int i = 0; i < n; ++i)
  {
    prm.enter_subsection("bc " + std::to_string(i));
    BoundaryCondition bc;
    bc.id = prm.get_integer("id");
    const std::string t = prm.get("type");
    bc.type = t == "none"       ? BoundaryType::none
              : t == "noslip"   ? BoundaryType::noslip
              : t == "slip"     ? BoundaryType::slip
              : t == "function" ? BoundaryType::function
              : t == "outlet"   ? BoundaryType::outlet
                                : BoundaryType::periodic;
    bc.periodic_id = prm.get_integer("periodic_id");
    bc.periodic_direction = prm.get_integer("periodic_direction");
    prm.enter_subsection("u");
    bc.u.parse_parameters(prm);
    prm.leave_subsection();
    prm.enter_subsection("v");
    bc.v.parse_parameters(prm);
    prm.leave_subsection();
    prm.enter_subsection("w");
    bc.w.parse_parameters(prm);
    prm.leave_subsection();
    prm.leave_subsection();
    for (const auto &other : conditions)
      if (other.id == bc.id)
        core::throw_input_error(file, "boundary conditions/bc " + std::to_string(i) + "/id",
                                "boundary id " + std::to_string(bc.id) +
                                    " is given two conditions",
                                "each id at most once");
    conditions.push_back(bc);
  }
  prm.leave_subsection();
}
} // namespace eunoe::fluid
