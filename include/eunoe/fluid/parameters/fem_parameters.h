#pragma once
// subsection FEM (Lethe names): equal-order Qk-Qk elements, k = 1 (default) or 2, and
// the degree of the geometry's mapping (MappingQ; 0 = the velocity order k).

#include <deal.II/base/parameter_handler.h>

#include <string>

namespace eunoe::fluid
{
struct FEMParameters
{
  unsigned int velocity_order = 1;
  unsigned int pressure_order = 1;
  /// Degree of the MappingQ; 0 (default) = velocity_order. A higher degree (e.g. 2 with
  /// Q1 elements) follows curved boundaries (the cylinder's manifold) more closely.
  unsigned int mapping_order = 0;

  /// The degree of the MappingQ the solver uses: mapping_order, or velocity_order if 0.
  unsigned int effective_mapping_order() const
  {
    return mapping_order == 0 ? velocity_order : mapping_order;
  }

  static void declare_parameters(dealii::ParameterHandler &prm);
  void parse_parameters(dealii::ParameterHandler &prm, const std::string &file);
};
} // namespace eunoe::fluid
