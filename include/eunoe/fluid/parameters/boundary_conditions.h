#pragma once
// subsection boundary conditions (Lethe names): set number, subsection bc i with id,
// type and, for type function, subsections u, v, w. A boundary id of the mesh that no bc
// names gets the natural (do-nothing) condition, as Appendix B.2 relies on for the top of
// the column.

#include <eunoe/fluid/parameters/function_entry.h>

#include <deal.II/base/parameter_handler.h>

#include <string>
#include <vector>

namespace eunoe::fluid
{
enum class BoundaryType
{
  none,     ///< natural (do-nothing), the same as outlet
  noslip,   ///< u = 0
  slip,     ///< u . n = 0, zero tangential traction
  function, ///< u = (u, v, w)(x, t)
  outlet,   ///< natural: (nu grad u - p I) n = 0
  periodic  ///< matched with periodic_id along periodic_direction
};

struct BoundaryCondition
{
  unsigned int id = 0;
  BoundaryType type = BoundaryType::noslip;
  FunctionEntry u, v, w;
  unsigned int periodic_id = 0;
  unsigned int periodic_direction = 0;
};

struct BoundaryConditionsParameters
{
  /// bc 0 ... bc (max_conditions - 1) are declared; 'number' says how many are used.
  static constexpr unsigned int max_conditions = 10;
  std::vector<BoundaryCondition> conditions;

  static void declare_parameters(dealii::ParameterHandler &prm);
  void parse_parameters(dealii::ParameterHandler &prm, const std::string &file);
};
} // namespace eunoe::fluid
