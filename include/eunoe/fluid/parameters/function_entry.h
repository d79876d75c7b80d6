#pragma once
// A function given in the parameter file with Lethe's keys (Function expression,
// Function constants, Variable names). Declared with a fixed key set so that the number
// of components can depend on the dimension read later (set dimension): the count is
// checked when the function is created, with an error naming the file and the key.

#include <deal.II/base/function.h>
#include <deal.II/base/parameter_handler.h>

#include <memory>
#include <string>

namespace eunoe::fluid
{
struct FunctionEntry
{
  std::string expression = "0";
  std::string constants;
  std::string variables;

  /// Declares the keys in the current subsection of @p prm.
  static void declare_parameters(dealii::ParameterHandler &prm,
                                 const std::string &default_expression);
  void parse_parameters(dealii::ParameterHandler &prm);

  /// Creates a muParser function of @p n_components. In 2D, a 3D-style expression with
  /// one more velocity component (u; v; w[; p]) is accepted and its w is dropped when
  /// @p drop_third_in_2d is set (Lethe files are often written for 3D).
  template <int dim>
  std::shared_ptr<dealii::Function<dim>>
  create(unsigned int n_components, const std::string &file, const std::string &key,
         bool drop_third_in_2d = false) const;
};
} // namespace eunoe::fluid
