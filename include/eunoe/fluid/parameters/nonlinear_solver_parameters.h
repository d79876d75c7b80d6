#pragma once
// subsection non-linear solver (Lethe names, thesis Appendix B.2): Newton on the full
// Jacobian, or inexact Newton that keeps the Jacobian and its preconditioner while the
// residual falls by at least 'matrix tolerance' per iteration.

#include <deal.II/base/parameter_handler.h>

#include <string>

namespace eunoe::fluid
{
struct NonLinearSolverParameters
{
  bool inexact = false;
  double tolerance = 1e-8;
  unsigned int max_iterations = 10;
  bool verbose = false;
  double matrix_tolerance = 0.1;

  static void declare_parameters(dealii::ParameterHandler &prm);
  void parse_parameters(dealii::ParameterHandler &prm, const std::string &file);
};
} // namespace eunoe::fluid
