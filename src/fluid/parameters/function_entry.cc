#include <eunoe/core/input_error.h>
#include <eunoe/fluid/parameters/function_entry.h>

#include <deal.II/base/function_parser.h>
#include <deal.II/base/utilities.h>
#include <deal.II/lac/vector.h>

#include <map>
#include <sstream>

namespace eunoe::fluid
{
void FunctionEntry::declare_parameters(dealii::ParameterHandler &prm,
                                       const std::string &default_expression)
{
  using namespace dealii;
  prm.declare_entry("Function expression", default_expression, Patterns::Anything(),
                    "muParser expressions of the components, separated by ';'");
  prm.declare_entry("Function constants", "", Patterns::Anything(),
                    "constants used in the expression: name=value, separated by ','");
  prm.declare_entry("Variable names", "", Patterns::Anything(),
                    "variables, default x,y,t (2D) or x,y,z,t (3D)");
}

void FunctionEntry::parse_parameters(dealii::ParameterHandler &prm)
{
  expression = prm.get("Function expression");
  constants = prm.get("Function constants");
  variables = prm.get("Variable names");
}

template <int dim>
std::shared_ptr<dealii::Function<dim>>
FunctionEntry::create(unsigned int n_components, const std::string &file,
                      const std::string &key, bool drop_third_in_2d) const
{
  std::vector<std::string> parts = dealii::Utilities::split_string_list(expression, ';');
  if (dim == 2 && drop_third_in_2d && parts.size() == n_components + 1)
    parts.erase(parts.begin() + 2);
  if (parts.size() != n_components)
    core::throw_input_error(file, key + "/Function expression",
                            "'" + expression + "' has " + std::to_string(parts.size()) +
                                " components",
                            std::to_string(n_components) + " expressions separated by ';'");
  std::map<std::string, double> cmap;
  for (const auto &c : dealii::Utilities::split_string_list(constants, ','))
  {
    const auto kv = dealii::Utilities::split_string_list(c, '=');
    double value = 0;
    bool ok = kv.size() == 2;
    if (ok)
    {
      try
      {
        value = std::stod(kv[1]);
      }
      catch (...)
      {
        ok = false;
      }
    }
    if (!ok)
      core::throw_input_error(file, key + "/Function constants", "cannot read '" + c + "'",
                              "name=value pairs separated by ','");
    cmap[kv[0]] = value;
  }
  std::string vars = variables;
  if (vars.empty())
    vars = dealii::FunctionParser<dim>::default_variable_names() + ",t";
  auto f = std::make_shared<dealii::FunctionParser<dim>>(n_components);
  try
  {
    f->initialize(vars, parts, cmap, true);
    dealii::Vector<double> v(n_components);
    f->vector_value(dealii::Point<dim>(), v); // muParser compiles on first use
  }
  catch (const dealii::ExceptionBase &e)
  {
    std::ostringstream os;
    e.print_info(os);
    core::throw_input_error(file, key + "/Function expression",
                            "cannot parse '" + expression + "': " + os.str(),
                            "muParser expressions in " + vars);
  }
  return f;
}

template std::shared_ptr<dealii::Function<2>> FunctionEntry::create<2>(unsigned int,
                                                                       const std::string &,
                                                                       const std::string &,
                                                                       bool) const;
template std::shared_ptr<dealii::Function<3>> FunctionEntry::create<3>(unsigned int,
                                                                       const std::string &,
                                                                       const std::string &,
                                                                       bool) const;
} // namespace eunoe::fluid
